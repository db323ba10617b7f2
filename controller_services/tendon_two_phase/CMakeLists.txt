# The two-phase controller of AI Memo 617 chapter 6: open-loop time-optimal control (phase 1),
# then the LQR of eq. (6.3) (phase 2); online (plan for the exact target) or table mode.
cosim_add_subdirs(law service tests)

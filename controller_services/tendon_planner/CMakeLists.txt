# The time-optimal open-loop planner of AI Memo 617 (Lim 1981), chapters 3-4: bounded-control
# conjugate gradient (Pagurek-Woodside) on the reduced tendon-arm model, free final time.
cosim_add_subdirs(law service tests)

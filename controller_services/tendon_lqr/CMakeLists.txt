# Steady-state control and LQR regulator of the MIT tendon arm (AI Memo 617, Lim 1981,
# chapter 5; tables 6-1 to 6-3): the pure law library, its tests and the design tool.
cosim_add_subdirs(law tests tools service)

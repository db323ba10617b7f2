cosim_add_subdirs(
  cmg_law_service
  cmg_time_optimal/law cmg_time_optimal/tests cmg_time_optimal/service
  cmg_outer_gimbal/law cmg_outer_gimbal/tests cmg_outer_gimbal/service
  cmg_time_energy/law cmg_time_energy/tests cmg_time_energy/service
  cmg_polar/law cmg_polar/tests cmg_polar/service
  tendon_constant_current)
cosim_add_subdirs(tendon_lqr)
cosim_add_subdirs(tendon_planner)
cosim_add_subdirs(tendon_two_phase)
cosim_add_subdirs(tendon_plan_executor)
cosim_add_subdirs(tendon_target_schedule)
cosim_add_subdirs(cmg_pd)

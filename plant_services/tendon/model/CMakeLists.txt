# cosim_tendon_model: the pure (DDS-free) models of the MIT tendon-driven 3-DOF arm (AI Memo 617,
# Lim 1981): full 6-state model (eq. 2.48, appendices A-B), reduced 4-state model (eqs.
# 2.49-2.62), voltage-input parameters (appendix F), the held-current CVODE stepper and the
# constant-current response table. SI units throughout.
add_library(cosim_tendon_model
  tendon_types.cpp tendon_domain.cpp tendon_geometry.cpp tendon_model.cpp
  reduced_tendon_model.cpp full_tendon_model.cpp tendon_plant_stepper.cpp tendon_simulation.cpp)
target_include_directories(cosim_tendon_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_tendon_model PUBLIC cosim_cvode_integrator
                                         PRIVATE Eigen3::Eigen cosim_warnings)
# The RHS (tendon-length jets, eq. B.6 solve) runs ~20 times per 5 ms step: -O3 (vectorised jet
# loops) makes a step ~20 % cheaper. IEEE semantics are kept (no -ffast-math, no -march, so no
# FMA contraction): the results are bit-identical to -O2 and across x86-64 machines.
target_compile_options(cosim_tendon_model PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)

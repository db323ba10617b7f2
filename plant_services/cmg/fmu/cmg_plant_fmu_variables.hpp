#pragma once
// The variables of the CMG plant FMU, in valueReference order: the one table from which both
// the FMU's C API (cmg_plant_fmu.cpp) and its modelDescription.xml (cmg_plant_fmu_description
// _main.cpp) are made, so that the two cannot disagree. Names follow the wire types' fields
// (CmgState, CmgCommand, CmgDisturbance), so a scenario maps ports without a `variables:` key;
// the parameters follow cmg_plant's settings (initial_state.theta_x ~ initial_state: {theta_x}).
#include <array>
#include <string_view>

#include "cvode_integrator.hpp"

namespace cosim::cmg_fmu {

inline constexpr std::string_view kGuid = "{5d0c6f7e-3b1a-4e52-9a37-c0a8f3e1b2d4}";
inline constexpr std::string_view kModelIdentifier = "cmg_plant";

enum class Causality { output, input, parameter };

struct Variable {
  std::string_view name;
  Causality causality;
  double start;  // inputs and parameters
  std::string_view description;
};

// Offsets of each group in kVariables (= valueReference).
inline constexpr unsigned kState = 0;         // 10 outputs: x(t) in CmgState field order
inline constexpr unsigned kCommand = 10;      // u1, u2, u3
inline constexpr unsigned kDisturbance = 13;  // m_x, m_y, m_z
inline constexpr unsigned kSaturation = 16;   // flags of the last doStep (1 = limit active)
inline constexpr unsigned kInitial = 20;      // initial_state.*, 10 parameters
inline constexpr unsigned kLimits = 30;
inline constexpr unsigned kModel = 31;
inline constexpr unsigned kRtol = 32;
inline constexpr unsigned kAtol = 33;
inline constexpr unsigned kVariableCount = 34;

inline constexpr std::array<Variable, kVariableCount> kVariables = {{
    {"theta_x", Causality::output, 0, "platform angle about x, rad"},
    {"theta_x_dot", Causality::output, 0, "rad/s"},
    {"theta_y", Causality::output, 0, "rad"},
    {"theta_y_dot", Causality::output, 0, "rad/s"},
    {"theta_z", Causality::output, 0, "rad"},
    {"theta_z_dot", Causality::output, 0, "rad/s"},
    {"theta1", Causality::output, 0, "inner gimbal angle, rad"},
    {"theta2", Causality::output, 0, "inner gimbal angle, rad"},
    {"theta3", Causality::output, 0, "outer gimbal angle, rad"},
    {"theta3_dot", Causality::output, 0, "outer gimbal rate, rad/s"},
    {"u1", Causality::input, 0, "theta1_dot command, rad/s"},
    {"u2", Causality::input, 0, "theta2_dot command, rad/s"},
    {"u3", Causality::input, 0, "theta3_ddot command, rad/s^2"},
    {"m_x", Causality::input, 0, "disturbance torque, ft-lb"},
    {"m_y", Causality::input, 0, "ft-lb"},
    {"m_z", Causality::input, 0, "ft-lb"},
    {"saturation.u1", Causality::output, 0, "|theta1_dot| limit active over the last doStep"},
    {"saturation.u2", Causality::output, 0, "|theta2_dot| limit active"},
    {"saturation.u3", Causality::output, 0, "|theta3_ddot| <= beta active"},
    {"saturation.theta3_dot", Causality::output, 0, "|theta3_dot| limit active"},
    {"initial_state.theta_x", Causality::parameter, 0, "x(0), rad"},
    {"initial_state.theta_x_dot", Causality::parameter, 0, ""},
    {"initial_state.theta_y", Causality::parameter, 0, ""},
    {"initial_state.theta_y_dot", Causality::parameter, 0, ""},
    {"initial_state.theta_z", Causality::parameter, 0, ""},
    {"initial_state.theta_z_dot", Causality::parameter, 0, ""},
    {"initial_state.theta1", Causality::parameter, 0, ""},
    {"initial_state.theta2", Causality::parameter, 0, ""},
    {"initial_state.theta3", Causality::parameter, 0, ""},
    {"initial_state.theta3_dot", Causality::parameter, 0, ""},
    {"limits", Causality::parameter, 1, "1: actuator limits of section IV-D, 0: none"},
    {"model", Causality::parameter, 0, "0: simplified, 1: nonlinear, 2: gimbal_inertia"},
    {"cvode.rtol", Causality::parameter, CvodeSettings{}.rtol, "CVODE relative tolerance"},
    {"cvode.atol", Causality::parameter, CvodeSettings{}.atol, "CVODE absolute tolerance"},
}};

}  // namespace cosim::cmg_fmu

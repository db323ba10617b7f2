#pragma once
// Plain value types of the control moment gyro (NASA CR-66904). Units are the report's:
// radians, seconds, feet, pounds, slugs. The field lists are written once, as X-macros, and
// reused by the CSV recorder and by both DDS backends' wire conversions, so the names in the
// IDL (idl/cmg.idl), the CSV headers and these structs cannot drift apart.

// State x1..x10 of eq. (22): platform angles/rates, gimbal angles, outer gimbal rate.
#define COSIM_CMG_STATE_FIELDS(X) \
  X(theta_x)                      \
  X(theta_x_dot)                  \
  X(theta_y)                      \
  X(theta_y_dot)                  \
  X(theta_z)                      \
  X(theta_z_dot)                  \
  X(theta1)                       \
  X(theta2)                       \
  X(theta3)                       \
  X(theta3_dot)

// Control u of eq. (22): u1 = theta1_dot, u2 = theta2_dot (rad/s), u3 = theta3_ddot (rad/s^2).
#define COSIM_CMG_COMMAND_FIELDS(X) \
  X(u1)                             \
  X(u2)                             \
  X(u3)

// External torque on the platform (ft-lb), added to eq. (20): I_x theta_x_ddot = ... + M_x.
#define COSIM_CMG_DISTURBANCE_FIELDS(X) \
  X(m_x)                                \
  X(m_y)                                \
  X(m_z)

// Which actuator limits of section IV-D were active over a step (1 = active, 0 = not):
// |theta1_dot|, |theta2_dot| <= 5 deg/s, |theta3_ddot| <= beta, |theta3_dot| <= 20 deg/s.
#define COSIM_CMG_SATURATION_FIELDS(X) \
  X(u1)                                \
  X(u2)                                \
  X(u3)                                \
  X(theta3_dot)

namespace cosim {

#define COSIM_DECLARE_DOUBLE_FIELD(name) double name = 0.0;

struct CmgState {
  COSIM_CMG_STATE_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const CmgState&) const = default;
};

// What a sensor reports: the same quantities as the state, possibly delayed/noisy.
struct CmgMeasurement {
  COSIM_CMG_STATE_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const CmgMeasurement&) const = default;
};

struct CmgCommand {
  COSIM_CMG_COMMAND_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const CmgCommand&) const = default;
};

struct CmgDisturbance {
  COSIM_CMG_DISTURBANCE_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const CmgDisturbance&) const = default;
};

struct CmgSaturationFlags {
  COSIM_CMG_SATURATION_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const CmgSaturationFlags&) const = default;
};

#undef COSIM_DECLARE_DOUBLE_FIELD

inline CmgMeasurement to_measurement(const CmgState& s) {
  CmgMeasurement m;
#define COSIM_COPY_FIELD(name) m.name = s.name;
  COSIM_CMG_STATE_FIELDS(COSIM_COPY_FIELD)
#undef COSIM_COPY_FIELD
  return m;
}

inline CmgState to_state(const CmgMeasurement& m) {
  CmgState s;
#define COSIM_COPY_FIELD(name) s.name = m.name;
  COSIM_CMG_STATE_FIELDS(COSIM_COPY_FIELD)
#undef COSIM_COPY_FIELD
  return s;
}

}  // namespace cosim

#pragma once
// Plain value types of the MIT tendon arm (AI Memo 617), SI units: rad, rad/s, A, N, m.
// Field lists are X-macros, shared by the CSV recorder and both DDS backends (idl/tendon.idl).

// x = (theta, phi, psi, theta_dot, phi_dot, psi_dot), eq. (2.48).
#define COSIM_TENDON_STATE_FIELDS(X) \
  X(theta)                           \
  X(phi)                             \
  X(psi)                             \
  X(theta_dot)                       \
  X(phi_dot)                         \
  X(psi_dot)

// Motor currents I1..I4 (A); with voltage inputs (appendix F) the same fields carry volts.
#define COSIM_TENDON_COMMAND_FIELDS(X) \
  X(I1)                                \
  X(I2)                                \
  X(I3)                                \
  X(I4)

// Tendon tensions F_i (N), motor shaft angles gamma_i (rad), and whether each tendon pair is
// wrapped around the joint (1) or in an unwrapped case of appendix A (0).
#define COSIM_TENDON_OUTPUT_FIELDS(X) \
  X(F1)                               \
  X(F2)                               \
  X(F3)                               \
  X(F4)                               \
  X(gamma1)                           \
  X(gamma2)                           \
  X(gamma3)                           \
  X(gamma4)                           \
  X(wrapped_12)                       \
  X(wrapped_34)

namespace cosim {

#define COSIM_DECLARE_DOUBLE_FIELD(name) double name = 0.0;

struct TendonArmState {
  COSIM_TENDON_STATE_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const TendonArmState&) const = default;
};

struct TendonArmCommand {
  COSIM_TENDON_COMMAND_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const TendonArmCommand&) const = default;
};

struct TendonArmOutputs {
  COSIM_TENDON_OUTPUT_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const TendonArmOutputs&) const = default;
};

#undef COSIM_DECLARE_DOUBLE_FIELD

}  // namespace cosim

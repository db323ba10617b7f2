#pragma once
// Plain value types of the MIT tendon arm (AI Memo 617), SI units: rad, rad/s, A, N, m.
// Field lists are X-macros, shared by the CSV recorder and both DDS backends (idl/tendon.idl).
#include <cstddef>
#include <vector>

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

// A set-point command (an event type: sent when it changes), joint angles in rad.
#define COSIM_TENDON_TARGET_FIELDS(X) \
  X(target_id)                        \
  X(theta)                            \
  X(phi)                              \
  X(psi)

// A two-phase plan (an event type), the fixed part: which request it answers, where it goes,
// when phase 1 starts (the step, in the run's steps) and its cells, and phase 2's regulator
// u = u_f - G (x - x_f) (eq. 6.3) with G row-major (G_r_c: motor r = 1..4, state c = 1..6 in
// the order of TendonArmState). Integers travel as doubles (exact below 2^53), like every
// field of the CSV columns. The open-loop currents follow as TendonPlan::currents.
#define COSIM_TENDON_PLAN_FIXED_FIELDS(X)                                                         \
  X(plan_id)                                                                                      \
  X(target_id)                                                                                    \
  X(request_step)                                                                                 \
  X(start_step)                                                                                   \
  X(theta)                                                                                        \
  X(phi)                                                                                          \
  X(psi)                                                                                          \
  X(dt)                                                                                           \
  X(cells)                                                                                        \
  X(t_f)                                                                                          \
  X(u_f1)                                                                                         \
  X(u_f2) X(u_f3) X(u_f4) X(G_1_1) X(G_1_2) X(G_1_3) X(G_1_4) X(G_1_5) X(G_1_6) X(G_2_1) X(G_2_2) \
      X(G_2_3) X(G_2_4) X(G_2_5) X(G_2_6) X(G_3_1) X(G_3_2) X(G_3_3) X(G_3_4) X(G_3_5) X(G_3_6)   \
          X(G_4_1) X(G_4_2) X(G_4_3) X(G_4_4) X(G_4_5) X(G_4_6)

namespace cosim {

// The longest open-loop phase a plan can carry: 400 cells (2 s at the memo's 5 ms cells; the
// slowest move of the working space, eq. 6.1, takes well under 1 s). idl/tendon.idl bounds
// TendonPlan::currents to 4 x this; the planner refuses a longer plan with an event (the
// regulator then holds its current target) rather than let the write fail.
inline constexpr std::size_t kMaxPlanCells = 400;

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

struct TendonTarget {
  COSIM_TENDON_TARGET_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  bool operator==(const TendonTarget&) const = default;
};

struct TendonPlan {
  COSIM_TENDON_PLAN_FIXED_FIELDS(COSIM_DECLARE_DOUBLE_FIELD)
  // Phase 1: cell c holds (I1, I2, I3, I4) = currents[4c .. 4c + 3] on [start + c dt, start +
  // (c + 1) dt); size = 4 cells, at most 4 kMaxPlanCells.
  std::vector<double> currents;
  bool operator==(const TendonPlan&) const = default;
};

#undef COSIM_DECLARE_DOUBLE_FIELD

}  // namespace cosim

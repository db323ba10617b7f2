#pragma once
// Plain value types of the MIT tendon-driven 3-DOF arm (AI Memo 617, Lim 1981, chapter 2).
//
// Units: SI throughout (m, kg, s, rad, A, N, N m). Angles follow figure 2-3 and eq. (2.1): the
// arm frame is reached from the fixed frame by phi about y, then theta about the new x, then psi
// about the new z.

#include <array>
#include <cmath>
#include <string_view>

namespace cosim {

// x of eq. (2.46): rad and rad/s. The reduced model (eqs. 2.49-2.62, rho = 0) ignores psi: it
// integrates only (theta, phi, theta_dot, phi_dot) and leaves psi, psi_dot untouched.
struct TendonState {
  double theta = 0.0;      // rad, rotation about the X-X axis of the joint (figure 2-2)
  double phi = 0.0;        // rad, rotation about the Y-Y axis
  double psi = 0.0;        // rad, twist about the arm's own Z-Z axis
  double theta_dot = 0.0;  // rad/s
  double phi_dot = 0.0;    // rad/s
  double psi_dot = 0.0;    // rad/s
};

// u of eq. (2.47): motor currents in A. With voltage_input_parameters() (appendix F) the same
// four numbers are read as motor voltages in V.
struct TendonCommand {
  double I1 = 0.0;  // A
  double I2 = 0.0;  // A
  double I3 = 0.0;  // A
  double I4 = 0.0;  // A
};

// Which tendon pair is completely unwrapped from the arm (section 2.2.3, appendix A).
enum class TendonWrapping {
  kBothWrapped,      // case 1: omega + lambda < 3pi/4 and omega' + lambda' < 3pi/4
  kPair12Unwrapped,  // case 2: omega + lambda >= 3pi/4 (eqs. A.1-A.6)
  kPair34Unwrapped,  // case 3: omega' + lambda' >= 3pi/4 (eqs. A.7-A.11)
  kBothUnwrapped,    // not in the memo (it argues it cannot happen); each pair still handled
  kNotModelled,      // the reduced model: rho = 0 (eq. 2.49), no wrapping at all
};

std::string_view to_string(TendonWrapping w) noexcept;

// Quantities derived from a state and a command, in SI units.
struct TendonOutputs {
  std::array<double, 4> F{};      // tendon tensions F1..F4 (N), from eq. (2.42) / (2.53)
  std::array<double, 4> gamma{};  // motor shaft angles gamma_1..4 (rad), r gamma = l0 - l (2.43)
  std::array<double, 4> l{};      // tendon lengths l_1..4 (m), Q_i to P_i
  TendonWrapping wrapping = TendonWrapping::kBothWrapped;
};

// Appendix G, SI units. Every field may be overridden.
struct TendonParameters {
  // G.1 arm parameters (figure 2-6).
  double a = 0.4064;     // m, distance of P1, P2 from the joint centre O (eq. 2.5)
  double b = 0.4064;     // m, height of the insertions Q1, Q2 on the arm
  double d = 0.117;      // m, distance of the centre of gravity G from O (eq. 2.33)
  double s = 0.2032;     // m, distance of P3, P4 from O (eq. 2.5)
  double t = 0.2032;     // m, height of the insertions Q3, Q4 on the arm
  double rho = 0.02223;  // m, radius of the cylindrical rod
  double m = 1.581;      // kg, mass of the arm
  double J = 0.0906;     // kg m^2, J1 = J2 (eq. 2.40), about X-X and Y-Y
  double J3 = 0.000407;  // kg m^2, about Z-Z
  // G.2 motor parameters (PMI U12M4).
  double r = 0.016;      // m, radius of the cylinder on the motor shaft
  double K = 0.11;       // N m/A, torque constant (= EMF constant in SI units, appendix F)
  double Jm = 0.00016;   // kg m^2, motor shaft inertia
  double Bm = 0.000135;  // N m/(rad/s), motor viscous friction
  // Gravity. The memo gives no value; 9.8 m/s^2 is the one its Table 2-1 is consistent with
  // (the reduced-model test reproduces the table to its last printed digit with it).
  double g = 9.8;  // m/s^2
  // Motor armature resistance, used only by voltage_input_parameters() (appendix F). The memo
  // does not give it, so it is a parameter with a stated default (issue 4): 1.0 ohm. Set
  // `plant.parameters.R` to your motor's value when driving the arm with voltages.
  double R = 1.0;  // ohm
  // A tendon counts as pushing (a domain violation) when its tension is below -tension_tolerance.
  // The margin only absorbs round-off around F = 0 (e.g. at rest with zero current).
  double tension_tolerance = 1e-9;  // N
};

// Appendix F, eq. (F.4): with L_a ~ 0 the voltage-driven motor has the structure of eq. (2.42)
// with B_m -> B_m + K^2/R and K -> K/R. The returned parameters make every model read the
// TendonCommand fields as voltages (V) instead of currents (A).
TendonParameters voltage_input_parameters(const TendonParameters& p);

}  // namespace cosim

#pragma once
// Steady-state control of AI Memo 617 section 5.4: the currents u_f that hold the arm at rest
// at (theta_f, phi_f, psi_f). With x_f = (theta_f, phi_f, psi_f, 0, 0, 0), eq. (5.1) f(x_f, u_f) =
// 0 gives three equations in the four currents (the accelerations theta_ddot, phi_ddot,
// psi_ddot of the full model, eq. 2.48); the fourth is eq. (5.14), sum_i u_fi = k (k = 7 A in
// the memo, chosen so that u_f >= 0 over the whole working space of eq. 6.1).
//
// The model is used only through TendonModel::evaluate(): at zero velocity the accelerations
// are affine in the currents (eqs. 2.42, B.6: M(q) q_ddot = gravity + sum_i c_i K I_i / r), so
// evaluating at u = 0 and at the four unit currents gives the three equations exactly (no step
// size, only round-off).
//
// Units: rad, A.

#include <array>
#include <stdexcept>
#include <string>

#include "tendon_model.hpp"
#include "tendon_setpoint.hpp"

namespace cosim {

// Thrown when the equations are solvable but some u_fi < 0 (a tendon would have to push,
// violating eq. 5.13); what() names every negative component and its value.
class TendonSteadyStateError : public std::runtime_error {
 public:
  TendonSteadyStateError(const std::string& what, std::array<double, 4> u_f)
      : std::runtime_error(what), u_f_(u_f) {}
  // The (infeasible) solution of the four equations, A.
  const std::array<double, 4>& u_f() const noexcept { return u_f_; }

 private:
  std::array<double, 4> u_f_;
};

struct TendonSteadyState {
  TendonCommand u_f;      // A, satisfies f(x_f, u_f) = 0 and sum = k
  double residual = 0.0;  // rad/s^2, max |acceleration| of the model at (x_f, u_f)
  TendonWrapping wrapping = TendonWrapping::kBothWrapped;  // geometry case at x_f
};

// model must be the full (6-state) model. Throws std::invalid_argument for a reduced model or
// a set-point outside the model's domain (singular angle), TendonSteadyStateError when some
// u_fi < 0, std::runtime_error when the three equations are singular.
TendonSteadyState steady_state_control(const TendonModel& model, const TendonJointSetpoint& sp,
                                       double k = 7.0);

}  // namespace cosim

#pragma once
// The reduced tendon-arm dynamics x_dot = F(x) + B(x) u of eq. (3.1) (eqs. 2.60-2.62) with the
// two Jacobians the costate equation (3.7) needs: A = df/dx and B = df/du.
//
// - B is exact: the reduced model is affine in the currents (eq. 3.1, eq. 3.18), so column j is
//   f(x, u + e_j) - f(x, u) for a 1 A increment, up to round-off (no truncation error).
// - A is by central differences. The lengths' third derivatives (needed by an analytic dA/dx of
//   the L-terms of eq. 2.57) are not carried by TendonJet, so an analytic A is not practical.
//   The model is quadratic in the rates (eq. 2.59), so the rate columns are exact up to
//   round-off; the angle columns have an O(h^2) truncation error. Default h = 1e-5 (rad, rad/s):
//   about cbrt(machine epsilon) times the O(1) scale of the angles, which balances truncation
//   (~h^2 |f'''|) against round-off (~eps |f| / h); the tests compare it with h = 1e-4.
//
// Units: SI (rad, rad/s, rad/s^2, A).

#include "planner_types.hpp"
#include "reduced_tendon_model.hpp"

namespace cosim {

class PlannerDynamics {
 public:
  explicit PlannerDynamics(TendonParameters p = {}, double jacobian_step = 1e-5);

  // f(x, u) of eq. (3.1). NaN components when the state is singular (|theta| or |phi| >= pi/2,
  // note after eq. 2.62). A slack tendon (negative tension of eq. 2.53) is not an error here:
  // the planner works on the model's equations of motion, the tension check is the plant's.
  PlanVec f(const PlanVec& x, const PlanVec& u) const;
  // A = df/dx by central differences with step `jacobian_step()` (see the header comment).
  PlanMat dfdx(const PlanVec& x, const PlanVec& u) const;
  // The same with an explicit step (tests compare two steps).
  PlanMat dfdx(const PlanVec& x, const PlanVec& u, double h) const;
  // B(x) = df/du (exact, the model is affine in u).
  PlanMat dfdu(const PlanVec& x) const;

  double jacobian_step() const noexcept { return h_; }
  const TendonParameters& parameters() const noexcept { return params_; }

 private:
  TendonParameters params_;
  ReducedTendonModel model_;
  double h_;
};

}  // namespace cosim

#pragma once
// The reduced system of NASA CR-66904 eqs. (105)-(107) (eta = 0, r = s, y10 = K r^2, no z-axis
// disturbance), a small pure model for testing the Table A-1 feedback:
//   r'   = w1                                  (105)
//   p'   = -r cos psi                          (106)
//   psi' = w2 / r + (r / p) sin psi + K r^2    (107),   K = -1/(2L) = -H/(2I)  (eq. 103)
// and, for integration, its rectangular form (the appendix's eqs. A-1..A-4: (z1, z3) = p at
// angle phi, (z2, z4) = r at angle Theta, psi = Theta - phi - pi), which has no 1/r, 1/p terms:
//   z1' = z2,  z2' = -K (z2^2 + z4^2) z4 - v1,  z3' = z4,  z4' = K (z2^2 + z4^2) z2 - v2.
// OCR/consistency decision: the appendix prints z2' = +K(...) z4 - v1 and z4' = -K(...) z2 - v2.
// Those signs contradict eq. (107): with (z2, z4) = r (cos Theta, sin Theta) they give
// r Theta' = w2 - K r^3, whereas eq. (92) with eta = 0, s = r, y10 = K r^2 (and directly eqs.
// 54, 56 with (y7, y8) = -(y2, y4) when r = s, eta = 0) gives r Theta' = w2 + K r^3. The signs
// above are the ones consistent with eqs. (54), (56), (92), (104) and (107).
//
// Units: as in cmg_polar_state.hpp (z1, z3, p in rad-s; z2, z4, r in rad; v, w in rad/s).

#include "cmg_polar_state.hpp"

namespace cosim {

struct PolarReducedState {  // (p, r, psi) of eqs. (105)-(107)
  double p = 0.0;
  double r = 0.0;
  double psi = 0.0;
};

struct ReducedRectState {  // (z1, z2, z3, z4) of eqs. (A-1)-(A-4)
  double z1 = 0.0, z2 = 0.0, z3 = 0.0, z4 = 0.0;
};

// K = -H / (2 I) (eq. 103: K = -1/(2L), L = I/H); -1000/26 = -38.46 1/(rad s) with the data.
constexpr double polar_k(double h = 1000.0, double i_gimbals = 13.0) {
  return -h / (2.0 * i_gimbals);
}

// Right-hand side of eqs. (105)-(107). Requires p > 0 and r > 0.
PolarReducedState polar_reduced_derivatives(const PolarReducedState& q, const PolarControl& w,
                                            double k);

// Polar coordinates of a rectangular state (psi = 0 where an angle is undefined, as in
// to_polar), and one rectangular state with given (p, r, psi) and position angle phi.
PolarReducedState to_polar(const ReducedRectState& z);
ReducedRectState from_polar(const PolarReducedState& q, double phi = 0.0);
// Theta, the angle of (z2, z4) (the one used by to_polar(z) for psi).
double velocity_angle(const ReducedRectState& z);

class PolarReducedModel {
 public:
  explicit PolarReducedModel(double k = polar_k()) : k_(k) {}

  ReducedRectState derivatives(const ReducedRectState& z, const GimbalFrameControl& v) const;
  // Classical RK4 over [0, h] in n_sub equal substeps with v held (zero-order hold of the
  // gimbal-frame control, as the physical gimbal rates are held).
  ReducedRectState step(const ReducedRectState& z, const GimbalFrameControl& v, double h,
                        int n_sub = 10) const;
  double k() const noexcept { return k_; }

 private:
  double k_;
};

}  // namespace cosim

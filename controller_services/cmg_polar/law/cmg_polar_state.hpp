#pragma once
// The transformed states of NASA CR-66904 section IV-G, eqs. (45)-(86), and back.
//
//   y1 = (I_x/H) x1, y2 = (I_x/H) x2   (45)     y7 =  x7 sin x9 + x8 cos x9   (48)
//   y3 = (I_y/H) x3, y4 = (I_y/H) x4   (46)     y8 = -x7 cos x9 + x8 sin x9   (49)
//   y5 = (I_z/H) x5, y6 = (I_z/H) x6   (47)     y9 = x9, y10 = x10           (50)
//   (y1, y3) = p (cos phi, sin phi)     (63, 64)
//   (y2, y4) = r (cos Theta, sin Theta) (63, 64)
//   (y7, y8) = s (cos sigma, sin sigma) (65)
//   psi = Theta - phi - pi (78),  eta = sigma - Theta - pi (86), both wrapped to (-pi, pi].
//
// OCR decisions:
//  * eqs. (45)-(47) print the factor as "I/H". It must be I_x/H, I_y/H, I_z/H: only then does
//    eq. (23) give eq. (54) y2' = y10 y8 - v1 and eq. (58) y6' = x7 u1 + x8 u2 + (I/H) u3, and the
//    text after Figure 17 says the p-scales "should be divided by 40" (= I_x/H) to give radians.
//  * eq. (52) prints v2 = u1 cos x9 + u2 sin x9; eqs. (56) and (60) (y8' = -u1 cos x9 + u2 sin x9
//    + y7 y10 = v2 + y7 y10) need v2 = -u1 cos x9 + u2 sin x9, used here (it is also
//    W2 I_y / H of eq. 27).
//  * The tan^-1 lines after eq. (65) are garbled; the angles are atan2 of the vectors above.
// Degenerate angles (a zero-length vector): the report assigns eta = 0 initially (after eq.
// 95); likewise psi = 0 when r = 0 (a state at rest "points" at the origin, so Table A-1 case 3
// accelerates it straight toward the origin) and when p = 0. These choices do not affect the
// round trip, since the vector's length is then 0.
//
// Units: I_x/H is in s (slug-ft^2 / ft-lb-s), so y1, y3, y5 and p are in rad-s, y2, y4, y6
// and r in rad (eq. 54: y2' = -v1 in rad/s); s, y7, y8 and the angles in rad; y10 in rad/s.

#include "cosim/types/cmg_types.hpp"

namespace cosim {

// What the transformation needs to know of the plant (defaults: the report's data).
struct CmgPolarScaling {
  double h = 1000.0;    // H, ft-lb-s
  double ix = 40000.0;  // I_x, slug-ft^2
  double iy = 40000.0;  // I_y
  double iz = 20000.0;  // I_z
};

struct CmgPolarState {
  double p = 0.0;                 // |(y1, y3)|, eq. (63)-(64)
  double r = 0.0;                 // |(y2, y4)|
  double psi = 0.0;               // Theta - phi - pi, eq. (78)
  double s = 0.0;                 // |(y7, y8)|, eq. (65)
  double eta = 0.0;               // sigma - Theta - pi, eq. (86)
  double phi = 0.0;               // angle of (y1, y3): needed to go back, not by the law
  double y5 = 0.0;                // (I_z/H) x5, eq. (47)
  double y6 = 0.0;                // (I_z/H) x6
  double y9 = 0.0;                // x9, eq. (50)
  double y10 = 0.0;               // x10
  double theta() const noexcept;  // Theta = psi + phi + pi (angle of (y2, y4))
  double sigma() const noexcept;  // sigma = eta + Theta + pi (angle of (y7, y8))
};

// Wraps an angle to (-pi, pi].
double wrap_angle(double a) noexcept;

CmgPolarState to_polar(const CmgState& x, const CmgPolarScaling& c = {});
CmgState from_polar(const CmgPolarState& q, const CmgPolarScaling& c = {});

// The control rotations: (v1, v2) from (u1, u2) by eqs. (51), (52 as corrected above); (w1, w2)
// from (v1, v2) by eqs. (79), (80); and their inverses (eqs. 81, 82 and the inverse of 51-52).
struct PolarControl {
  double w1 = 0.0;
  double w2 = 0.0;
};
struct GimbalFrameControl {
  double v1 = 0.0;
  double v2 = 0.0;
};
GimbalFrameControl v_from_u(double u1, double u2, double x9) noexcept;
void u_from_v(const GimbalFrameControl& v, double x9, double& u1, double& u2) noexcept;
PolarControl w_from_v(const GimbalFrameControl& v, double theta) noexcept;
GimbalFrameControl v_from_w(const PolarControl& w, double theta) noexcept;

}  // namespace cosim

#pragma once
// Set-points of the tendon arm (AI Memo 617, Lim 1981) in the two angle sets of the memo:
// (theta, phi, psi) of figure 2-3 / eq. (2.1), measured by the joint potentiometers, and
// (alpha, beta, psi) of figure 2-4, the polar description used by chapter 6 (eq. 6.1, tables
// 6-1 to 6-3).
//
// Derivation (the figure itself is not in the OCR text). By eq. (2.1), P' = S_z(psi) S_x(theta)
// S_y(phi) P, so the arm's own z' axis, written in fixed axes, is the third row of W:
//   e3^T S_x(theta) S_y(phi) = (cos(theta) sin(phi), -sin(theta), cos(theta) cos(phi)).
// Reading alpha as the tilt of the arm from the vertical z axis and beta as the azimuth of the
// tilted arm, with the first quadrant 0 < beta < pi/2 being theta > 0, phi > 0 (chapter 6,
// "Symmetry of the control trajectories"; figure 4-1 is in it):
//   sin(alpha) cos(beta) = cos(theta) sin(phi),  sin(alpha) sin(beta) = sin(theta),
//   cos(alpha) = cos(theta) cos(phi).
// Hence theta = asin(sin(alpha) sin(beta)), phi = atan2(sin(alpha) cos(beta), cos(alpha)).
// Check: (alpha, beta) = (30 deg, 45 deg) gives theta = 0.36137, phi = 0.38760, the target of
// figure 4-1 (theta_f = 0.3614, phi_f = 0.3876); beta = 0 gives theta = 0, phi = alpha.
// Decision: psi is the same number in both sets (the memo lists "alpha, beta, psi" with the
// same psi; table 6-2 varies psi at fixed alpha, beta, and its gains are reproduced with it).
// Note the fixed y coordinate of the arm's axis is -sin(alpha) sin(beta): beta is measured
// from +x towards -y in the fixed axes of section 2.2.1.
//
// Units: rad everywhere (the tool converts degrees at its boundary).

namespace cosim {

struct TendonJointSetpoint {
  double theta = 0.0;  // rad, about X-X (figure 2-3)
  double phi = 0.0;    // rad, about Y-Y
  double psi = 0.0;    // rad, twist about the arm's axis
};

struct TendonPolarSetpoint {
  double alpha = 0.0;  // rad, tilt of the arm from the vertical, 0 <= alpha <= pi/4 (eq. 6.1)
  double beta = 0.0;   // rad, azimuth of the tilt, 0 <= beta < 2 pi (eq. 6.1)
  double psi = 0.0;    // rad, twist, -pi/4 <= psi <= pi/4 (eq. 6.1)
};

TendonJointSetpoint to_joint(const TendonPolarSetpoint& s);
// beta is returned in [0, 2 pi); at alpha = 0 (upright) beta is undefined and returned as 0.
TendonPolarSetpoint to_polar(const TendonJointSetpoint& s);

}  // namespace cosim

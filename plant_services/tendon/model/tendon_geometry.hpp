#pragma once
// Tendon geometry of the full model (section 2.2.2, appendix A) and of the reduced model
// (eq. 2.52): the lengths l_i = Q_i P_i with their exact first and second partial derivatives
// with respect to q = (theta, phi, psi), and the moment vectors c_i such that the torque of
// tendon i about the joint centre O, in arm (primed) axes, is F_i c_i (eqs. 2.35-2.38, A.3-A.6,
// A.9-A.11, 2.50-2.51).
//
// Units: m for lengths and moment arms, rad for angles; derivatives in m/rad, m/rad^2.
//
// Every function here assumes the state is inside the domain (see full_geometry_domain_error).

#include <array>
#include <optional>
#include <string>

#include "tendon_jet.hpp"
#include "tendon_types.hpp"

namespace cosim {

struct TendonGeometry {
  std::array<TendonJet, 4> l;                   // l_i(q) with dl_i/dq and d2l_i/dq2 (m)
  std::array<std::array<double, 3>, 4> moment;  // c_i (m), arm axes: torque = F_i c_i
  TendonWrapping wrapping = TendonWrapping::kBothWrapped;
  double wrap12 = 0.0;  // omega + lambda (rad), eqs. (2.7)-(2.8); pair 1-2 unwrapped at >= 3pi/4
  double wrap34 = 0.0;  // omega' + lambda' (rad), eqs. (2.21)-(2.22); pair 3-4 likewise
};

// sin, cos of theta, phi, psi and tan(phi), computed once per model evaluation and shared by
// the domain check, the geometry and the equations of motion (they are the same numbers as
// std::sin(theta) etc. at every use, so sharing them changes no result).
struct TendonAngleTrig {
  double sth = 0.0, cth = 1.0, sph = 0.0, cph = 1.0, sps = 0.0, cps = 1.0, tph = 0.0;
};
TendonAngleTrig tendon_angle_trig(double theta, double phi, double psi);

// Why (theta, phi) is outside the full model's domain, or nothing when it is inside.
std::optional<std::string> full_geometry_domain_error(const TendonParameters& p, double theta,
                                                      double phi);
// The same with precomputed trigonometric functions: tr = tendon_angle_trig(theta, phi, any).
std::optional<std::string> full_geometry_domain_error(const TendonParameters& p, double theta,
                                                      double phi, const TendonAngleTrig& tr);

// Section 2.2.2 / appendix A geometry at q = (theta, phi, psi). The unwrapped cases of
// appendix A are selected by omega + lambda >= 3pi/4 and omega' + lambda' >= 3pi/4.
TendonGeometry full_tendon_geometry(const TendonParameters& p, double theta, double phi,
                                    double psi);
// The same with tr = tendon_angle_trig(theta, phi, psi).
TendonGeometry full_tendon_geometry(const TendonParameters& p, double theta, double phi,
                                    double psi, const TendonAngleTrig& tr);

// l_0 = l_i(0, 0, 0) of eq. (2.43), per tendon (pairs 1-2 and 3-4 differ unless a, b = s, t).
std::array<double, 4> full_rest_lengths(const TendonParameters& p);

// The reduced model's geometry, rho = 0 (eq. 2.49): lengths of eq. (2.52) (independent of psi)
// and the moment vectors read off eqs. (2.50)-(2.51) at psi = 0 (third component zero).
TendonGeometry reduced_tendon_geometry(const TendonParameters& p, double theta, double phi);

std::array<double, 4> reduced_rest_lengths(const TendonParameters& p);

}  // namespace cosim

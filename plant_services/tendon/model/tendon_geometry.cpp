#include "tendon_geometry.hpp"

#include <cmath>
#include <numbers>

namespace cosim {

namespace {

using Vec3 = std::array<double, 3>;

// 3pi/4: the angular position of every insertion Q_i on the rod, measured as in figures 2-7(a)
// and 2-8(a) (Q1 = (rho/sqrt2, -rho/sqrt2, b) in eq. A.1, Q3 = (rho/sqrt2, -rho/sqrt2, t) in
// eq. A.7).
constexpr double kInsertion = 0.75 * std::numbers::pi;
constexpr double kInvSqrt2 = 0.70710678118654752440;

Vec3 cross(const Vec3& u, const Vec3& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

// c = (OX x XP)/|XP| = (OX x OP)/|XP|: the torque about O of a unit tension pulling the arm at
// X (the break-off point R_i, or the insertion Q_i when unwrapped) towards P_i (eq. 2.35, A.3).
// The wrapped segment Q_i R_i is a helix, a geodesic of the rod, so a frictionless rod passes
// the full tension to R_i and this is the whole torque of the tendon.
Vec3 moment_vector(const Vec3& x, const Vec3& p) {
  const Vec3 c = cross(x, p);
  const double len = std::sqrt((p[0] - x[0]) * (p[0] - x[0]) + (p[1] - x[1]) * (p[1] - x[1]) +
                               (p[2] - x[2]) * (p[2] - x[2]));
  return {c[0] / len, c[1] / len, c[2] / len};
}

// The trigonometric functions of q as jets, from values computed once per evaluation: the same
// numbers as sin(TendonJet::variable(k, q_k)) etc. would give, without recomputing them.
struct AngleJets {
  TendonJet sth, cth, sph, cph, sps, cps, tph;
};
AngleJets angle_jets(const TendonAngleTrig& tr, const TendonJet& th, const TendonJet& ph,
                     const TendonJet& ps) {
  using jet_detail::apply;
  const double sec2 = 1.0 + tr.tph * tr.tph;
  return {apply(th, tr.sth, tr.cth, -tr.sth), apply(th, tr.cth, -tr.sth, -tr.cth),
          apply(ph, tr.sph, tr.cph, -tr.sph), apply(ph, tr.cph, -tr.sph, -tr.cph),
          apply(ps, tr.sps, tr.cps, -tr.sps), apply(ps, tr.cps, -tr.sps, -tr.cps),
          apply(ph, tr.tph, sec2, 2.0 * tr.tph * sec2)};
}

// The tendon lengths with their exact derivatives (T = TendonJet).
template <class T>
std::array<T, 4> full_lengths(const TendonParameters& p, const T& ps, const AngleJets& aj,
                              bool unwrapped12, bool unwrapped34) {
  using std::acos;
  using std::atan;
  using std::sqrt;
  using std::tan;
  const T &sth = aj.sth, &cth = aj.cth, &sph = aj.sph, &cph = aj.cph;
  const double rho2 = p.rho * p.rho;
  std::array<T, 4> l;
  if (!unwrapped12) {
    // Eqs. (2.13), (2.18): the tendon unrolled onto the tangent plane at R_i is a straight line
    // of height b +- a sin(theta) and width rho (3pi/4 - omega - lambda) + rho tan(lambda),
    // with omega = psi (eq. 2.7) and lambda from eq. (2.8).
    const T lam = acos(p.rho / (p.a * cth));
    const T w = kInsertion - ps - lam + tan(lam);
    const T rw2 = rho2 * (w * w);
    const T h1 = p.b + p.a * sth;
    const T h2 = p.b - p.a * sth;
    l[0] = sqrt(h1 * h1 + rw2);
    l[1] = sqrt(h2 * h2 + rw2);
  } else {
    // Eqs. (A.1), (A.2): straight from Q_i to P_i.
    const T &sps = aj.sps, &cps = aj.cps;
    const T common =
        p.a * p.a + p.b * p.b + rho2 + std::numbers::sqrt2 * p.rho * p.a * (cth * (cps - sps));
    const T ab2 = 2.0 * p.a * p.b * sth;
    l[0] = sqrt(common + ab2);
    l[1] = sqrt(common - ab2);
  }
  if (!unwrapped34) {
    // Eqs. (2.27), (2.32) with omega' = mu' - psi (2.21), tan mu' = tan phi sin theta (2.20)
    // and lambda' of eq. (2.22).
    const T k = sqrt(cph * cph + sph * sph * (sth * sth));
    const T lam = acos(p.rho / (p.s * k));
    const T mu = atan(aj.tph * sth);  // tan(phi) of the angle jets
    const T w = kInsertion - (mu - ps) - lam + tan(lam);
    const T rw2 = rho2 * (w * w);
    const T h3 = p.t + p.s * (sph * cth);
    const T h4 = p.t - p.s * (sph * cth);
    l[2] = sqrt(h3 * h3 + rw2);
    l[3] = sqrt(h4 * h4 + rw2);
  } else {
    // Eqs. (A.7), (A.8).
    const T &sps = aj.sps, &cps = aj.cps;
    const T common = p.s * p.s + p.t * p.t + rho2 +
                     std::numbers::sqrt2 * p.rho * p.s * (cph * (cps + sps)) +
                     std::numbers::sqrt2 * p.rho * p.s * (sph * sth * (sps - cps));
    const T st2 = 2.0 * p.s * p.t * (sph * cth);
    l[2] = sqrt(common + st2);
    l[3] = sqrt(common - st2);
  }
  return l;
}

template <class T>
std::array<T, 4> reduced_lengths(const TendonParameters& p, const T& th, const T& ph) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  // Eq. (2.52).
  const T sth = sin(th);
  const T spc = sin(ph) * cos(th);
  const double ab = p.a * p.a + p.b * p.b, st = p.s * p.s + p.t * p.t;
  return {sqrt(ab + 2.0 * p.a * p.b * sth), sqrt(ab - 2.0 * p.a * p.b * sth),
          sqrt(st + 2.0 * p.s * p.t * spc), sqrt(st - 2.0 * p.s * p.t * spc)};
}

}  // namespace

TendonAngleTrig tendon_angle_trig(double theta, double phi, double psi) {
  TendonAngleTrig t;
  t.sth = std::sin(theta), t.cth = std::cos(theta);
  t.sph = std::sin(phi), t.cph = std::cos(phi);
  t.sps = std::sin(psi), t.cps = std::cos(psi);
  t.tph = std::tan(phi);
  return t;
}

std::optional<std::string> full_geometry_domain_error(const TendonParameters& p, double theta,
                                                      double phi) {
  return full_geometry_domain_error(p, theta, phi, tendon_angle_trig(theta, phi, 0.0));
}

std::optional<std::string> full_geometry_domain_error(const TendonParameters& p, double theta,
                                                      double phi, const TendonAngleTrig& tr) {
  const double half_pi = 0.5 * std::numbers::pi;
  if (!(std::abs(theta) < half_pi)) return "|theta| >= pi/2: eq. (2.41) singular";
  if (!(std::abs(phi) < half_pi)) return "|phi| >= pi/2: eqs. (2.19)-(2.20) singular";
  if (!(p.a * tr.cth > p.rho)) return "a cos(theta) <= rho: lambda of eq. (2.8) undefined";
  const double k = std::sqrt(tr.cph * tr.cph + tr.sph * tr.sph * tr.sth * tr.sth);
  if (!(p.s * k > p.rho)) return "s k <= rho: lambda' of eq. (2.22) undefined";
  return std::nullopt;
}

TendonGeometry full_tendon_geometry(const TendonParameters& p, double theta, double phi,
                                    double psi) {
  return full_tendon_geometry(p, theta, phi, psi, tendon_angle_trig(theta, phi, psi));
}

TendonGeometry full_tendon_geometry(const TendonParameters& p, double theta, double phi,
                                    double psi, const TendonAngleTrig& tr) {
  const double sth = tr.sth, cth = tr.cth;
  const double sph = tr.sph, cph = tr.cph;
  const double sps = tr.sps, cps = tr.cps;
  TendonGeometry geo;

  // Pair 1-2: omega = psi (2.7), lambda (2.8).
  const double lam12 = std::acos(p.rho / (p.a * cth));
  geo.wrap12 = psi + lam12;
  // Pair 3-4: omega' = mu' - psi (2.21), lambda' (2.22).
  const double k = std::sqrt(cph * cph + sph * sph * sth * sth);
  const double lam34 = std::acos(p.rho / (p.s * k));
  const double mu = std::atan(tr.tph * sth);
  geo.wrap34 = mu - psi + lam34;
  const bool un12 = geo.wrap12 >= kInsertion;
  const bool un34 = geo.wrap34 >= kInsertion;
  geo.wrapping = un12 ? (un34 ? TendonWrapping::kBothUnwrapped : TendonWrapping::kPair12Unwrapped)
                      : (un34 ? TendonWrapping::kPair34Unwrapped : TendonWrapping::kBothWrapped);

  const TendonJet jth = TendonJet::variable(0, theta), jph = TendonJet::variable(1, phi),
                  jps = TendonJet::variable(2, psi);
  geo.l = full_lengths<TendonJet>(p, jps, angle_jets(tr, jth, jph, jps), un12, un34);

  // P'_1 = -P'_2 and P'_3 = -P'_4 in arm axes, eq. (2.6).
  const Vec3 p1{p.a * cth * sps, p.a * cth * cps, -p.a * sth};
  const Vec3 p2{-p1[0], -p1[1], -p1[2]};
  const Vec3 p3{-p.s * cph * cps - p.s * sth * sph * sps, p.s * cph * sps - p.s * sth * sph * cps,
                -p.s * cth * sph};
  const Vec3 p4{-p3[0], -p3[1], -p3[2]};

  Vec3 x1, x2, x3, x4;
  if (!un12) {
    // R_1, R_2: eqs. (2.9)-(2.11), (2.14)-(2.16).
    const double sig = geo.wrap12;
    const double den = 1.0 + (kInsertion - sig) / std::tan(lam12);
    x1 = {p.rho * std::sin(sig), p.rho * std::cos(sig), -p.a * sth + (p.b + p.a * sth) / den};
    x2 = {-x1[0], -x1[1], p.a * sth + (p.b - p.a * sth) / den};
  } else {
    // Q_1, Q_2 of eqs. (A.1)-(A.2).
    x1 = {p.rho * kInvSqrt2, -p.rho * kInvSqrt2, p.b};
    x2 = {-p.rho * kInvSqrt2, p.rho * kInvSqrt2, p.b};
  }
  if (!un34) {
    // R_3, R_4: eqs. (2.23)-(2.25), (2.28)-(2.30).
    const double sig = geo.wrap34;
    const double den = 1.0 + (kInsertion - sig) / std::tan(lam34);
    x3 = {-p.rho * std::cos(sig), -p.rho * std::sin(sig),
          -p.s * sph * cth + (p.t + p.s * sph * cth) / den};
    x4 = {-x3[0], -x3[1], p.s * sph * cth + (p.t - p.s * sph * cth) / den};
  } else {
    // Q_3, Q_4 of eqs. (A.7)-(A.8).
    x3 = {p.rho * kInvSqrt2, -p.rho * kInvSqrt2, p.t};
    x4 = {-p.rho * kInvSqrt2, p.rho * kInvSqrt2, p.t};
  }
  // These reproduce the bracketed coefficients of eqs. (2.36)-(2.38), (A.4)-(A.6), (A.9)-(A.11)
  // (the c_ij of appendix B); e.g. (R_1 x P_1)_z = rho a cos(theta) sin(lambda).
  geo.moment = {moment_vector(x1, p1), moment_vector(x2, p2), moment_vector(x3, p3),
                moment_vector(x4, p4)};
  return geo;
}

std::array<double, 4> full_rest_lengths(const TendonParameters& p) {
  const TendonGeometry g = full_tendon_geometry(p, 0.0, 0.0, 0.0);
  return {g.l[0].v, g.l[1].v, g.l[2].v, g.l[3].v};
}

TendonGeometry reduced_tendon_geometry(const TendonParameters& p, double theta, double phi) {
  TendonGeometry geo;
  geo.wrapping = TendonWrapping::kNotModelled;
  geo.l = reduced_lengths<TendonJet>(p, TendonJet::variable(0, theta), TendonJet::variable(1, phi));
  const double sth = std::sin(theta), cth = std::cos(theta);
  const double sph = std::sin(phi), cph = std::cos(phi);
  const double ab = p.a * p.b, st = p.s * p.t;
  // Right-hand sides of eqs. (2.50) (x' axis) and (2.51) (y' axis), per unit tension.
  geo.moment = {Vec3{-ab * cth / geo.l[0].v, 0.0, 0.0}, Vec3{ab * cth / geo.l[1].v, 0.0, 0.0},
                Vec3{st * sth * sph / geo.l[2].v, -st * cph / geo.l[2].v, 0.0},
                Vec3{-st * sth * sph / geo.l[3].v, st * cph / geo.l[3].v, 0.0}};
  return geo;
}

std::array<double, 4> reduced_rest_lengths(const TendonParameters& p) {
  const auto l = reduced_lengths<double>(p, 0.0, 0.0);
  return l;
}

}  // namespace cosim

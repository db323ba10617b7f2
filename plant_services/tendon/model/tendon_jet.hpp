#pragma once
// A second-order forward-mode differentiation number in three variables (theta, phi, psi):
// value, gradient and (symmetric) Hessian, propagated by the chain rule through every
// elementary operation. The tendon lengths l_i(theta, phi, psi) of eqs. (2.13), (2.18), (2.27),
// (2.32), (A.1), (A.2), (A.7), (A.8) and (2.52) are written once, templated on the scalar, and
// evaluated on TendonJet to get the exact dl_i/dq and d2l_i/dq2 needed by eqs. (2.44)-(2.45) and
// (2.53). This is the analytic chain rule carried out by the compiler, not a numerical
// difference: the derivatives are exact up to floating-point round-off.
//
// Units: whatever the arguments carry (the tendon model uses m and rad).

#include <array>
#include <cmath>

namespace cosim {

struct TendonJet {
  double v = 0.0;             // value
  std::array<double, 3> g{};  // d/dq_k
  std::array<double, 6> h{};  // d2/dq_i dq_j, packed (00, 01, 02, 11, 12, 22)

  TendonJet() = default;
  // A constant (zero derivatives); implicit so that literals mix freely with jets.
  TendonJet(double value) : v(value) {}  // NOLINT(google-explicit-constructor)

  // The independent variable number k (0 = theta, 1 = phi, 2 = psi) with value x.
  static TendonJet variable(int k, double x) {
    TendonJet j(x);
    j.g[static_cast<std::size_t>(k)] = 1.0;
    return j;
  }

  // Hessian entry (i, j) of the packed storage.
  double hess(int i, int j) const {
    static constexpr int kIndex[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    return h[static_cast<std::size_t>(kIndex[i][j])];
  }
};

namespace jet_detail {
// Pairs (i, j) of the packed Hessian.
inline constexpr int kRow[6] = {0, 0, 0, 1, 1, 2};
inline constexpr int kCol[6] = {0, 1, 2, 1, 2, 2};

// Chain rule for y = f(x): y' = f1 x', y'' = f1 x'' + f2 x' x'^T.
inline TendonJet apply(const TendonJet& x, double f0, double f1, double f2) {
  TendonJet y(f0);
  for (std::size_t k = 0; k < 3; ++k) y.g[k] = f1 * x.g[k];
  for (std::size_t k = 0; k < 6; ++k) {
    y.h[k] = f1 * x.h[k] +
             f2 * x.g[static_cast<std::size_t>(kRow[k])] * x.g[static_cast<std::size_t>(kCol[k])];
  }
  return y;
}
}  // namespace jet_detail

inline TendonJet operator+(const TendonJet& a, const TendonJet& b) {
  TendonJet y(a.v + b.v);
  for (std::size_t k = 0; k < 3; ++k) y.g[k] = a.g[k] + b.g[k];
  for (std::size_t k = 0; k < 6; ++k) y.h[k] = a.h[k] + b.h[k];
  return y;
}
inline TendonJet operator-(const TendonJet& a) {
  TendonJet y(-a.v);
  for (std::size_t k = 0; k < 3; ++k) y.g[k] = -a.g[k];
  for (std::size_t k = 0; k < 6; ++k) y.h[k] = -a.h[k];
  return y;
}
inline TendonJet operator-(const TendonJet& a, const TendonJet& b) { return a + (-b); }
inline TendonJet operator*(const TendonJet& a, const TendonJet& b) {
  using jet_detail::kCol;
  using jet_detail::kRow;
  TendonJet y(a.v * b.v);
  for (std::size_t k = 0; k < 3; ++k) y.g[k] = a.v * b.g[k] + b.v * a.g[k];
  for (std::size_t k = 0; k < 6; ++k) {
    const auto i = static_cast<std::size_t>(kRow[k]);
    const auto j = static_cast<std::size_t>(kCol[k]);
    y.h[k] = a.v * b.h[k] + b.v * a.h[k] + a.g[i] * b.g[j] + a.g[j] * b.g[i];
  }
  return y;
}
// Mixed jet-constant operations. They give the same numbers as promoting the constant to a jet
// (zero gradient and Hessian) and using the jet operations above, up to the sign of zero
// entries, without multiplying the zero derivatives out: most operations of the tendon lengths
// involve one constant.
inline TendonJet operator+(const TendonJet& a, double c) {
  TendonJet y = a;
  y.v = a.v + c;
  return y;
}
inline TendonJet operator+(double c, const TendonJet& a) {
  TendonJet y = a;
  y.v = c + a.v;
  return y;
}
inline TendonJet operator-(const TendonJet& a, double c) { return a + (-c); }
inline TendonJet operator-(double c, const TendonJet& a) { return c + (-a); }
inline TendonJet operator*(double c, const TendonJet& a) {
  TendonJet y(c * a.v);
  for (std::size_t k = 0; k < 3; ++k) y.g[k] = c * a.g[k];
  for (std::size_t k = 0; k < 6; ++k) y.h[k] = c * a.h[k];
  return y;
}
inline TendonJet operator*(const TendonJet& a, double c) {
  TendonJet y(a.v * c);
  for (std::size_t k = 0; k < 3; ++k) y.g[k] = a.g[k] * c;
  for (std::size_t k = 0; k < 6; ++k) y.h[k] = a.h[k] * c;
  return y;
}
// a / c = a * (1/c), as the jet division a * inverse(c) computes it.
inline TendonJet operator/(const TendonJet& a, double c) { return a * (1.0 / c); }

inline TendonJet inverse(const TendonJet& x) {
  const double r = 1.0 / x.v;
  return jet_detail::apply(x, r, -r * r, 2.0 * r * r * r);
}
inline TendonJet operator/(const TendonJet& a, const TendonJet& b) { return a * inverse(b); }
inline TendonJet operator/(double c, const TendonJet& b) { return c * inverse(b); }

inline TendonJet sqrt(const TendonJet& x) {
  const double s = std::sqrt(x.v);
  return jet_detail::apply(x, s, 0.5 / s, -0.25 / (s * x.v));
}
inline TendonJet sin(const TendonJet& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return jet_detail::apply(x, s, c, -s);
}
inline TendonJet cos(const TendonJet& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return jet_detail::apply(x, c, -s, -c);
}
// sin(x) and cos(x) from one std::sin and one std::cos (same numbers as sin(x), cos(x)).
struct TendonJetSinCos {
  TendonJet sin, cos;
};
inline TendonJetSinCos sincos(const TendonJet& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return {jet_detail::apply(x, s, c, -s), jet_detail::apply(x, c, -s, -c)};
}
inline TendonJet tan(const TendonJet& x) {
  const double t = std::tan(x.v);
  const double sec2 = 1.0 + t * t;
  return jet_detail::apply(x, t, sec2, 2.0 * t * sec2);
}
// d/dx acos x = -1/sqrt(1-x^2), d2/dx2 = -x/(1-x^2)^(3/2).
inline TendonJet acos(const TendonJet& x) {
  const double w = 1.0 - x.v * x.v;
  const double rs = 1.0 / std::sqrt(w);
  return jet_detail::apply(x, std::acos(x.v), -rs, -x.v * rs / w);
}
// d/dx atan x = 1/(1+x^2), d2/dx2 = -2x/(1+x^2)^2.
inline TendonJet atan(const TendonJet& x) {
  const double r = 1.0 / (1.0 + x.v * x.v);
  return jet_detail::apply(x, std::atan(x.v), r, -2.0 * x.v * r * r);
}

}  // namespace cosim

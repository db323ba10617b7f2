#include "polar_feedback_table.hpp"

#include <algorithm>
#include <cmath>

namespace cosim {

namespace {

double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

PolarControl limit(PolarControl w, const PolarTableParameters& t) {
  if (t.region == PolarControlRegion::kCircular) {
    const double n = std::hypot(w.w1, w.w2);
    if (n > t.alpha) {
      w.w1 *= t.alpha / n;
      w.w2 *= t.alpha / n;
    }
  } else {
    // The tables' entries are within the square except the compensating terms of Table A-2
    // (y10 s cos eta, y10 s sin eta), which the appendix assumes smaller than alpha; clamp.
    w.w1 = std::clamp(w.w1, -t.alpha, t.alpha);
    w.w2 = std::clamp(w.w2, -t.alpha, t.alpha);
  }
  return w;
}

}  // namespace

PolarTableResult polar_table_a2(double p, double r, double psi, double s, double eta, double y10,
                                const PolarTableParameters& t) {
  PolarTableResult out;
  if (p == 0.0 && r == 0.0) return out;
  const double a = t.alpha;
  const double curve = r * r / (2.0 * a);            // the braking curve p = r^2 / 2 alpha
  const double hold_psi = -y10 * s * std::cos(eta);  // w2 with psi' = 0 in eq. (92)
  const bool psi_zero = std::abs(psi) <= t.psi_zero_band;
  const bool on_curve = std::abs(p - curve) <= t.curve_band * curve;
  const double turn = -a * sgn(psi);
  PolarControl w;
  if (psi_zero) {
    if (p <= curve) {
      out.table_case = 1;
      w = {-a, hold_psi};
    } else {
      out.table_case = 3;
      w = {a, hold_psi};
    }
  } else if (std::abs(psi) >= t.psi_switch) {
    if (p >= curve) {
      out.table_case = 4;
    } else {
      out.table_case = 2;
    }
    w = {-a, turn};
  } else if (on_curve) {
    out.table_case = 6;
    w = {-a * std::cos(psi) + y10 * s * std::sin(eta), turn};
  } else if (p < curve) {
    out.table_case = 2;
    w = {-a, turn};
  } else {
    out.table_case = 5;
    w = {a, turn};
  }
  out.w = limit(w, t);
  return out;
}

PolarTableResult polar_table_a1(double p, double r, double psi, double k,
                                const PolarTableParameters& t) {
  // eta = 0, s = r, y10 = K r^2 (eq. 104 with C = 0): -y10 s cos eta = -K r^3 as in Table A-1.
  return polar_table_a2(p, r, psi, r, 0.0, k * r * r, t);
}

}  // namespace cosim

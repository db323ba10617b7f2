#include "solution_analysis.hpp"

#include <algorithm>
#include <cmath>

namespace cosim {

PairAnalysis analyse_pair(const ControlSequence& u, TendonPair pair, int accelerating, double u_max,
                          double tol) {
  PairAnalysis a;
  a.pair = pair;
  const int first = pair == TendonPair::k12 ? 0 : 2;
  a.accelerating = accelerating;
  a.decelerating = accelerating == first ? first + 1 : first;
  const auto ia = static_cast<std::size_t>(a.accelerating);
  const auto id = static_cast<std::size_t>(a.decelerating);
  const double band = tol * u_max;
  int bang = 0, last_sign = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double ua = u[k][ia], ud = u[k][id];
    const bool acc = ua >= u_max - band && ud <= band;
    const bool dec = ud >= u_max - band && ua <= band;
    if (acc || dec) ++bang;
    if (a.switch_cell < 0 && ua < u_max - band) a.switch_cell = static_cast<int>(k);
    const double d = ua - ud;
    if (std::abs(d) > band) {
      const int sgn = d > 0.0 ? 1 : -1;
      if (last_sign != 0 && sgn != last_sign) ++a.switches;
      last_sign = sgn;
    }
  }
  a.saturated = u.empty() ? 0.0 : static_cast<double>(bang) / static_cast<double>(u.size());
  return a;
}

HamiltonianProfile normalised_hamiltonian(const PlannerDynamics& dyn, const ControlSequence& u,
                                          const PenaltyGradient& g) {
  HamiltonianProfile h;
  std::vector<double> sigma(u.size());
  double mean = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    // p^T f at both ends of the cell (u is constant on it), averaged: a cell-centred value.
    const PlanVec f0 = dyn.f(g.x[k], u[k]), f1 = dyn.f(g.x[k + 1], u[k]);
    double s = 0.0;
    for (std::size_t i = 0; i < 4; ++i) s += 0.5 * (g.p[k][i] * f0[i] + g.p[k + 1][i] * f1[i]);
    sigma[k] = s;
    mean += s;
  }
  if (u.empty()) return h;
  mean /= static_cast<double>(u.size());
  h.lambda = -1.0 / mean;
  h.H.resize(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    h.H[k] = 1.0 + h.lambda * sigma[k];
    h.max_abs = std::max(h.max_abs, std::abs(h.H[k]));
  }
  return h;
}

}  // namespace cosim

#include "parabolic_line_search.hpp"

#include <cmath>

namespace cosim {

LineSearchResult parabolic_line_search(const std::function<double(double)>& J_of_alpha, double J0,
                                       double alpha_trial, int max_evaluations) {
  LineSearchResult r{0.0, J0, 0};
  auto eval = [&](double a) {
    ++r.evaluations;
    const double j = J_of_alpha(a);
    if (j < r.J) r.J = j, r.alpha = a;
    return std::isfinite(j) ? j : INFINITY;
  };
  // Points a0 < a1 < a2 with J(a1) < J(a0), J(a1) <= J(a2): the parabola through them has its
  // minimum inside [a0, a2].
  double a0 = 0.0, j0 = J0;
  double a1 = alpha_trial, j1 = eval(a1);
  while (!(j1 < j0)) {  // shrink until J decreases
    if (r.evaluations >= max_evaluations) return r;
    a1 *= 0.5;
    j1 = eval(a1);
  }
  double a2 = 2.0 * a1, j2 = eval(a2);
  while (j2 < j1) {  // expand while J keeps decreasing
    if (r.evaluations >= max_evaluations) return r;
    a0 = a1, j0 = j1;
    a1 = a2, j1 = j2;
    a2 = 2.0 * a1;
    j2 = eval(a2);
  }
  // Vertex of the parabola through (a0, j0), (a1, j1), (a2, j2).
  const double d01 = (j1 - j0) / (a1 - a0), d12 = (j2 - j1) / (a2 - a1);
  const double curv = (d12 - d01) / (a2 - a0);
  if (curv > 0.0 && std::isfinite(curv) && r.evaluations < max_evaluations) {
    const double av = 0.5 * (a0 + a1) - d01 / (2.0 * curv);
    if (av > a0 && av < a2 && av != a1) eval(av);
  }
  return r;
}

}  // namespace cosim

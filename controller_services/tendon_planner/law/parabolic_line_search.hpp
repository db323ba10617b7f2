#pragma once
// The one-dimensional search of section 4.3 ("Method of finding alpha^i"): fit a parabola to
// three values of J(alpha), chosen so that the parabola's minimum falls between the two extreme
// alphas, and take the alpha that minimises the parabola (eq. 4.9's alpha^i).
//
// Bracketing: starting from alpha = 0 (J0 known) and a trial alpha, halve the trial while J does
// not decrease, double it while J keeps decreasing; the three points (0 or the previous trial,
// the best, the next) then bracket the minimum. The vertex is evaluated, and the best alpha
// seen (vertex or bracket point) is returned, so J never increases.

#include <functional>

namespace cosim {

struct LineSearchResult {
  double alpha = 0.0;  // 0 when no decrease was found
  double J = 0.0;      // J(alpha)
  int evaluations = 0;
};

LineSearchResult parabolic_line_search(const std::function<double(double)>& J_of_alpha, double J0,
                                       double alpha_trial, int max_evaluations = 30);

}  // namespace cosim

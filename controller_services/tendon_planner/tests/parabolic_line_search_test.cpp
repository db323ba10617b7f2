// The parabolic one-dimensional search of section 4.3.

#include "parabolic_line_search.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim {
namespace {

TEST(PlannerParabolicLineSearch, FindsTheVertexOfAParabolaExactly) {
  const auto j = [](double a) { return (a - 3.0) * (a - 3.0) + 1.0; };
  const LineSearchResult r = parabolic_line_search(j, j(0.0), 1.0);
  EXPECT_NEAR(r.alpha, 3.0, 1e-12);
  EXPECT_NEAR(r.J, 1.0, 1e-12);
}

TEST(PlannerParabolicLineSearch, ShrinksATooLongTrialStep) {
  const auto j = [](double a) { return (a - 0.01) * (a - 0.01); };
  const LineSearchResult r = parabolic_line_search(j, j(0.0), 1.0);
  EXPECT_NEAR(r.alpha, 0.01, 1e-12);
}

TEST(PlannerParabolicLineSearch, NeverIncreasesJOnANonQuadratic) {
  const auto j = [](double a) { return std::pow(a - 2.0, 4) + 0.1 * a; };
  const LineSearchResult r = parabolic_line_search(j, j(0.0), 0.5);
  EXPECT_LT(r.J, j(0.0));
  EXPECT_GT(r.alpha, 1.0);
  EXPECT_LT(r.alpha, 3.0);
}

TEST(PlannerParabolicLineSearch, ReturnsZeroWhenNoDecreaseExists) {
  const auto j = [](double a) { return a * a; };
  const LineSearchResult r = parabolic_line_search(j, 0.0, 1.0);
  EXPECT_EQ(r.alpha, 0.0);
  EXPECT_EQ(r.J, 0.0);
}

}  // namespace
}  // namespace cosim

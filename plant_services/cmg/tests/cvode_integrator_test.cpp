// Unit tests of the CVODE wrapper: exact solutions, exception propagation through the C
// callback, typed CVODE errors and bit-determinism.
#include "cvode_integrator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim {
namespace {

class CvodeMethods : public ::testing::TestWithParam<CvodeMethod> {};

CvodeSettings settings_for(CvodeMethod m) {
  CvodeSettings s;
  s.method = m;
  return s;
}

// x' = -x, x(0) = 1: x(t) = exp(-t). Ten advances of 0.1 s, each restarted by CVodeReInit.
// Tolerance 1e-8 relative: CVODE controls the local error (rtol = 1e-10); the global error
// is typically 10-100 rtol (measured: Adams ~1e-10, BDF ~4e-9 relative).
TEST_P(CvodeMethods, ExponentialDecayMatchesExactSolution) {
  CvodeIntegrator integ(
      1, [](double, const double* x, double* xdot) { xdot[0] = -x[0]; }, settings_for(GetParam()));
  double x = 1.0;
  for (int k = 0; k < 10; ++k) {
    const double t0 = 0.1 * k;
    const double t1 = 0.1 * (k + 1);
    integ.advance(t0, t1, &x);
    EXPECT_NEAR(x, std::exp(-t1), 1e-8 * std::exp(-t1)) << "t = " << t1;
  }
  EXPECT_EQ(integ.statistics().advances, 10);
  EXPECT_GT(integ.statistics().steps, 10);
  EXPECT_GE(integ.statistics().rhs_evals, integ.statistics().steps);
}

// x'' = -w^2 x, w = 2 pi, (x, v)(0) = (1, 0): x = cos(wt), v = -w sin(wt); two periods in 1 ms
// advances (the co-simulation step). State tolerance (amplitude 1, velocity scaled by w):
// Adams 1e-7; BDF 1e-6, because each of the 2000 restarts (CVodeReInit) begins BDF at order 1
// with tiny steps and the local errors add up (measured 3e-7) -- one reason Adams is the
// default for the non-stiff CMG model.
TEST_P(CvodeMethods, HarmonicOscillatorMatchesExactSolution) {
  const double w = 2.0 * std::numbers::pi;
  CvodeIntegrator integ(
      2,
      [w](double, const double* x, double* xdot) {
        xdot[0] = x[1];
        xdot[1] = -w * w * x[0];
      },
      settings_for(GetParam()));
  std::array<double, 2> x{1.0, 0.0};
  const double h = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    integ.advance(k * h, (k + 1) * h, x.data());
  }
  const double t = 2000 * h;
  const double tol = GetParam() == CvodeMethod::kBdf ? 1e-6 : 1e-7;
  std::printf("oscillator error after 2 s: x %.2e, v/w %.2e\n", std::abs(x[0] - std::cos(w * t)),
              std::abs(x[1] / w + std::sin(w * t)));
  EXPECT_NEAR(x[0], std::cos(w * t), tol);
  EXPECT_NEAR(x[1] / w, -std::sin(w * t), tol);
}

std::string method_name(const ::testing::TestParamInfo<CvodeMethod>& p) {
  return p.param == CvodeMethod::kBdf ? "Bdf" : "Adams";
}

INSTANTIATE_TEST_SUITE_P(BdfAndAdams, CvodeMethods,
                         ::testing::Values(CvodeMethod::kBdf, CvodeMethod::kAdams), method_name);

TEST(CvodeIntegrator, ZeroLengthAdvanceLeavesStateUnchanged) {
  CvodeIntegrator integ(1, [](double, const double* x, double* xdot) { xdot[0] = -x[0]; });
  double x = 0.25;
  integ.advance(1.0, 1.0, &x);
  EXPECT_EQ(x, 0.25);
  EXPECT_EQ(integ.statistics().advances, 0);
}

TEST(CvodeIntegrator, RejectsInvalidArguments) {
  auto rhs = [](double, const double*, double* xdot) { xdot[0] = 0.0; };
  EXPECT_THROW(CvodeIntegrator(0, rhs), std::invalid_argument);
  EXPECT_THROW(CvodeIntegrator(1, Rhs{}), std::invalid_argument);
  CvodeSettings bad;
  bad.rtol = -1.0;
  EXPECT_THROW(CvodeIntegrator(1, rhs, bad), std::invalid_argument);
  CvodeIntegrator integ(1, rhs);
  double x = 0.0;
  EXPECT_THROW(integ.advance(1.0, 0.5, &x), std::invalid_argument);
}

// An exception thrown inside the RHS must not cross CVODE's C frames; advance() rethrows the
// very same exception afterwards, and the integrator stays usable.
TEST(CvodeIntegrator, RethrowsExceptionFromRhs) {
  bool fail = true;
  CvodeIntegrator integ(1, [&fail](double t, const double* x, double* xdot) {
    if (fail && t > 0.05) throw std::domain_error("rhs refused t > 0.05");
    xdot[0] = -x[0];
  });
  double x = 1.0;
  try {
    integ.advance(0.0, 0.1, &x);
    FAIL() << "expected std::domain_error";
  } catch (const std::domain_error& e) {
    EXPECT_STREQ(e.what(), "rhs refused t > 0.05");
  }
  fail = false;
  x = 1.0;
  integ.advance(0.0, 0.1, &x);
  EXPECT_NEAR(x, std::exp(-0.1), 1e-9);
}

// An exception at the very first RHS call (CV_FIRST_RHSFUNC_ERR inside CVODE) is rethrown too.
TEST(CvodeIntegrator, RethrowsExceptionFromFirstRhsCall) {
  CvodeIntegrator integ(1, [](double, const double*, double*) { throw std::runtime_error("x"); });
  double x = 1.0;
  EXPECT_THROW(integ.advance(0.0, 1.0, &x), std::runtime_error);
}

// Too few internal steps allowed for the interval: CVODE returns CV_TOO_MUCH_WORK, reported as
// a CvodeError carrying the flag, its name and the time reached.
TEST(CvodeIntegrator, ReportsCvodeFailureAsCvodeError) {
  CvodeSettings s;
  s.max_num_steps = 5;
  CvodeIntegrator integ(
      1, [](double, const double* x, double* xdot) { xdot[0] = -x[0]; }, s);
  double x = 1.0;
  try {
    integ.advance(0.0, 100.0, &x);
    FAIL() << "expected CvodeError";
  } catch (const CvodeError& e) {
    EXPECT_EQ(e.flag_name(), "CV_TOO_MUCH_WORK");
    EXPECT_LT(e.flag(), 0);
    EXPECT_GT(e.t(), 0.0);
    EXPECT_LT(e.t(), 100.0);
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
  }
}

// Same inputs -> bit-identical outputs: two integrators, and one integrator reused after
// unrelated work (CVodeReInit forgets all history).
TEST(CvodeIntegrator, AStepThatDoesNotMoveTheStateIsAnErrorNotSuccess) {
  // x1' = x2, x2' = 0 from x2 = 1e300 (a hostile initial rate): CVode returns CV_SUCCESS
  // with the state unchanged after "t + h = t" warnings; the advance must fail instead.
  for (const CvodeMethod m : {CvodeMethod::kAdams, CvodeMethod::kBdf}) {
    CvodeIntegrator integ(
        2,
        [](double, const double* x, double* xdot) {
          xdot[0] = x[1];
          xdot[1] = 0;
        },
        settings_for(m));
    std::array<double, 2> x{0.0, 1e300};
    try {
      integ.advance(0.0, 0.005, x.data());
      // Integrated after all: then x1 moved as x2 * t says.
      EXPECT_NEAR(x[0], 5e297, 1e285);
    } catch (const CvodeError& e) {
      // Adams (the plants' default) is the one that returned CV_SUCCESS; BDF's Newton fails
      // with an error of its own (CV_CONV_FAILURE).
      if (m == CvodeMethod::kAdams) {
        EXPECT_NE(std::string(e.what()).find("not integrated"), std::string::npos) << e.what();
      }
      EXPECT_EQ(x[0], 0.0);  // the caller's state is left as it was
    }
  }
  // A rate that CVODE can integrate still goes through (1e290 did before as well).
  CvodeIntegrator ok(
      2,
      [](double, const double* x, double* xdot) {
        xdot[0] = x[1];
        xdot[1] = 0;
      },
      settings_for(CvodeMethod::kBdf));
  std::array<double, 2> y{0.0, 1.0};
  ok.advance(0.0, 0.005, y.data());
  EXPECT_NEAR(y[0], 0.005, 1e-9);
}

TEST(CvodeIntegrator, IsBitDeterministic) {
  auto rhs = [](double t, const double* x, double* xdot) {
    xdot[0] = x[1];
    xdot[1] = -std::sin(x[0]) + 0.1 * std::cos(3.0 * t);
  };
  auto run = [](CvodeIntegrator& integ) {
    std::array<double, 2> x{0.3, -0.2};
    for (int k = 0; k < 500; ++k) integ.advance(k * 1e-2, (k + 1) * 1e-2, x.data());
    return x;
  };
  for (CvodeMethod m : {CvodeMethod::kAdams, CvodeMethod::kBdf}) {
    CvodeIntegrator a(2, rhs, settings_for(m));
    CvodeIntegrator b(2, rhs, settings_for(m));
    const auto xa = run(a);
    std::array<double, 2> other{5.0, 5.0};
    a.advance(0.0, 3.0, other.data());  // unrelated work in between
    const auto xa2 = run(a);
    const auto xb = run(b);
    EXPECT_EQ(std::memcmp(xa.data(), xb.data(), sizeof(xa)), 0);
    EXPECT_EQ(std::memcmp(xa.data(), xa2.data(), sizeof(xa)), 0);
  }
}

TEST(CvodeIntegrator, IsMovable) {
  CvodeIntegrator a(1, [](double, const double* x, double* xdot) { xdot[0] = -x[0]; });
  CvodeIntegrator b = std::move(a);
  double x = 1.0;
  b.advance(0.0, 1.0, &x);
  EXPECT_NEAR(x, std::exp(-1.0), 1e-9);
}

}  // namespace
}  // namespace cosim

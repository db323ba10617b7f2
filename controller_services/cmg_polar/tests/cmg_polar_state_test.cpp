// Unit tests of the polar transformation (NASA CR-66904 eqs. 45-86): round trip, and the
// transformed dynamics (eqs. 87-93) against eq. (23) by central differences, which checks the
// OCR decisions (I_x/H scaling, the sign of v2 in eq. 52).
#include "cmg_polar_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cmg_simplified_model.hpp"
#include "polar_reduced_model.hpp"

namespace cosim {
namespace {

CmgState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CmgState x;
  x.theta_x = 1e-3 * u(rng);
  x.theta_x_dot = 2e-3 * u(rng);
  x.theta_y = 1e-3 * u(rng);
  x.theta_y_dot = 2e-3 * u(rng);
  x.theta_z = 1e-3 * u(rng);
  x.theta_z_dot = 1e-3 * u(rng);
  x.theta1 = 0.05 * u(rng);
  x.theta2 = 0.05 * u(rng);
  x.theta3 = 3.0 * u(rng);
  x.theta3_dot = 0.1 * u(rng);
  return x;
}

void expect_states_near(const CmgState& a, const CmgState& b, double tol) {
#define COSIM_EXPECT_FIELD(name) EXPECT_NEAR(a.name, b.name, tol) << #name;
  COSIM_CMG_STATE_FIELDS(COSIM_EXPECT_FIELD)
#undef COSIM_EXPECT_FIELD
}

// from_polar(to_polar(x)) = x to 1e-15 (absolute; the states are <= 3), including zero vectors.
TEST(CmgPolarState, RoundTrip) {
  std::mt19937 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const CmgState x = random_state(rng);
    expect_states_near(from_polar(to_polar(x)), x, 1e-15);
  }
  CmgState rest;  // p > 0, r = s = 0
  rest.theta_x = 7.5e-4;
  const CmgPolarState q = to_polar(rest);
  EXPECT_EQ(q.psi, 0.0);                   // at rest the velocity angle is taken toward the origin
  EXPECT_EQ(q.eta, 0.0);                   // the report's eta = 0 before any motion
  EXPECT_NEAR(q.p, 40.0 * 7.5e-4, 1e-15);  // I_x / H = 40 s (the report's "divide by 40")
  expect_states_near(from_polar(q), rest, 1e-18);
  expect_states_near(from_polar(to_polar(CmgState{})), CmgState{}, 0.0);
}

TEST(CmgPolarState, ControlRotationsInvert) {
  const GimbalFrameControl v = v_from_u(0.03, -0.07, 0.4);
  double u1 = 0.0, u2 = 0.0;
  u_from_v(v, 0.4, u1, u2);
  EXPECT_NEAR(u1, 0.03, 1e-16);
  EXPECT_NEAR(u2, -0.07, 1e-16);
  const GimbalFrameControl v2 = v_from_w(w_from_v(v, 1.1), 1.1);
  EXPECT_NEAR(v2.v1, v.v1, 1e-16);
  EXPECT_NEAR(v2.v2, v.v2, 1e-16);
}

// eqs. (87), (88), (89), (92), (93) and (91') against central differences of to_polar along
// the eq. (23) vector field, at random states and commands (relative 1e-5).
TEST(CmgPolarState, TransformedDynamicsMatchEq23) {
  const CmgSimplifiedModel model;
  const double L = 13.0 / 1000.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uu(-0.0872, 0.0872);
  for (int i = 0; i < 200; ++i) {
    const CmgState x = random_state(rng);
    const CmgCommand u{uu(rng), uu(rng), 2.0 * uu(rng)};
    const CmgState dx = model.derivatives(x, u, CmgDisturbance{});
    const double e = 1e-7;
    auto moved = [&](double c) {
      CmgState y = x;
#define COSIM_MOVE_FIELD(name) y.name += c * dx.name;
      COSIM_CMG_STATE_FIELDS(COSIM_MOVE_FIELD)
#undef COSIM_MOVE_FIELD
      return to_polar(y);
    };
    const CmgPolarState qp = moved(e), qm = moved(-e), q = to_polar(x);
    const PolarControl w = w_from_v(v_from_u(u.u1, u.u2, x.theta3), q.theta());
    auto check = [&](double fd, double expected, const char* what) {
      EXPECT_NEAR(fd, expected, 1e-5 * (std::abs(expected) + 1e-3)) << what << " at " << i;
    };
    check((qp.p - qm.p) / (2 * e), -q.r * std::cos(q.psi), "p' (87)");
    check((qp.r - qm.r) / (2 * e), w.w1 - q.y10 * q.s * std::sin(q.eta), "r' (88)");
    check((qp.s - qm.s) / (2 * e), w.w2 * std::sin(q.eta) + w.w1 * std::cos(q.eta), "s' (89)");
    check(wrap_angle(qp.psi - qm.psi) / (2 * e),
          q.y10 * q.s / q.r * std::cos(q.eta) + w.w2 / q.r + q.r / q.p * std::sin(q.psi),
          "psi' (92)");
    check(wrap_angle(qp.eta - qm.eta) / (2 * e),
          q.y10 * (1.0 - q.s / q.r * std::cos(q.eta)) +
              (-w.w1 * std::sin(q.eta) + w.w2 * std::cos(q.eta)) / q.s - w.w2 / q.r,
          "eta' (93)");
    check((qp.y6 - qm.y6) / (2 * e),
          L * u.u3 + q.s * (w.w2 * std::sin(q.eta) + w.w1 * std::cos(q.eta)), "y6' (91')");
  }
}

// The rectangular reduced model (A-1..A-4, signs as decided) against eqs. (105)-(107).
TEST(PolarReducedModel, RectangularFormMatchesEqs105To107) {
  const PolarReducedModel model;
  const PolarReducedState q{0.03, 0.02, 0.7};
  const ReducedRectState z = from_polar(q, -0.4);
  const PolarControl w{0.05, -0.03};
  const GimbalFrameControl v = v_from_w(w, velocity_angle(z));
  const ReducedRectState dz = model.derivatives(z, v);
  const double e = 1e-7;
  auto at = [&](double c) {
    return to_polar(
        ReducedRectState{z.z1 + c * dz.z1, z.z2 + c * dz.z2, z.z3 + c * dz.z3, z.z4 + c * dz.z4});
  };
  const PolarReducedState qp = at(e), qm = at(-e);
  const PolarReducedState d = polar_reduced_derivatives(q, w, model.k());
  EXPECT_NEAR((qp.p - qm.p) / (2 * e), d.p, 1e-6);
  EXPECT_NEAR((qp.r - qm.r) / (2 * e), d.r, 1e-6);
  EXPECT_NEAR((qp.psi - qm.psi) / (2 * e), d.psi, 1e-5);
  EXPECT_NEAR(model.k(), -1000.0 / 26.0, 1e-12);
}

}  // namespace
}  // namespace cosim

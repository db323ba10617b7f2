// The held-current stepper and the constant-current response table. SI units.

#include <gtest/gtest.h>

#include <cmath>

#include "full_tendon_model.hpp"
#include "reduced_tendon_model.hpp"
#include "tendon_simulation.hpp"

namespace cosim {
namespace {

TEST(TendonStepper, IsDeterministicAndIndependentOfHistory) {
  const FullTendonModel model;
  TendonPlantStepper a(model), b(model);
  TendonState x;
  const TendonCommand u{0.0, 4.0, 0.0, 4.0};
  a.step(x, {1.0, 1.0, 1.0, 1.0}, 0.0, 0.005);  // some other history first
  const TendonStepResult ra = a.step(x, u, 0.0, 0.005);
  const TendonStepResult rb = b.step(x, u, 0.0, 0.005);
  EXPECT_EQ(ra.state.theta, rb.state.theta);
  EXPECT_EQ(ra.state.psi_dot, rb.state.psi_dot);
  EXPECT_EQ(ra.outputs.F, rb.outputs.F);
}

TEST(TendonStepper, ZeroStepReturnsTheStateAndNegativeStepThrows) {
  const ReducedTendonModel model;
  TendonPlantStepper s(model);
  TendonState x;
  x.theta = 0.1;
  x.psi = 0.3;  // not part of the reduced state: carried through unchanged
  const TendonStepResult r = s.step(x, {0.0, 4.0, 0.0, 4.0}, 0.0, 0.0);
  EXPECT_EQ(r.state.theta, 0.1);
  EXPECT_THROW(s.step(x, {}, 0.0, -1.0), std::invalid_argument);
  const TendonStepResult r2 = s.step(x, {0.0, 4.0, 0.0, 4.0}, 0.0, 0.005);
  EXPECT_EQ(r2.state.psi, 0.3);
  EXPECT_GT(r2.state.theta_dot, 0.0);
}

// Default settings (rtol 1e-8) agree with tight ones far below Table 2-1's printed digits.
TEST(TendonStepper, DefaultSettingsResolveTheTableDigits) {
  const FullTendonModel model;
  CvodeSettings tight = default_tendon_cvode_settings();
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  const TendonCommand u{0.0, 4.0, 0.0, 4.0};
  const auto a = simulate_constant(model, {}, u, 0.18, 0.01, default_tendon_cvode_settings(),
                                   TendonDomainPolicy::kContinue);
  const auto b = simulate_constant(model, {}, u, 0.18, 0.01, tight, TendonDomainPolicy::kContinue);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k].state.theta, b[k].state.theta, 1e-6);
    EXPECT_NEAR(a[k].state.psi_dot, b[k].state.psi_dot, 1e-5);
  }
}

TEST(TendonSimulation, SamplesAtExactMultiplesWithOutputs) {
  const FullTendonModel model;
  const auto t = simulate_constant(model, {}, {0.0, 4.0, 0.0, 4.0}, 0.05, 0.005);
  ASSERT_EQ(t.size(), 11u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k].t, static_cast<double>(k) * 0.005);
    // r gamma = l0 - l, eq. (2.43); tendon 2 is pulled in by its motor: gamma_2 > 0.
    if (k > 0) {
      EXPECT_GT(t[k].outputs.gamma[1], 0.0);
    }
  }
  EXPECT_EQ(t[0].outputs.gamma[1], 0.0);
  EXPECT_THROW(simulate_constant(model, {}, {}, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(simulate_constant(model, {}, {}, -0.1, 0.01), std::invalid_argument);
}

TEST(TendonParameters, VoltageInputsFollowAppendixF) {
  TendonParameters p;
  p.R = 2.0;
  const TendonParameters v = voltage_input_parameters(p);
  EXPECT_DOUBLE_EQ(v.Bm, p.Bm + p.K * p.K / 2.0);
  EXPECT_DOUBLE_EQ(v.K, p.K / 2.0);
  EXPECT_DOUBLE_EQ(TendonParameters{}.g, 9.8);
  // A voltage-driven arm at rest under V: same initial acceleration as under current V/R
  // (back-EMF vanishes at rest), more damping once moving.
  const ReducedTendonModel volt(v), amp(p);
  const TendonState rest;
  EXPECT_NEAR(volt.derivatives(rest, {0.0, 8.0, 0.0, 8.0}).theta_dot,
              amp.derivatives(rest, {0.0, 4.0, 0.0, 4.0}).theta_dot, 1e-12);
}

}  // namespace
}  // namespace cosim

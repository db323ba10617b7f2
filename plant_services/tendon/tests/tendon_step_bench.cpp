// Cost of one 5 ms held-current step (default settings) of the full and reduced tendon models
// from a moving state of Table 2-1's trajectory. Not a test: run bin/tendon_step_bench.

#include <benchmark/benchmark.h>

#include "full_tendon_model.hpp"
#include "reduced_tendon_model.hpp"
#include "tendon_plant_stepper.hpp"

namespace cosim {
namespace {

TendonState moving_state() {
  TendonState x;  // ~80 ms into Table 2-1(a)
  x.theta = 0.1313, x.phi = 0.1081, x.psi = -0.0378;
  x.theta_dot = 3.3141, x.phi_dot = 2.7828, x.psi_dot = -1.2073;
  return x;
}

// Arg 0: default settings (rtol 1e-8); arg 1: rtol 1e-6, atol 1e-8 for comparison only. That is
// NOT accurate enough: over Table 2-1's 180 ms its largest state error is ~1.7e-4 (rad/s), the
// size of the tests' 1.5e-4 tolerance, and psi_dot is off by ~1e-4 against the stepper test's
// 1e-5 budget (the default's errors are ~1.4e-6).
template <class Model>
void BM_Step(benchmark::State& state) {
  const Model model;
  CvodeSettings settings = default_tendon_cvode_settings();
  if (state.range(0) == 1) {
    settings.rtol = 1e-6;
    settings.atol = 1e-8;
  }
  TendonPlantStepper stepper(model, settings);
  const TendonState x = moving_state();
  const TendonCommand u{0.0, 4.0, 0.0, 4.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(stepper.step(x, u, 0.0, 0.005));
  }
  const auto& st = stepper.statistics();
  state.counters["rhs_per_step"] =
      static_cast<double>(st.rhs_evals) / static_cast<double>(st.advances);
}

void BM_FullEvaluate(benchmark::State& state) {
  const FullTendonModel model;
  const TendonState x = moving_state();
  for (auto _ : state) benchmark::DoNotOptimize(model.evaluate(x, {0.0, 4.0, 0.0, 4.0}));
}

BENCHMARK(BM_Step<FullTendonModel>)->Name("full_5ms_step")->Arg(0)->Arg(1);
BENCHMARK(BM_Step<ReducedTendonModel>)->Name("reduced_5ms_step")->Arg(0)->Arg(1);
BENCHMARK(BM_FullEvaluate)->Name("full_rhs_evaluation");

}  // namespace
}  // namespace cosim

BENCHMARK_MAIN();

// The models' own work in one 5 ms step of the shipped cmg_initial_state.yaml, with no runtime,
// no DDS and no threads: the simplified plant (eq. 23) integrated by CVODE over the step, and
// the time-optimal law (section IV-D) computing the next command from the state (the sensor
// there is a plain pass-through). `cosim bench` (e) adds it to the transport's floor; not a
// test: run bin/cmg_step_bench.
#include <benchmark/benchmark.h>

#include "cmg_plant_stepper.hpp"
#include "cmg_time_optimal_law.hpp"

namespace cosim {
namespace {

// cmg_initial_state.yaml's initial platform error (Table II): (x1, x2) = (7.5e-4 rad, 0).
CmgState initial_state() {
  CmgState x{};
  x.theta_x = 7.5e-4;
  return x;
}

// One iteration = one step of the closed loop along the scenario's own trajectory (20,000
// steps of 5 ms, then from the start again), so the integrator meets the same switching of
// the law as the co-simulation does.
void BM_ClosedLoopStep(benchmark::State& state) {
  CmgPlantStepper plant("simplified");
  const CmgTimeOptimalLaw law;
  constexpr double h = 0.005;
  constexpr int kSteps = 20000;
  CmgState x = initial_state();
  CmgCommand u = law.compute(to_measurement(x));
  int k = 0;
  for (auto _ : state) {
    x = plant.step(x, u, CmgDisturbance{}, k * h, h);
    u = law.compute(to_measurement(x));
    benchmark::DoNotOptimize(u);
    if (++k == kSteps) {
      k = 0;
      x = initial_state();
      u = law.compute(to_measurement(x));
    }
  }
}

BENCHMARK(BM_ClosedLoopStep)->Name("cmg_initial_state_step")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cosim

BENCHMARK_MAIN();

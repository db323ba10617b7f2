// tendon_plant: the tendon_plant service (tendon_plant_service.cpp) as a process of its own,
// and, with --simulate, a quick response table of the model alone for constant currents.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "cosim/core/service_main.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "tendon_settings.hpp"
#include "tendon_simulation.hpp"

namespace {

// tendon_plant --simulate: the model alone, for users checking a response quickly.
int simulate(int argc, char** argv) {
  CLI::App app{
      "tendon_plant --simulate: response of the tendon arm model to constant inputs, "
      "printed as a table (SI units: s, rad, rad/s, N)"};
  std::string model = "full", input = "current", policy = "continue";
  std::vector<double> currents = {0, 4, 0, 4};
  std::vector<double> x0 = {0, 0, 0, 0, 0, 0};
  double duration = 0.18, dt = 0.01;
  bool flag = true;
  app.add_flag("--simulate", flag, "simulate the model alone (this mode)");
  app.add_option("--model", model, "full | reduced")->capture_default_str();
  app.add_option("--input", input, "current | voltage (appendix F)")->capture_default_str();
  app.add_option("--currents", currents, "I1 I2 I3 I4 (A, or V with --input voltage)")
      ->expected(4)
      ->capture_default_str();
  app.add_option("--initial", x0, "theta phi psi theta_dot phi_dot psi_dot (rad, rad/s)")
      ->expected(6);
  app.add_option("--duration", duration, "seconds")->capture_default_str();
  app.add_option("--dt", dt, "sample interval, seconds")->capture_default_str();
  app.add_option("--on-domain-violation", policy, "stop | continue")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::ostringstream yaml;
    yaml << "{model: " << model << ", input: " << input << ", on_domain_violation: " << policy
         << "}";
    const cosim::Settings s(YAML::Load(yaml.str()), "--simulate", "tendon_plant");
    const auto m = cosim::tendon_model_from(s);
    const cosim::TendonState start{x0[0], x0[1], x0[2], x0[3], x0[4], x0[5]};
    const auto samples = cosim::simulate_constant(
        *m, start, {currents[0], currents[1], currents[2], currents[3]}, duration, dt,
        cosim::tendon_cvode_from(s), cosim::tendon_policy_from(s));
    std::printf("# %s model, %s inputs [%g, %g, %g, %g]\n", model.c_str(), input.c_str(),
                currents[0], currents[1], currents[2], currents[3]);
    std::printf("%8s %10s %10s %10s %10s %10s %10s %9s %9s %9s %9s\n", "t (s)", "theta", "phi",
                "psi", "theta_dot", "phi_dot", "psi_dot", "F1", "F2", "F3", "F4");
    for (const auto& smp : samples) {
      const auto& x = smp.state;
      const auto& F = smp.outputs.F;
      std::printf("%8.3f %10.5f %10.5f %10.5f %10.5f %10.5f %10.5f %9.3f %9.3f %9.3f %9.3f%s\n",
                  smp.t, x.theta, x.phi, x.psi, x.theta_dot, x.phi_dot, x.psi_dot, F[0], F[1], F[2],
                  F[3], smp.violation ? "  (domain violation)" : "");
    }
    for (const auto& smp : samples)
      if (smp.violation) {
        std::printf("# first domain violation at t = %.3f s: %s\n", smp.t,
                    smp.violation->description.c_str());
        break;
      }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tendon_plant --simulate: %s\n", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--simulate") == 0) return simulate(argc, argv);
  return cosim::service_main(argc, argv, cosim::services::tendon_plant());
}

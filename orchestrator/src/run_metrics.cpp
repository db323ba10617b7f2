#include "cosim/orchestrator/run_metrics.hpp"

#include "cosim/orchestrator/cmg_run_metrics.hpp"
#include "cosim/orchestrator/tendon_run_metrics.hpp"

namespace cosim {

const std::vector<RunMetricsProvider>& run_metrics_providers() {
  static const std::vector<RunMetricsProvider> providers{
      {"tendon_plant", &tendon_metrics_for_run, &print_tendon_summary},
      {"cmg_plant",
       [](const Scenario& sc, const std::filesystem::path& dir, const nlohmann::json&) {
         return cmg_metrics_for_run(sc, dir);
       },
       &print_cmg_summary},
  };
  return providers;
}

nlohmann::json run_metrics(const Scenario& sc, const std::filesystem::path& dir,
                           const nlohmann::json& events) {
  for (const auto& p : run_metrics_providers())
    if (auto m = p.compute(sc, dir, events)) return *m;
  return nlohmann::json::object();
}

void print_run_metrics(const nlohmann::json& metrics) {
  for (const auto& p : run_metrics_providers()) p.print(metrics);
}

}  // namespace cosim

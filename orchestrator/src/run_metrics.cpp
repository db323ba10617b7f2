#include "cosim/orchestrator/run_metrics.hpp"

#include "cosim/orchestrator/cmg_run_metrics.hpp"
#include "cosim/orchestrator/tendon_run_metrics.hpp"

namespace cosim {

const std::vector<RunMetricsProvider>& run_metrics_providers() {
  static const std::vector<RunMetricsProvider> providers{
      {TypeId::tendon_state, &tendon_metrics_for_run, &print_tendon_summary},
      {TypeId::cmg_state,
       [](const Scenario& sc, const std::filesystem::path& dir, const nlohmann::json&) {
         return cmg_metrics_for_run(sc, dir);
       },
       &print_cmg_summary},
  };
  return providers;
}

bool is_plant_of(const Scenario& sc, const ParticipantSpec& p, TypeId state) {
  (void)sc;
  const ServiceSpec* s = find_service(p.service);
  if (s == nullptr) return false;
  try {
    for (const auto& o : outputs_of(*s, p.settings))
      if (o.name == "state" && o.type == state) return true;
  } catch (const std::exception&) {
    // Settings that do not say its outputs (refused before a run): no plant.
  }
  return false;
}

const ParticipantSpec* first_plant_of(const Scenario& sc, TypeId state) {
  for (const auto& p : sc.participants)
    if (is_plant_of(sc, p, state)) return &p;
  return nullptr;
}

std::vector<const ParticipantSpec*> plants_with_metrics(const Scenario& sc) {
  std::vector<const ParticipantSpec*> out;
  for (const auto& p : sc.participants)
    for (const auto& r : run_metrics_providers())
      if (is_plant_of(sc, p, r.state_type)) {
        out.push_back(&p);
        break;
      }
  return out;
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

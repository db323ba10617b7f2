#include "cosim/orchestrator/run_metrics.hpp"

#include <algorithm>

#include "cosim/orchestrator/cmg_run_metrics.hpp"
#include "cosim/orchestrator/tendon_run_metrics.hpp"

namespace cosim {

const std::vector<RunMetricsProvider>& run_metrics_providers() {
  static const std::vector<RunMetricsProvider> providers{
      {TypeId::tendon_state,
       &tendon_metrics_for_run,
       &print_tendon_summary,
       {"target_theta", "target_phi", "target_psi", "settle_time_s", "final_error",
        "final_error_theta", "final_error_phi", "final_error_psi", "peak_current_I1",
        "peak_current_I2", "peak_current_I3", "peak_current_I4", "saturation_time_s",
        "envelope_ratio", "diverged", "settle_radius", "switch_time_s", "target_N_settle_time_s",
        "target_N_final_error"}},
      {TypeId::cmg_state,
       [](const Scenario& sc, const std::filesystem::path& dir, const nlohmann::json&) {
         return cmg_metrics_for_run(sc, dir);
       },
       &print_cmg_summary,
       {"final_theta_x", "final_theta_y", "final_theta_z", "settle_time_s", "max_abs_theta_x",
        "max_abs_theta_y", "max_abs_theta_z", "limit_cycle_amplitude", "limit_cycle_radius",
        "limit_cycle_period_s", "peak_abs_theta1", "peak_abs_theta2", "peak_abs_theta3",
        "peak_abs_u1", "peak_abs_u2", "peak_abs_u3", "energy_eq25", "settle_radius"}},
  };
  return providers;
}

std::vector<std::string> metric_columns(const Scenario& sc) {
  for (const auto& r : run_metrics_providers())
    if (first_plant_of(sc, r.state_type)) {
      std::vector<std::string> out;
      for (const auto& n : r.numbers) out.push_back("metrics." + n);
      std::sort(out.begin(), out.end());
      return out;
    }
  return {};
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

bool is_metric_column(const Scenario& sc, const std::string& column) {
  for (const auto& pattern : metric_columns(sc)) {
    const auto n = pattern.find("_N_");
    if (n == std::string::npos) {
      if (pattern == column) return true;
      continue;
    }
    // The N: one or more digits between the pattern's two sides.
    const std::string head = pattern.substr(0, n + 1), tail = pattern.substr(n + 2);
    if (column.size() <= head.size() + tail.size() || column.compare(0, head.size(), head) != 0 ||
        column.compare(column.size() - tail.size(), tail.size(), tail) != 0)
      continue;
    const std::string digits =
        column.substr(head.size(), column.size() - head.size() - tail.size());
    if (std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return true;
  }
  return false;
}

void print_run_metrics(const nlohmann::json& metrics) {
  for (const auto& p : run_metrics_providers()) p.print(metrics);
}

}  // namespace cosim

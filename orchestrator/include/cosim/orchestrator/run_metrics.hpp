#pragma once
// A run's metrics, from what is on disk, by the plant it simulates: one provider per plant
// service (cf. libcosim's observers), so that the run session knows no plant. Each provider
// reads its plant's recorded CSVs and prints its own summary lines; the manifest's "metrics"
// is what the first provider with a result returned, in the order of run_metrics_providers().
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "cosim/core/scenario.hpp"

namespace cosim {

struct RunMetricsProvider {
  const char* plant_service;  // the service whose recorded state the metrics describe
  // The run's metrics, or nullopt when the run has no such plant with a recorded state.
  std::optional<nlohmann::json> (*compute)(const Scenario& sc, const std::filesystem::path& dir,
                                           const nlohmann::json& events);
  // The run summary's lines for metrics it computed (a no-op for anyone else's).
  void (*print)(const nlohmann::json& metrics);
};

// The tendon arm's (AI Memo 617 chapter 6) first, then the CMG's (NASA CR-66904).
const std::vector<RunMetricsProvider>& run_metrics_providers();

// The manifest's "metrics": the first provider's result, or an empty object.
nlohmann::json run_metrics(const Scenario& sc, const std::filesystem::path& dir,
                           const nlohmann::json& events);

// Every provider's summary lines for `metrics`.
void print_run_metrics(const nlohmann::json& metrics);

}  // namespace cosim

#pragma once
// A run's metrics, from what is on disk, by the plant it simulates: one provider per plant
// service (cf. libcosim's observers), so that the run session knows no plant. Each provider
// reads its plant's recorded CSVs and prints its own summary lines; the manifest's "metrics"
// is what the first provider with a result returned, in the order of run_metrics_providers().
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"
#include "cosim/core/service_catalog.hpp"

namespace cosim {

struct RunMetricsProvider {
  // The plant's state type: a participant with an output `state` of this type is a plant the
  // metrics describe (cmg_plant, an FMU of the CMG, the SDK's cmg_linear_plant, ...).
  TypeId state_type;
  // The run's metrics, or nullopt when the run has no such plant with a recorded state.
  std::optional<nlohmann::json> (*compute)(const Scenario& sc, const std::filesystem::path& dir,
                                           const nlohmann::json& events);
  // The run summary's lines for metrics it computed (a no-op for anyone else's).
  void (*print)(const nlohmann::json& metrics);
  // Every number (or flag) its metrics may hold: what a sweep's --plot and --until can name
  // before any run (as metrics.NAME), whichever of its scenarios' kinds a run is. An N in a
  // name stands for a number (target_N_final_error: target_2_final_error).
  std::vector<std::string> numbers;
};

// The tendon arm's (AI Memo 617 chapter 6) first, then the CMG's (NASA CR-66904).
const std::vector<RunMetricsProvider>& run_metrics_providers();

// Whether participant `p` of `sc` is a plant with state type `state` (its output `state`).
bool is_plant_of(const Scenario& sc, const ParticipantSpec& p, TypeId state);
// The first participant of `sc` that is a plant with state type `state`, or nullptr.
const ParticipantSpec* first_plant_of(const Scenario& sc, TypeId state);
// Every participant of `sc` that is a plant some provider describes.
std::vector<const ParticipantSpec*> plants_with_metrics(const Scenario& sc);

// The manifest's "metrics": the first provider's result, or an empty object.
nlohmann::json run_metrics(const Scenario& sc, const std::filesystem::path& dir,
                           const nlohmann::json& events);

// The results.csv columns of metrics a run of `sc` may report ("metrics.NAME", from the
// first provider with a plant in `sc`, as run_metrics picks), sorted; empty if none has one.
std::vector<std::string> metric_columns(const Scenario& sc);
// Whether `column` is one of metric_columns(sc), an N in those standing for any number.
bool is_metric_column(const Scenario& sc, const std::string& column);

// Every provider's summary lines for `metrics`.
void print_run_metrics(const nlohmann::json& metrics);

}  // namespace cosim

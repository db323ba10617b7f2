#pragma once
// Metrics of a tendon-arm move (AI Memo 617 chapter 6), computed from the run's recorded CSVs
// like the CMG metrics (cmg_run_metrics.hpp), so they describe exactly what is on disk:
//   settle_time_s       first time after which the angle error |(theta, phi, psi) - target|
//                       (Euclidean, rad) stays <= settle_radius (default 0.01 rad) to the end
//                       of the run; null if it never does
//   final_error_*       the last row's error per angle and its norm (rad)
//   peak_current_I1..4  max current of each motor (A)
//   saturation_time_s   time with some current clamped at a bound of eq. (5.13) (0 or u_max)
//                       while the feedback law is in charge (after the controller's `phase`
//                       event; the whole run for a controller without one), command held per
//                       step (phase 1's bang-bang control sits on its bounds by design,
//                       eqs. 3.24/3.25, and is not counted)
//   envelope_ratio      peak error norm over the last quarter of the run over its peak over
//                       the second quarter: > 1 means the error grows (an unstable loop)
//   diverged            the run stopped before its last step (a domain violation: the arm left
//                       its working space) or the error norm passed metrics.diverge_bound
//                       (default 1 rad)
//
// A run of several moves (tendon_targets.yaml: the planner's targets come from a
// tendon_target_schedule) is measured per target, on the rows from the step the target was
// recorded at (the target signal's CSV) up to the next target's: `targets` lists each one's
// metrics with settle_time_s counted from its own time, and `target_N_settle_time_s` /
// `target_N_final_error` give the same flat for `cosim sweep`. At the top level settle_time_s
// is the slowest target's (null when one never settles), the final error is the last
// target's at the end of the run, peaks and saturation are over the whole run.
#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "cosim/core/csv_signal_file.hpp"
#include "cosim/core/scenario.hpp"
#include "tendon_setpoint.hpp"

namespace cosim {

struct TendonMetricsOptions {
  double settle_radius = 0.01;          // rad (chapter 6's "within 0.01 rad")
  double u_max = 4.4;                   // A, the controller's clamp
  double bound_tolerance = 1e-9;        // A, a current this close to a bound is on it
  std::optional<double> switch_time_s;  // start of phase 2 (the controller's `phase` event)
  double diverge_bound = 1.0;           // rad
  std::int64_t steps_planned = 0;       // the run's steps; fewer rows recorded = stopped early
};

struct TendonRunMetrics {
  TendonJointSetpoint target;
  double final_error_theta = 0, final_error_phi = 0, final_error_psi = 0, final_error = 0;
  std::optional<double> settle_time_s;
  std::array<double, 4> peak_current{};  // A; only with a command table
  std::optional<double> saturation_time_s;
  std::optional<double> envelope_ratio;  // null when the second quarter's peak is 0
  bool diverged = false;
  nlohmann::json to_json() const;
};

// `state`: a TendonArmState CSV; `command`: the TendonArmCommand CSV driving the plant, or
// nullptr. Throws std::runtime_error on a missing column.
TendonRunMetrics compute_tendon_metrics(const CsvTable& state, const CsvTable* command,
                                        const TendonJointSetpoint& target,
                                        const TendonMetricsOptions& options);

// One target of a run of several moves, measured on its rows (see above).
struct TendonTargetMetrics {
  std::int64_t target_id = 0;
  double at_s = 0;                       // the step the target was recorded at, s
  double end_s = 0;                      // the time of the segment's last row, s
  std::optional<double> settle_after_s;  // settle time counted from at_s
  TendonRunMetrics metrics;
};

// Splits `state` (and `command`) at the rows of `targets` (a TendonTarget CSV: step, t,
// target_id, theta, phi, psi; standby rows with shadow = 1 are skipped) and measures each
// segment against its target. `phase_times_s` are the executor's `phase` events (one per plan):
// a segment's saturation counts from the first one inside it. Throws std::runtime_error on a
// missing column.
std::vector<TendonTargetMetrics> compute_tendon_target_metrics(
    const CsvTable& state, const CsvTable* command, const CsvTable& targets,
    const std::vector<double>& phase_times_s, const TendonMetricsOptions& options);
// The run's metrics of several moves: the top level and `targets` above.
nlohmann::json tendon_targets_to_json(const std::vector<TendonTargetMetrics>& targets,
                                      std::int64_t rows, const TendonMetricsOptions& options);

// The run's tendon metrics: the first tendon_plant participant, the target and u_max of the
// participant driving its command (through any actuator channels in between), the controller's
// `phase` event from `events` (the manifest's list). Returns nullopt when the run has no tendon
// plant with a recorded state or its command comes from a participant without a `target`; a JSON
// object with "error" when the metrics cannot be computed (bad target, bad CSV).
std::optional<nlohmann::json> tendon_metrics_for_run(const Scenario& sc,
                                                     const std::filesystem::path& dir,
                                                     const nlohmann::json& events);

// The run summary's lines for the metrics above (no-op for other metrics).
void print_tendon_summary(const nlohmann::json& metrics);

}  // namespace cosim

#pragma once
// Metrics of a CMG run, computed from its recorded CSVs (so they describe exactly what is on
// disk): final deviations, time to enter and stay in a circle of `settle_radius` in the
// (theta_x, theta_y) plane, maxima after `after_s`, peak gimbal angles and rates, and the cost
// of eq. (25), J = integral of (2 |H u1 u2| + |I x10 u3| + k) dt, with the command held per step.
// Limit cycles (the time-optimal law with a delay, section IV-F's concern), over t >= after_s:
// limit_cycle_amplitude = max |theta_x|, limit_cycle_radius = max |(theta_x, theta_y)|, and
// limit_cycle_period_s = the mean spacing of upward zero crossings of theta_x, counted with a
// hysteresis of 5 % of the amplitude (theta_x must go below -5 % and then above +5 %), so chatter
// around zero does not count; null with fewer than two crossings.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "cosim/core/csv_signal_file.hpp"
#include "cosim/core/scenario.hpp"

namespace cosim {

struct CmgMetricsOptions {
  double settle_radius = 1e-5;  // rad (Table II's region)
  double after_s = 0.0;         // maxima are taken over t >= after_s
  double h_rotor = 1000.0;      // H, ft-lb-s (eq. 25)
  double i_gimbals = 13.0;      // I, slug-ft^2 (eq. 25)
  double k_time = 0.0;          // k of eq. (25): the weight of time
};

struct CmgRunMetrics {
  double final_theta_x = 0, final_theta_y = 0, final_theta_z = 0;
  std::optional<double> settle_time_s;  // none if the run never entered and stayed
  double max_abs_theta_x = 0, max_abs_theta_y = 0, max_abs_theta_z = 0;
  double limit_cycle_radius = 0;
  std::optional<double> limit_cycle_period_s;
  double peak_abs_theta1 = 0, peak_abs_theta2 = 0, peak_abs_theta3 = 0;
  double peak_abs_u1 = 0, peak_abs_u2 = 0, peak_abs_u3 = 0;  // only with a command table
  std::optional<double> energy_eq25;                         // only with a command table
  // Saturation events: how many times each actuator limit became active (a run of consecutive
  // saturated steps is one event); only with the plant's saturation table.
  std::optional<nlohmann::json> saturation_events;
  nlohmann::json to_json() const;
};

// `state`: a CmgState CSV (step,t,theta_x,...); `command`: a CmgCommand CSV of the same run or
// nullptr. Throws std::runtime_error on a missing column.
CmgRunMetrics compute_cmg_metrics(const CsvTable& state, const CsvTable* command,
                                  const CmgMetricsOptions& options,
                                  const CsvTable* saturation = nullptr);

// The run's CMG metrics: the first cmg_plant participant's recorded state, with the command
// driving it and its saturation flags when recorded (options from the scenario's `metrics`).
// Returns nullopt when the run has no cmg_plant with a recorded state; a JSON object with
// "error" when the metrics cannot be computed (a bad CSV).
std::optional<nlohmann::json> cmg_metrics_for_run(const Scenario& sc,
                                                  const std::filesystem::path& dir);

// The run summary's lines for the metrics above (no-op for other metrics).
void print_cmg_summary(const nlohmann::json& metrics);

}  // namespace cosim

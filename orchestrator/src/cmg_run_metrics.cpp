#include "cosim/orchestrator/cmg_run_metrics.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "cosim/orchestrator/run_metrics.hpp"

namespace cosim {

CmgRunMetrics compute_cmg_metrics(const CsvTable& state, const CsvTable* command,
                                  const CmgMetricsOptions& o, const CsvTable* saturation) {
  CmgRunMetrics m;
  if (state.rows.empty()) return m;
  const int ct = state.require_column("t"), cx = state.require_column("theta_x"),
            cy = state.require_column("theta_y"), cz = state.require_column("theta_z"),
            c1 = state.require_column("theta1"), c2 = state.require_column("theta2"),
            c3 = state.require_column("theta3");
  const auto& last = state.rows.back();
  m.final_theta_x = last[cx];
  m.final_theta_y = last[cy];
  m.final_theta_z = last[cz];
  // Enter and stay: the first row after the last row outside the circle.
  std::optional<std::size_t> last_outside;
  for (std::size_t i = 0; i < state.rows.size(); ++i) {
    const auto& r = state.rows[i];
    if (std::hypot(r[cx], r[cy]) > o.settle_radius) last_outside = i;
    if (r[ct] >= o.after_s) {
      m.max_abs_theta_x = std::max(m.max_abs_theta_x, std::abs(r[cx]));
      m.max_abs_theta_y = std::max(m.max_abs_theta_y, std::abs(r[cy]));
      m.max_abs_theta_z = std::max(m.max_abs_theta_z, std::abs(r[cz]));
      m.limit_cycle_radius = std::max(m.limit_cycle_radius, std::hypot(r[cx], r[cy]));
    }
    m.peak_abs_theta1 = std::max(m.peak_abs_theta1, std::abs(r[c1]));
    m.peak_abs_theta2 = std::max(m.peak_abs_theta2, std::abs(r[c2]));
    m.peak_abs_theta3 = std::max(m.peak_abs_theta3, std::abs(r[c3]));
  }
  // Upward zero crossings of theta_x after after_s, with hysteresis (see the header).
  const double band = 0.05 * m.max_abs_theta_x;
  std::vector<double> crossings;
  bool armed = false;  // theta_x has been below -band since the last crossing
  for (std::size_t i = 1; i < state.rows.size(); ++i) {
    const auto& r = state.rows[i];
    if (r[ct] < o.after_s || band == 0) continue;
    if (r[cx] < -band) armed = true;
    if (armed && r[cx] > band) {
      crossings.push_back(r[ct]);
      armed = false;
    }
  }
  if (crossings.size() >= 2)
    m.limit_cycle_period_s =
        (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  if (!last_outside) {
    m.settle_time_s = state.rows.front()[ct];
  } else if (*last_outside + 1 < state.rows.size()) {
    m.settle_time_s = state.rows[*last_outside + 1][ct];
  }
  if (command && !command->rows.empty()) {
    const int u1 = command->require_column("u1"), u2 = command->require_column("u2"),
              u3 = command->require_column("u3"), tc = command->require_column("t");
    const int c10 = state.require_column("theta3_dot");
    double j = 0.0;
    const std::size_t n = std::min(command->rows.size(), state.rows.size());
    for (std::size_t i = 0; i < n; ++i) {
      const auto& u = command->rows[i];
      m.peak_abs_u1 = std::max(m.peak_abs_u1, std::abs(u[u1]));
      m.peak_abs_u2 = std::max(m.peak_abs_u2, std::abs(u[u2]));
      m.peak_abs_u3 = std::max(m.peak_abs_u3, std::abs(u[u3]));
      // Step length from the time column; the last row uses the previous step length.
      const double h = i + 1 < command->rows.size() ? command->rows[i + 1][tc] - u[tc]
                       : i > 0                      ? u[tc] - command->rows[i - 1][tc]
                                                    : 0.0;
      // Eq. (25), rectangle rule with the command held over the step and x10 at its start.
      j += (2.0 * std::abs(o.h_rotor * u[u1] * u[u2]) +
            std::abs(o.i_gimbals * state.rows[i][c10] * u[u3]) + o.k_time) *
           h;
    }
    m.energy_eq25 = j;
  }
  if (saturation && !saturation->rows.empty()) {
    nlohmann::json events = nlohmann::json::object();
    long total = 0;
    for (const char* flag : {"u1", "u2", "u3", "theta3_dot"}) {
      const int c = saturation->require_column(flag);
      long n = 0;
      double prev = 0.0;
      for (const auto& r : saturation->rows) {
        if (r[c] > 0.5 && prev <= 0.5) ++n;
        prev = r[c];
      }
      events[flag] = n;
      total += n;
    }
    events["total"] = total;
    m.saturation_events = events;
  }
  return m;
}

nlohmann::json CmgRunMetrics::to_json() const {
  nlohmann::json j;
  j["final_theta_x"] = final_theta_x;
  j["final_theta_y"] = final_theta_y;
  j["final_theta_z"] = final_theta_z;
  j["settle_time_s"] = settle_time_s ? nlohmann::json(*settle_time_s) : nlohmann::json(nullptr);
  j["max_abs_theta_x"] = max_abs_theta_x;
  j["max_abs_theta_y"] = max_abs_theta_y;
  j["max_abs_theta_z"] = max_abs_theta_z;
  j["limit_cycle_amplitude"] = max_abs_theta_x;
  j["limit_cycle_radius"] = limit_cycle_radius;
  j["limit_cycle_period_s"] =
      limit_cycle_period_s ? nlohmann::json(*limit_cycle_period_s) : nlohmann::json(nullptr);
  j["peak_abs_theta1"] = peak_abs_theta1;
  j["peak_abs_theta2"] = peak_abs_theta2;
  j["peak_abs_theta3"] = peak_abs_theta3;
  j["peak_abs_u1"] = peak_abs_u1;
  j["peak_abs_u2"] = peak_abs_u2;
  j["peak_abs_u3"] = peak_abs_u3;
  j["energy_eq25"] = energy_eq25 ? nlohmann::json(*energy_eq25) : nlohmann::json(nullptr);
  j["saturation_events"] = saturation_events ? *saturation_events : nlohmann::json(nullptr);
  return j;
}

std::optional<nlohmann::json> cmg_metrics_for_run(const Scenario& sc,
                                                  const std::filesystem::path& dir) {
  // The first plant of CmgState (cmg_plant, an FMU of it, cmg_linear_plant, ...).
  for (const auto& p : sc.participants) {
    if (!is_plant_of(sc, p, TypeId::cmg_state)) continue;
    const std::filesystem::path state_csv = dir / (p.name + ".state.csv");
    if (!std::filesystem::exists(state_csv)) return std::nullopt;
    nlohmann::json metrics = nlohmann::json::object();
    try {
      CmgMetricsOptions mo;
      mo.settle_radius = sc.metrics.get_double("settle_radius", mo.settle_radius);
      mo.after_s = sc.metrics.get_double("after", mo.after_s);
      mo.k_time = sc.metrics.get_double("k", mo.k_time);
      const CsvTable state = read_csv_table(state_csv.string());
      if (state.rows.empty()) return std::nullopt;  // aborted before the first step
      const double last_t = state.rows.back()[state.require_column("t")];
      if (mo.after_s > last_t)
        throw std::runtime_error("metrics.after = " + std::to_string(mo.after_s) +
                                 " s is past the last recorded step (t = " +
                                 std::to_string(last_t) + " s): no row to take maxima over");
      std::optional<CsvTable> command;
      if (const InputWire* w = p.find_input("command")) {
        const std::filesystem::path cmd_csv = dir / (w->signal() + ".csv");
        if (std::filesystem::exists(cmd_csv)) command = read_csv_table(cmd_csv.string());
      }
      std::optional<CsvTable> saturation;
      const std::filesystem::path sat_csv = dir / (p.name + ".saturation.csv");
      if (std::filesystem::exists(sat_csv)) saturation = read_csv_table(sat_csv.string());
      metrics = compute_cmg_metrics(state, command ? &*command : nullptr, mo,
                                    saturation ? &*saturation : nullptr)
                    .to_json();
      metrics["settle_radius"] = mo.settle_radius;
      metrics["signal"] = p.name + ".state";
    } catch (const std::exception& e) {
      metrics["error"] = e.what();
    }
    return metrics;
  }
  return std::nullopt;
}

void print_cmg_summary(const nlohmann::json& x) {
  if (!x.is_object() || !x.contains("final_theta_x")) return;
  std::printf("final        theta_x = %.3e rad, theta_y = %.3e rad, theta_z = %.3e rad\n",
              x["final_theta_x"].get<double>(), x["final_theta_y"].get<double>(),
              x["final_theta_z"].get<double>());
  if (x["settle_time_s"].is_null())
    std::printf("settle       not settled within radius %.1e rad\n",
                x["settle_radius"].get<double>());
  else
    std::printf("settle       %.3f s to enter and stay within %.1e rad of (theta_x, theta_y) = 0\n",
                x["settle_time_s"].get<double>(), x["settle_radius"].get<double>());
  std::printf(
      "peak         |theta_x| %.3e, |theta_y| %.3e rad; gimbals |theta1| %.4f, "
      "|theta2| %.4f rad\n",
      x["max_abs_theta_x"].get<double>(), x["max_abs_theta_y"].get<double>(),
      x["peak_abs_theta1"].get<double>(), x["peak_abs_theta2"].get<double>());
}

}  // namespace cosim

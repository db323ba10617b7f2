#include "cosim/orchestrator/tendon_run_metrics.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "tendon_target_settings.hpp"

namespace cosim {
namespace {

nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

TendonRunMetrics compute_tendon_metrics(const CsvTable& state, const CsvTable* command,
                                        const TendonJointSetpoint& target,
                                        const TendonMetricsOptions& o) {
  TendonRunMetrics m;
  m.target = target;
  if (state.rows.empty()) return m;
  const int ct = state.require_column("t"), c1 = state.require_column("theta"),
            c2 = state.require_column("phi"), c3 = state.require_column("psi");
  auto error = [&](const std::vector<double>& r) {
    return std::array<double, 3>{r[c1] - target.theta, r[c2] - target.phi, r[c3] - target.psi};
  };
  const auto e = error(state.rows.back());
  m.final_error_theta = e[0];
  m.final_error_phi = e[1];
  m.final_error_psi = e[2];
  m.final_error = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  // Enter and stay: the first row after the last row outside the radius.
  std::optional<std::size_t> last_outside;
  for (std::size_t i = 0; i < state.rows.size(); ++i) {
    const auto ei = error(state.rows[i]);
    if (std::sqrt(ei[0] * ei[0] + ei[1] * ei[1] + ei[2] * ei[2]) > o.settle_radius)
      last_outside = i;
  }
  // Stability: the error envelope of the last quarter against the second quarter's.
  const std::size_t n = state.rows.size();
  double second = 0, last = 0, peak = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ei = error(state.rows[i]);
    const double norm = std::sqrt(ei[0] * ei[0] + ei[1] * ei[1] + ei[2] * ei[2]);
    if (i >= n / 4 && i < n / 2) second = std::max(second, norm);
    if (i >= n - n / 4) last = std::max(last, norm);
    peak = std::max(peak, norm);
  }
  if (second > 0) m.envelope_ratio = last / second;
  m.diverged = peak > o.diverge_bound ||
               (o.steps_planned > 0 && static_cast<std::int64_t>(n) < o.steps_planned);
  if (!last_outside)
    m.settle_time_s = state.rows.front()[ct];
  else if (*last_outside + 1 < state.rows.size())
    m.settle_time_s = state.rows[*last_outside + 1][ct];
  if (command && !command->rows.empty()) {
    const int tc = command->require_column("t");
    const int cu[4] = {command->require_column("I1"), command->require_column("I2"),
                       command->require_column("I3"), command->require_column("I4")};
    double sat = 0.0;
    const auto& rows = command->rows;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      bool at_bound = false;
      for (std::size_t j = 0; j < 4; ++j) {
        const double u = r[static_cast<std::size_t>(cu[j])];
        m.peak_current[j] = std::max(m.peak_current[j], u);
        at_bound |= u <= o.bound_tolerance || u >= o.u_max - o.bound_tolerance;
      }
      // The command is held over its step; the last row uses the previous step length.
      const double h = i + 1 < rows.size() ? rows[i + 1][tc] - r[tc]
                       : i > 0             ? r[tc] - rows[i - 1][tc]
                                           : 0.0;
      // Phase 1's open-loop control is on its bounds by design (bang-bang, eqs. 3.24/3.25):
      // only the feedback law's clamps count.
      if (at_bound && !(o.switch_time_s && r[tc] < *o.switch_time_s)) sat += h;
    }
    m.saturation_time_s = sat;
  }
  return m;
}

nlohmann::json TendonRunMetrics::to_json() const {
  nlohmann::json j;
  j["target_theta"] = target.theta;
  j["target_phi"] = target.phi;
  j["target_psi"] = target.psi;
  j["settle_time_s"] = opt(settle_time_s);
  j["final_error"] = final_error;
  j["final_error_theta"] = final_error_theta;
  j["final_error_phi"] = final_error_phi;
  j["final_error_psi"] = final_error_psi;
  for (std::size_t i = 0; i < 4; ++i) j["peak_current_I" + std::to_string(i + 1)] = peak_current[i];
  j["saturation_time_s"] = opt(saturation_time_s);
  j["envelope_ratio"] = opt(envelope_ratio);
  j["diverged"] = diverged;
  return j;
}

std::optional<nlohmann::json> tendon_metrics_for_run(const Scenario& sc,
                                                     const std::filesystem::path& dir,
                                                     const nlohmann::json& events) {
  for (const auto& p : sc.participants) {
    if (p.service != "tendon_plant") continue;
    const std::filesystem::path state_csv = dir / (p.name + ".state.csv");
    if (!std::filesystem::exists(state_csv)) return std::nullopt;
    nlohmann::json out = nlohmann::json::object();
    try {
      const InputWire* w = p.find_input("command");
      const ParticipantSpec* c = w ? sc.find(w->source) : nullptr;
      // Through actuator channels (tendon_actuator) to the controller that has the target, or
      // from a plan executor to the planner that has it (tendon_move_planner.yaml).
      std::set<std::string> chain;  // who may report the switch to phase 2 (the executor)
      for (int hops = 0; c && !c->settings.has("target") && hops < 16; ++hops) {
        chain.insert(c->name);
        const InputWire* up = c->find_input("command");
        if (!up) up = c->find_input("plan");
        c = up ? sc.find(up->source) : nullptr;
      }
      if (c) chain.insert(c->name);
      // A move has a target: without one (constant currents, Table 2-1) there is nothing to
      // measure against.
      if (!c || !c->settings.has("target")) return std::nullopt;
      TendonMetricsOptions mo;
      mo.settle_radius = sc.metrics.get_double("settle_radius", mo.settle_radius);
      mo.u_max = c->settings.get_double("u_max", mo.u_max);
      mo.diverge_bound = sc.metrics.get_double("diverge_bound", mo.diverge_bound);
      mo.steps_planned = sc.steps;
      for (const auto& e : events)
        if (e.value("kind", "") == "phase" && chain.count(e.value("participant", "")) &&
            e.contains("step")) {
          mo.switch_time_s = to_seconds(e["step"].get<std::int64_t>() * sc.step_ns);
          break;
        }
      const TendonJointSetpoint target = tendon_target_from(c->settings.child("target"));
      const CsvTable state = read_csv_table(state_csv.string());
      if (state.rows.empty()) return std::nullopt;  // aborted before the first step
      std::optional<CsvTable> command;
      const std::filesystem::path cmd_csv = dir / (w->signal() + ".csv");
      if (std::filesystem::exists(cmd_csv)) command = read_csv_table(cmd_csv.string());
      out = compute_tendon_metrics(state, command ? &*command : nullptr, target, mo).to_json();
      out["settle_radius"] = mo.settle_radius;
      out["switch_time_s"] = opt(mo.switch_time_s);
      out["signal"] = p.name + ".state";
    } catch (const std::exception& e) {
      out["error"] = e.what();
    }
    return out;
  }
  return std::nullopt;
}

void print_tendon_summary(const nlohmann::json& x) {
  if (!x.is_object() || !x.contains("final_error") || !x.contains("target_theta")) return;
  std::printf("target       theta = %.4f, phi = %.4f, psi = %.4f rad\n",
              x["target_theta"].get<double>(), x["target_phi"].get<double>(),
              x["target_psi"].get<double>());
  if (x["settle_time_s"].is_null())
    std::printf("settle       never entered and stayed within %.3g rad of the target\n",
                x["settle_radius"].get<double>());
  else
    std::printf("settle       %.3f s to enter and stay within %.3g rad of the target\n",
                x["settle_time_s"].get<double>(), x["settle_radius"].get<double>());
  std::printf("final error  %.3e rad (theta %.2e, phi %.2e, psi %.2e)\n",
              x["final_error"].get<double>(), x["final_error_theta"].get<double>(),
              x["final_error_phi"].get<double>(), x["final_error_psi"].get<double>());
  std::printf("peak         I1 %.3f, I2 %.3f, I3 %.3f, I4 %.3f A\n",
              x["peak_current_I1"].get<double>(), x["peak_current_I2"].get<double>(),
              x["peak_current_I3"].get<double>(), x["peak_current_I4"].get<double>());
  if (!x["saturation_time_s"].is_null()) {
    std::printf("saturation   %.3f s clamped under feedback", x["saturation_time_s"].get<double>());
    if (!x["switch_time_s"].is_null())
      std::printf(" (phase 2 from %.3f s)", x["switch_time_s"].get<double>());
    std::printf("\n");
  }
}

}  // namespace cosim

#include "cosim/orchestrator/tendon_run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "cosim/orchestrator/run_metrics.hpp"
#include "tendon_target_settings.hpp"

namespace cosim {
namespace {

nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

void print_peaks(const nlohmann::json& x) {
  std::printf("peak         I1 %.3f, I2 %.3f, I3 %.3f, I4 %.3f A\n",
              x["peak_current_I1"].get<double>(), x["peak_current_I2"].get<double>(),
              x["peak_current_I3"].get<double>(), x["peak_current_I4"].get<double>());
}

// The rows of `t` with begin <= step < end.
CsvTable rows_between(const CsvTable& t, double begin, double end) {
  CsvTable out;
  out.header = t.header;
  const auto cs = static_cast<std::size_t>(t.require_column("step"));
  for (const auto& r : t.rows)
    if (r[cs] >= begin && r[cs] < end) out.rows.push_back(r);
  return out;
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

std::vector<TendonTargetMetrics> compute_tendon_target_metrics(
    const CsvTable& state, const CsvTable* command, const CsvTable& targets,
    const std::vector<double>& phase_times_s, const TendonMetricsOptions& o) {
  const auto col = [&targets](const char* name) {
    return static_cast<std::size_t>(targets.require_column(name));
  };
  const std::size_t ts = col("step"), tt = col("t"), ti = col("target_id"), th = col("theta"),
                    ph = col("phi"), ps = col("psi");
  const int shadow = targets.column("shadow");
  std::vector<const std::vector<double>*> rows;
  for (const auto& r : targets.rows)
    if (shadow < 0 || r[static_cast<std::size_t>(shadow)] == 0.0) rows.push_back(&r);
  std::vector<double> phases = phase_times_s;
  std::sort(phases.begin(), phases.end());
  const auto st = static_cast<std::size_t>(state.require_column("t"));
  std::vector<TendonTargetMetrics> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double>& r = *rows[i];
    const double end = i + 1 < rows.size() ? (*rows[i + 1])[ts] : HUGE_VAL;
    const CsvTable seg = rows_between(state, r[ts], end);
    std::optional<CsvTable> cseg;
    if (command) cseg = rows_between(*command, r[ts], end);
    TendonTargetMetrics m;
    m.target_id = static_cast<std::int64_t>(r[ti]);
    m.at_s = r[tt];
    m.end_s = seg.rows.empty() ? m.at_s : seg.rows.back()[st];
    TendonMetricsOptions so = o;
    so.steps_planned = 0;  // a segment is as long as the schedule makes it
    so.switch_time_s.reset();
    for (double p : phases)
      if (p >= m.at_s && p <= m.end_s) {
        so.switch_time_s = p;
        break;
      }
    m.metrics = compute_tendon_metrics(seg, cseg ? &*cseg : nullptr, {r[th], r[ph], r[ps]}, so);
    if (m.metrics.settle_time_s) m.settle_after_s = *m.metrics.settle_time_s - m.at_s;
    out.push_back(std::move(m));
  }
  return out;
}

nlohmann::json tendon_targets_to_json(const std::vector<TendonTargetMetrics>& targets,
                                      std::int64_t rows, const TendonMetricsOptions& o) {
  if (targets.empty()) return {{"targets", nlohmann::json::array()}};
  nlohmann::json j = targets.back().metrics.to_json();  // the last target, at the run's end
  bool all_settled = true;
  double slowest = 0.0;
  std::optional<double> saturation;
  bool diverged = o.steps_planned > 0 && rows < o.steps_planned;
  nlohmann::json list = nlohmann::json::array();
  for (const TendonTargetMetrics& t : targets) {
    nlohmann::json e = t.metrics.to_json();
    e["target_id"] = t.target_id;
    e["at_s"] = t.at_s;
    e["end_s"] = t.end_s;
    e["settle_time_s"] = opt(t.settle_after_s);
    list.push_back(std::move(e));
    const std::string key = "target_" + std::to_string(t.target_id) + "_";
    j[key + "settle_time_s"] = opt(t.settle_after_s);
    j[key + "final_error"] = t.metrics.final_error;
    all_settled &= t.settle_after_s.has_value();
    slowest = std::max(slowest, t.settle_after_s.value_or(0.0));
    for (std::size_t i = 0; i < 4; ++i) {
      const std::string pk = "peak_current_I" + std::to_string(i + 1);
      j[pk] = std::max(j[pk].get<double>(), t.metrics.peak_current[i]);
    }
    if (t.metrics.saturation_time_s)
      saturation = saturation.value_or(0.0) + *t.metrics.saturation_time_s;
    diverged |= t.metrics.diverged;
  }
  j["settle_time_s"] = all_settled ? nlohmann::json(slowest) : nlohmann::json(nullptr);
  j["saturation_time_s"] = opt(saturation);
  j["diverged"] = diverged;
  j["targets"] = std::move(list);
  return j;
}

std::optional<nlohmann::json> tendon_metrics_for_run(const Scenario& sc,
                                                     const std::filesystem::path& dir,
                                                     const nlohmann::json& events) {
  for (const auto& p : sc.participants) {
    if (!is_plant_of(sc, p, TypeId::tendon_state)) continue;
    const std::filesystem::path state_csv = dir / (p.name + ".state.csv");
    if (!std::filesystem::exists(state_csv)) return std::nullopt;
    nlohmann::json out = nlohmann::json::object();
    try {
      const InputWire* w = p.find_input("command");
      const ParticipantSpec* c = w ? sc.find(w->source) : nullptr;
      // Through actuator channels (tendon_actuator) to the controller that has the target, or
      // from a plan executor to the planner that has it (tendon_move_planner.yaml) or gets
      // its targets from a schedule (tendon_targets.yaml).
      std::set<std::string> chain;  // who may report the switch to phase 2 (the executor)
      auto has_target = [](const ParticipantSpec* q) {
        return q->settings.has("target") || q->find_input("target") != nullptr;
      };
      for (int hops = 0; c && !has_target(c) && hops < 16; ++hops) {
        chain.insert(c->name);
        const InputWire* up = c->find_input("command");
        if (!up) up = c->find_input("plan");
        c = up ? sc.find(up->source) : nullptr;
      }
      if (c) chain.insert(c->name);
      // A move has a target: without one (constant currents, Table 2-1) there is nothing to
      // measure against.
      if (!c || !has_target(c)) return std::nullopt;
      TendonMetricsOptions mo;
      mo.settle_radius = sc.metrics.get_double("settle_radius", mo.settle_radius);
      mo.u_max = c->settings.get_double("u_max", mo.u_max);
      mo.diverge_bound = sc.metrics.get_double("diverge_bound", mo.diverge_bound);
      mo.steps_planned = sc.steps;
      std::vector<double> phases;  // the switches to phase 2, one per plan
      for (const auto& e : events)
        if (e.value("kind", "") == "phase" && chain.count(e.value("participant", "")) &&
            e.contains("step"))
          phases.push_back(to_seconds(e["step"].get<std::int64_t>() * sc.step_ns));
      const CsvTable state = read_csv_table(state_csv.string());
      if (state.rows.empty()) return std::nullopt;  // aborted before the first step
      std::optional<CsvTable> command;
      const std::filesystem::path cmd_csv = dir / (w->signal() + ".csv");
      if (std::filesystem::exists(cmd_csv)) command = read_csv_table(cmd_csv.string());
      const CsvTable* cmd = command ? &*command : nullptr;
      if (const InputWire* tw = c->find_input("target")) {
        const std::filesystem::path targets_csv = dir / (tw->signal() + ".csv");
        if (!std::filesystem::exists(targets_csv)) return std::nullopt;  // not recorded
        out = tendon_targets_to_json(
            compute_tendon_target_metrics(state, cmd, read_csv_table(targets_csv.string()), phases,
                                          mo),
            static_cast<std::int64_t>(state.rows.size()), mo);
      } else {
        if (!phases.empty()) mo.switch_time_s = *std::min_element(phases.begin(), phases.end());
        const TendonJointSetpoint target = tendon_target_from(c->settings.child("target"));
        out = compute_tendon_metrics(state, cmd, target, mo).to_json();
      }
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
  if (x.contains("targets")) {
    // Several moves: one line each, then the run's figures against the last target.
    for (const auto& t : x["targets"]) {
      const std::string label = "target " + std::to_string(t["target_id"].get<std::int64_t>());
      std::printf("%-12s at %.3f s: theta = %.4f, phi = %.4f, psi = %.4f rad; ", label.c_str(),
                  t["at_s"].get<double>(), t["target_theta"].get<double>(),
                  t["target_phi"].get<double>(), t["target_psi"].get<double>());
      if (t["settle_time_s"].is_null())
        std::printf("not settled by %.3f s\n", t["end_s"].get<double>());
      else
        std::printf("settled in %.3f s, error %.2e rad at %.3f s\n",
                    t["settle_time_s"].get<double>(), t["final_error"].get<double>(),
                    t["end_s"].get<double>());
    }
    if (x["settle_time_s"].is_null())
      std::printf("settle       some target never entered and stayed within %.3g rad\n",
                  x["settle_radius"].get<double>());
    else
      std::printf("settle       %.3f s for the slowest target (within %.3g rad)\n",
                  x["settle_time_s"].get<double>(), x["settle_radius"].get<double>());
    std::printf("final error  %.3e rad from the last target\n", x["final_error"].get<double>());
    print_peaks(x);
    return;
  }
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
  print_peaks(x);
  if (!x["saturation_time_s"].is_null()) {
    std::printf("saturation   %.3f s clamped under feedback", x["saturation_time_s"].get<double>());
    if (!x["switch_time_s"].is_null())
      std::printf(" (phase 2 from %.3f s)", x["switch_time_s"].get<double>());
    std::printf("\n");
  }
}

}  // namespace cosim

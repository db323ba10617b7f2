// AI Memo 617 figure 6-8 ("Trajectories for three different final positions"): the two-phase
// controller of chapter 6 moves the full plant from upright rest to three targets, each in
// table mode (the memo's coarse regions, section 6.2-6.3) and online mode (plan and design for
// the exact target). The figure's targets did not survive the OCR; ours are one region centre
// (the Figure 4-1 target, where both modes use the same open-loop plan) and two points off
// their region centres in other quadrants (where table mode's open loop ends at the centre and
// phase 2 has to make up the difference). Each run is a real co-simulation of
// deploy/scenarios/tendon_move.yaml.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cosim/orchestrator/study_runner.hpp"
#include "cosim/orchestrator/tendon_studies.hpp"

namespace cosim {
namespace {

struct Target {
  const char* name;
  double alpha, beta, psi;  // deg
};

struct Row {
  std::string target, mode;
  double t_f = NAN, planning_ms = NAN, switch_error = NAN, switch_psi = NAN;
  nlohmann::json metrics;
};

double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return NAN;
  return std::strtod(text.c_str() + at + key.size(), nullptr);
}

std::string fmt(const char* f, double v) {
  if (std::isnan(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

std::string fmt_json(const char* f, const nlohmann::json& v) {
  return v.is_number() ? fmt(f, v.get<double>()) : std::string("never");
}

}  // namespace

int tendon_move_study(const StudyOptions& o) {
  const Target targets[] = {{"A", 30, 45, 0}, {"B", 40, 120, 10}, {"C", 20, 300, -10}};
  const char* modes[] = {"table", "online"};
  const std::string duration = "2s";
  StudyRunner runner(o.out_dir + "/tendon_move", o.dds);
  std::vector<Row> rows;
  std::printf(
      "Two-phase tendon arm moves (AI Memo 617 chapter 6, figure 6-8): full plant, 5 ms steps, "
      "%s, from upright rest\n",
      duration.c_str());
  std::ostringstream plot;
  for (const Target& t : targets) {
    for (const char* mode : modes) {
      const std::string run_name = std::string(t.name) + "_" + mode;
      char a[64], b[64], p[64];
      std::snprintf(a, sizeof(a), "controller.target.alpha=%g", t.alpha);
      std::snprintf(b, sizeof(b), "controller.target.beta=%g", t.beta);
      std::snprintf(p, sizeof(p), "controller.target.psi=%g", t.psi);
      const std::string dir =
          runner.run(run_name, "tendon_move",
                     {a, b, p, std::string("controller.mode=") + mode, "duration=" + duration});
      const auto m = StudyRunner::manifest(dir);
      Row r;
      r.target = t.name;
      r.mode = mode;
      r.metrics = m["metrics"];
      for (const auto& e : m["events"]) {
        const std::string d = e.value("detail", "");
        if (e.value("kind", "") == "planning") {
          r.t_f = number_after(d, "t_f = ");
          r.planning_ms = number_after(d, "planning ");
        }
        if (e.value("kind", "") == "phase") {
          // "error (theta, phi, psi) = (a, b, c) rad" at the switch: |(a, b)| and c (psi is
          // not controlled in phase 1, section 7.2 item 2).
          const auto at = d.find(") = (");
          double x = NAN, y = NAN, z = NAN;
          if (at != std::string::npos &&
              std::sscanf(d.c_str() + at + 5, "%lf, %lf, %lf", &x, &y, &z) == 3) {
            r.switch_error = std::hypot(x, y);
            r.switch_psi = z;
          }
        }
      }
      rows.push_back(r);
    }
  }

  std::ostringstream md;
  md << "| target (alpha, beta, psi) deg | mode | t_f (s) | planning (ms) | \\|(dtheta, dphi)\\| "
        "at switch "
        "(rad) | dpsi at switch (rad) | into 0.01 rad (s) | final error (rad) | peak I1, I2, I3, "
        "I4 (A) | saturated in phase 2 "
        "(s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::printf("  %-16s %-6s %7s %8s %8s %8s %9s %10s %-27s %6s\n", "target", "mode", "t_f",
              "plan ms", "sw th,ph", "sw psi", "0.01 rad", "final err", "peak I1..I4 (A)", "sat s");
  std::size_t i = 0;
  for (const Target& t : targets) {
    char label[64];
    std::snprintf(label, sizeof(label), "%s (%g, %g, %g)", t.name, t.alpha, t.beta, t.psi);
    for (int k = 0; k < 2; ++k, ++i) {
      const Row& r = rows[i];
      const auto& x = r.metrics;
      if (!x.contains("final_error"))
        throw std::runtime_error("run " + r.target + "_" + r.mode +
                                 " has no tendon metrics: " + x.dump());
      const std::string peaks = fmt("%.2f", x["peak_current_I1"].get<double>()) + ", " +
                                fmt("%.2f", x["peak_current_I2"].get<double>()) + ", " +
                                fmt("%.2f", x["peak_current_I3"].get<double>()) + ", " +
                                fmt("%.2f", x["peak_current_I4"].get<double>());
      std::printf("  %-16s %-6s %7s %8s %8s %8s %9s %10s %-27s %6s\n", label, r.mode.c_str(),
                  fmt("%.3f", r.t_f).c_str(), fmt("%.1f", r.planning_ms).c_str(),
                  fmt("%.4f", r.switch_error).c_str(), fmt("%.3f", r.switch_psi).c_str(),
                  fmt_json("%.3f", x["settle_time_s"]).c_str(),
                  fmt_json("%.2e", x["final_error"]).c_str(), peaks.c_str(),
                  fmt_json("%.3f", x["saturation_time_s"]).c_str());
      md << "| " << label << " | " << r.mode << " | " << fmt("%.3f", r.t_f) << " | "
         << fmt("%.1f", r.planning_ms) << " | " << fmt("%.4f", r.switch_error) << " | "
         << fmt("%.3f", r.switch_psi) << " | " << fmt_json("%.3f", x["settle_time_s"]) << " | "
         << fmt_json("%.2e", x["final_error"]) << " | " << peaks << " | "
         << fmt_json("%.3f", x["saturation_time_s"]) << " |\n";
    }
  }
  runner.write_file("tendon_move.md", md.str());

  // One panel per target: theta, phi, psi against time, table mode dashed, online solid, the
  // target as thin gray lines and the switch of each mode as a vertical mark.
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1500,520 noenhanced\n"
        "set output '"
     << runner.path("tendon_move.png")
     << "'\n"
        "set datafile separator ','\nset key autotitle columnhead\n"
        "set multiplot layout 1,3 title 'Two-phase control of the tendon arm (AI Memo 617 "
        "chapter 6, cf. figure 6-8): online solid, table dashed; gray: target'\n"
        "set grid\nset xlabel 't (s)'\nset ylabel 'angle (rad)'\nset key bottom right\n"
        "set xrange [0:1.5]\n";
  i = 0;
  for (const Target& t : targets) {
    const Row& on = rows[i + 1];
    const auto& x = on.metrics;
    gp << "set title 'target " << t.name << ": (alpha, beta, psi) = (" << t.alpha << ", " << t.beta
       << ", " << t.psi << ") deg'\n";
    const std::string f_on = runner.path(std::string(t.name) + "_online/plant.state.csv");
    const std::string f_tb = runner.path(std::string(t.name) + "_table/plant.state.csv");
    gp << "plot '" << f_on << "' using 2:3 with lines lw 2 lc rgb '#1f77b4' title 'theta online', "
       << "'" << f_on << "' using 2:4 with lines lw 2 lc rgb '#d62728' title 'phi online', "
       << "'" << f_on << "' using 2:5 with lines lw 2 lc rgb '#2ca02c' title 'psi online', "
       << "'" << f_tb << "' using 2:3 with lines dt 2 lw 2 lc rgb '#1f77b4' title 'theta table', "
       << "'" << f_tb << "' using 2:4 with lines dt 2 lw 2 lc rgb '#d62728' title 'phi table', "
       << "'" << f_tb << "' using 2:5 with lines dt 2 lw 2 lc rgb '#2ca02c' title 'psi table', "
       << x["target_theta"].get<double>() << " with lines lc rgb 'gray' notitle, "
       << x["target_phi"].get<double>() << " with lines lc rgb 'gray' notitle, "
       << x["target_psi"].get<double>() << " with lines lc rgb 'gray' notitle\n";
    i += 2;
  }
  gp << "unset multiplot\n";
  runner.gnuplot("tendon_move.gp", gp.str());
  std::printf("written: %s, %s\n", runner.path("tendon_move.md").c_str(),
              runner.path("tendon_move.png").c_str());
  return 0;
}

}  // namespace cosim

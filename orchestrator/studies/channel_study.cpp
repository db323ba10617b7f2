#include "cosim/orchestrator/channel_study.hpp"

#include <cmath>
#include <cstdio>
#include <iterator>
#include <sstream>

#include "cosim/orchestrator/study_runner.hpp"

namespace cosim {
namespace {

double col(const CsvTable& t, const std::vector<double>& row, const char* name) {
  return row[static_cast<std::size_t>(t.require_column(name))];
}

// The tendon arm at upright under its LQR, from theta = 0.02 rad, with the delay in one place.
void tendon_part(const StudyRunner& runner, std::ostringstream& md) {
  const double delays_ms[] = {0, 5, 12.5, 20, 30, 35};
  std::printf("Tendon arm, LQR at upright from theta = 0.02 rad, 5 ms steps, 4 s\n");
  std::printf("  %9s %9s %14s %14s\n", "place", "delay", "|e| at 0.3 s", "|e| over 3-4 s");
  md << "| delay in | delay (ms) | error norm at 0.3 s (rad) | largest error over 3-4 s (rad) |\n"
        "|---|---|---|---|\n";
  std::ostringstream plot;
  plot
      << "set terminal pngcairo size 900,600 noenhanced\nset output '"
      << runner.path("tendon_delay.png")
      << "'\nset title 'Tendon arm LQR at upright: actuator delay (solid), sensor delay (dashed)'\n"
         "set xlabel 't (s)'\nset ylabel '|(theta, phi, psi)| (rad)'\nset logscale y\n"
         "set yrange [1e-12:1]\nset grid\nset key outside right\nplot ";
  bool first = true;
  for (const char* place : {"actuator", "sensor"})
    for (std::size_t i = 0; i < std::size(delays_ms); ++i) {
      const double ms = delays_ms[i];
      std::ostringstream name, set;
      name << "tendon_" << place << "_" << ms << "ms";
      set << place << ".delay=" << std::llround(ms * 1000) << "us";
      const std::string dir = runner.run(
          name.str(), "tendon_delay", {set.str(), "duration=4s", "recorder.record=[plant.state]"});
      const CsvTable t = StudyRunner::signal(dir, "plant.state");
      double at_03 = 0, late = 0;
      for (const auto& row : t.rows) {
        const double e = std::hypot(col(t, row, "theta"), col(t, row, "phi"), col(t, row, "psi"));
        if (std::abs(col(t, row, "t") - 0.3) < 1e-9) at_03 = e;
        if (col(t, row, "t") >= 3.0) late = std::max(late, e);
      }
      std::printf("  %9s %6.1f ms %14.3e %14.3e\n", place, ms, at_03, late);
      char line[200];
      std::snprintf(line, sizeof(line), "| %s | %.1f | %.3e | %.3e |\n", place, ms, at_03, late);
      md << line;
      if (ms == 0 && std::string(place) == "sensor") continue;  // the same run as actuator 0
      plot << (first ? "" : ", ") << "'" << dir
           << "/plant.state.csv' every ::1 using 2:(sqrt($3**2 + $4**2 + $5**2)) with lines dt "
           << (std::string(place) == "actuator" ? 1 : 2) << " lc " << i + 1 << " title '" << place
           << " " << ms << " ms'";
      first = false;
    }
  plot << "\n";
  runner.gnuplot("tendon_delay.gp", "set datafile separator ','\n" + plot.str());
}

// The CMG initial-state case with the ideal sensor and with cmg_jitter.yaml's sensor.
void cmg_part(const StudyRunner& runner, std::ostringstream& md) {
  std::printf("CMG time-optimal law from theta_x = 7.5e-4 rad, 5 ms steps, 3 s\n");
  const std::string ideal = runner.run("cmg_ideal", "cmg_initial_state", {});
  const std::string jitter = runner.run("cmg_jitter", "cmg_jitter", {});
  md << "\n| sensor | settle time (s) | final theta_x (rad) | lost | superseded | mean delay (ms) "
        "|\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& [label, dir] : {std::pair<std::string, std::string>{"ideal", ideal},
                                   {"jittery, lossy (cmg_jitter)", jitter}}) {
    const auto m = StudyRunner::manifest(dir)["metrics"];
    double lost = 0, superseded = 0, delay = 0, n = 0;
    const CsvTable d = StudyRunner::signal(dir, "sensor.draws");
    for (const auto& row : d.rows) {
      lost += col(d, row, "lost");
      superseded += col(d, row, "superseded");
      delay += col(d, row, "delay");
      n += 1;
    }
    const double settle = m["settle_time_s"].is_number() ? m["settle_time_s"].get<double>() : NAN;
    std::printf(
        "  %-28s settle %.3f s, final theta_x %.3e rad, lost %.1f %%, superseded %.1f %%, "
        "mean delay %.2f ms\n",
        label.c_str(), settle, m["final_theta_x"].get<double>(), 100 * lost / n,
        100 * superseded / n, 1e3 * delay / n);
    char line[256];
    std::snprintf(line, sizeof(line), "| %s | %.3f | %.3e | %.1f %% | %.1f %% | %.2f |\n",
                  label.c_str(), settle, m["final_theta_x"].get<double>(), 100 * lost / n,
                  100 * superseded / n, 1e3 * delay / n);
    md << line;
  }
  runner.gnuplot(
      "cmg_jitter.gp",
      "set terminal pngcairo size 900,900 noenhanced\nset output '" +
          runner.path("cmg_jitter.png") +
          "'\nset datafile separator ','\nset multiplot layout 2,1\n"
          "set title 'CMG time-optimal law: ideal sensor vs jittery, lossy sensor'\n"
          "set xlabel 't (s)'\nset ylabel 'theta_x (rad)'\nset grid\n"
          "plot '" +
          ideal + "/plant.state.csv' every ::1 using 2:3 with lines title 'ideal', '" + jitter +
          "/plant.state.csv' every ::1 using 2:3 with lines title 'jittery, lossy'\n"
          "set title 'sensor.draws.csv: delay of each sample (lost samples at -1 ms)'\n"
          "set ylabel 'delay (ms)'\n"
          "plot '" +
          jitter +
          "/sensor.draws.csv' every ::1 using 2:($7 > 0 ? -1 : 1000*$4) "
          "with points pt 7 ps 0.4 title 'delay', 5 with lines lc rgb 'gray' title 'one step'\n"
          "unset multiplot\n");
}

}  // namespace

int channel_study(const StudyOptions& o) {
  StudyRunner runner(o.out_dir + "/channels", o.dds);
  std::ostringstream md;
  tendon_part(runner, md);
  cmg_part(runner, md);
  runner.write_file("channels.md", md.str());
  std::printf("written: %s, %s, %s\n", runner.path("channels.md").c_str(),
              runner.path("tendon_delay.png").c_str(), runner.path("cmg_jitter.png").c_str());
  return 0;
}

}  // namespace cosim

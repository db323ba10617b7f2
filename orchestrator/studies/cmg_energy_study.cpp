// Section IV-E of NASA CR-66904: the time + energy law's weighting k_bar trades time for energy.
// A sweep over k_bar, each point a co-simulation of deploy/scenarios/cmg_time_energy.yaml:
// time to enter the 1e-5 rad circle and the energy of eq. (25) (k = 0) spent until then.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cosim/orchestrator/cmg_run_metrics.hpp"
#include "cosim/orchestrator/cmg_studies.hpp"
#include "cosim/orchestrator/study_runner.hpp"

namespace cosim {

int cmg_energy_study(const StudyOptions& o) {
  const double k_bars[] = {0.0, 0.01, 0.03, 0.1, 0.3, 1.0};
  const double radius = 1e-5;
  StudyRunner runner(o.out_dir + "/energy", o.dds);
  std::ostringstream md, dat;
  md << "| k_bar (s/ft-lb) | time to 1e-5 rad (s) | energy eq. (25), k = 0 (ft-lb) |\n"
        "|---|---|---|\n";
  dat << "# k_bar time_s energy\n";
  std::printf("Time + energy law (section IV-E): k_bar sweep from (x1, x2) = (7.5e-4 rad, 0), "
              "1 ms steps\n  %10s %14s %16s\n",
              "k_bar", "time (s)", "energy (ft-lb)");
  double prev_t = -1, prev_e = 1e300;
  bool monotone = true;
  for (double k : k_bars) {
    char set[64];
    std::snprintf(set, sizeof(set), "controller.k_bar=%g", k);
    char name[32];
    std::snprintf(name, sizeof(name), "k_bar_%g", k);
    const std::string dir = runner.run(name, "cmg_time_energy", {set});
    CsvTable state = StudyRunner::signal(dir, "plant.state");
    CsvTable command = StudyRunner::signal(dir, "controller.command");
    const int cx = state.column("theta_x"), cy = state.column("theta_y"), ct = state.column("t");
    std::size_t n = state.rows.size();
    for (std::size_t i = 0; i < state.rows.size(); ++i)
      if (std::hypot(state.rows[i][cx], state.rows[i][cy]) <= radius) {
        n = i;
        break;
      }
    const double t_in = n < state.rows.size() ? state.rows[n][ct] : NAN;
    // Energy spent until the circle is entered: eq. (25) over the rows before it.
    state.rows.resize(n + 1 <= state.rows.size() ? n + 1 : state.rows.size());
    command.rows.resize(std::min(command.rows.size(), state.rows.size()));
    const double e = *compute_cmg_metrics(state, &command, {}).energy_eq25;
    std::printf("  %10g %14.3f %16.3f\n", k, t_in, e);
    if (!(t_in > prev_t) || !(e < prev_e)) monotone = false;
    prev_t = t_in;
    prev_e = e;
    char row[128];
    std::snprintf(row, sizeof(row), "| %g | %.3f | %.3f |\n", k, t_in, e);
    md << row;
    dat << k << " " << t_in << " " << e << "\n";
  }
  std::printf("  energy falls and time rises as k_bar grows: %s\n", monotone ? "yes" : "NO");
  runner.write_file("energy.md", md.str());
  runner.write_file("energy.dat", dat.str());
  const std::string d = runner.path("energy.dat");
  runner.gnuplot("energy.gp",
                 "set terminal pngcairo size 900,600 noenhanced\n"
                 "set output '" + runner.path("energy_time_tradeoff.png") + "'\n"
                 "set title 'CMG time + energy law (section IV-E): the k_bar trade-off'\n"
                 "set xlabel 'k_bar (s/ft-lb)'\nset logscale x\nset grid\n"
                 "set ylabel 'energy of eq. (25) until the 1e-5 rad circle (ft-lb)'\n"
                 "set y2label 'time to the 1e-5 rad circle (s)'\nset y2tics\nset ytics nomirror\n"
                 "plot '" + d + "' using ($1>0?$1:1e-3):3 with linespoints pt 7 title 'energy', "
                 "'" + d + "' using ($1>0?$1:1e-3):2 axes x1y2 with linespoints pt 5 title 'time'\n");
  std::printf("written: %s, %s (k_bar = 0 is drawn at 1e-3 on the log axis)\n",
              runner.path("energy.md").c_str(), runner.path("energy_time_tradeoff.png").c_str());
  return monotone ? 0 : 1;
}

}  // namespace cosim

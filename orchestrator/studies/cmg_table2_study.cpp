// Table II of NASA CR-66904: time for the time-optimal law to bring the platform from an initial
// error into the circle of radius 1e-5 rad in the (x1, x3) plane, against the theoretical
// double-integrator minimum (each axis on its own time-optimal trajectory with alpha_bar).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cmg_time_optimal_law.hpp"
#include "cosim/orchestrator/cmg_studies.hpp"
#include "cosim/orchestrator/study_runner.hpp"
#include "double_integrator_min_time.hpp"

namespace cosim {

int cmg_table2_study(const StudyOptions& o) {
  struct Case {
    double x1, x2, x3, x4;
  };
  // Our own initial states in the region of Figures 6-7 (|x1|, |x3| <= 7.5e-4 rad): the figures
  // did not survive the OCR, so the report's states 1-4 are unknown.
  const Case cases[] = {{7.5e-4, 0.0, 0.0, 0.0},
                        {7.5e-4, 0.0, 7.5e-4, 0.0},
                        {-6e-4, 3e-4, 4e-4, -2e-4},
                        {2e-4, -6e-4, -7.5e-4, 5e-4},
                        {5e-4, 5e-4, -5e-4, -5e-4}};
  const double radius = 1e-5;
  const double alpha_bar = CmgTimeOptimalLaw{}.alpha_bar_x();  // alpha H / I_x (eq. 37)
  StudyRunner runner(o.out_dir + "/table2", o.dds);
  std::ostringstream md, csv;
  md << "| initial state (x1, x2, x3, x4) | theoretical minimum (s) | closed loop (s) | ratio |\n"
        "|---|---|---|---|\n";
  csv << "x1,x2,x3,x4,minimum_s,closed_loop_s,ratio\n";
  std::printf("Table II: time to the 1e-5 rad circle in the x1-x3 plane (1 ms steps)\n");
  std::printf("  %-44s %10s %12s %7s\n", "initial state (rad, rad/s)", "minimum", "closed loop",
              "ratio");
  double worst = 0.0;
  int i = 0;
  for (const auto& c : cases) {
    char sets[4][64];
    std::snprintf(sets[0], 64, "plant.initial_state.theta_x=%.17g", c.x1);
    std::snprintf(sets[1], 64, "plant.initial_state.theta_x_dot=%.17g", c.x2);
    std::snprintf(sets[2], 64, "plant.initial_state.theta_y=%.17g", c.x3);
    std::snprintf(sets[3], 64, "plant.initial_state.theta_y_dot=%.17g", c.x4);
    const std::string dir = runner.run("state_" + std::to_string(++i), "cmg_initial_state",
                                       {"step=1ms", "duration=3s", sets[0], sets[1], sets[2],
                                        sets[3], "recorder.record=[plant.state]"});
    const CsvTable t = StudyRunner::signal(dir, "plant.state");
    const int ct = t.column("t"), cx = t.column("theta_x"), cy = t.column("theta_y");
    double entered = -1;
    for (const auto& row : t.rows)
      if (std::hypot(row[cx], row[cy]) <= radius) {
        entered = row[ct];
        break;
      }
    const double t_min =
        double_integrator_pair_time_to_circle(c.x1, c.x2, alpha_bar, c.x3, c.x4, alpha_bar, radius);
    const double ratio = entered > 0 ? entered / t_min : NAN;
    worst = std::max(worst, ratio);
    char label[96];
    std::snprintf(label, sizeof(label), "(%+.1e, %+.1e, %+.1e, %+.1e)", c.x1, c.x2, c.x3, c.x4);
    std::printf("  %-44s %9.3fs %11.3fs %7.3f\n", label, t_min, entered, ratio);
    char row[256];
    std::snprintf(row, sizeof(row), "| %s | %.3f | %.3f | %.3f |\n", label, t_min, entered, ratio);
    md << row;
    csv << c.x1 << "," << c.x2 << "," << c.x3 << "," << c.x4 << "," << t_min << "," << entered
        << "," << ratio << "\n";
  }
  std::printf(
      "  worst ratio %.3f; the report's Table II: 1.023/0.702 = 1.46, 0.772/0.602 = 1.28, "
      "0.420/0.402 = 1.04, 0.535/0.502 = 1.07\n",
      worst);
  runner.write_file("table2.md", md.str());
  runner.write_file("table2.csv", csv.str());
  std::printf("written: %s, %s\n", runner.path("table2.md").c_str(),
              runner.path("table2.csv").c_str());
  return worst <= 1.5 ? 0 : 1;
}

}  // namespace cosim

// Table I of NASA CR-66904: the maximum theta_y deviation caused by the coupling while the
// time-optimal law rejects a disturbance about x, for the report's five disturbances.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "cosim/orchestrator/cmg_studies.hpp"
#include "cosim/orchestrator/study_runner.hpp"

namespace cosim {

int cmg_table1_study(const StudyOptions& o) {
  struct Case {
    const char* name;
    const char* label;
    double report_deg;  // Table I, "Maximum Deviation of theta_y (degrees)"
  };
  const Case cases[] = {{"step", "step        M_x = 25 ft-lb", 1.0e-5},
                        {"ramp", "ramp        M_x = 5t ft-lb", 1.0e-5},
                        {"sin_pi", "sinusoidal  M_x = 10 sin(pi t) ft-lb", 1.6e-5},
                        {"sin_4pi", "sinusoidal  M_x = 10 sin(4 pi t) ft-lb", 1.09e-5},
                        {"sin_10pi", "sinusoidal  M_x = 10 sin(10 pi t) ft-lb", 1.08e-5}};
  StudyRunner runner(o.out_dir + "/table1", o.dds);
  std::ostringstream md, csv;
  md << "| case | report (deg) | ours (deg) | run length |\n|---|---|---|---|\n";
  csv << "case,report_deg,ours_deg,duration_s,step_s\n";
  std::printf("Table I: maximum deviation of theta_y due to coupling (1 ms steps)\n");
  std::printf("  %-40s %14s %14s %9s\n", "case", "report (deg)", "ours (deg)", "length");
  for (const auto& c : cases) {
    const std::string dir = runner.run(c.name, std::string("cmg_table1_") + c.name, {});
    const auto m = StudyRunner::manifest(dir);
    const double ours = m["metrics"]["max_abs_theta_y"].get<double>() * 180.0 / std::numbers::pi;
    const double length = m["steps"].get<double>() * m["step_ns"].get<double>() * 1e-9;
    std::printf("  %-40s %14.3g %14.3g %8.1fs\n", c.label, c.report_deg, ours, length);
    char row[256];
    std::snprintf(row, sizeof(row), "| %s | %.3g | %.3g | %.1f s |\n", c.label, c.report_deg,
                  ours, length);
    md << row;
    csv << c.name << "," << c.report_deg << "," << ours << "," << length << ",0.001\n";
  }
  runner.write_file("table1.md", md.str());
  runner.write_file("table1.csv", csv.str());
  std::printf("written: %s, %s\n", runner.path("table1.md").c_str(),
              runner.path("table1.csv").c_str());
  return 0;
}

}  // namespace cosim

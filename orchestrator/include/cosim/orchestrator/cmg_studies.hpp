#pragma once
// The CMG report's tables and the time-delay study, each computed from real co-simulation runs
// (`cosim study NAME`). Each prints its table beside the report's and writes it (Markdown, CSV,
// and PNG plots where useful) into the study directory. Returns an exit code.
#include <string>

namespace cosim {

struct StudyOptions {
  std::string out_dir = "runs/study";
  std::string dds = "cyclone";
  int jobs = 0;  // runs at a time in the studies that sweep (0: the machine's cores)
};

int cmg_table1_study(const StudyOptions& o);  // Table I: max theta_y from coupling, 5 cases
int cmg_table2_study(const StudyOptions& o);  // Table II: time to the 1e-5 rad circle / minimum
int cmg_delay_study(const StudyOptions& o);   // section IV-F: sensor delay and the limit cycle
int cmg_energy_study(const StudyOptions& o);  // section IV-E: k_bar sweep, energy vs time
int cmg_polar_study(const StudyOptions& o);   // section IV-G: polar feedback trajectories

}  // namespace cosim

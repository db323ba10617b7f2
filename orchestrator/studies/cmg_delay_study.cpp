// Section IV-F of NASA CR-66904 leaves sensor and actuator delay aside. With a sensor delay of
// tau, the sampled bang-bang law switches late and settles into a limit cycle; a double
// integrator x'' = -alpha_bar sgn(...) switching tau late overshoots by about alpha_bar tau^2,
// the reference line drawn beside the measured amplitudes.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cmg_time_optimal_law.hpp"
#include "cosim/orchestrator/cmg_studies.hpp"
#include "cosim/orchestrator/study_runner.hpp"

namespace cosim {

int cmg_delay_study(const StudyOptions& o) {
  const int delays_ms[] = {0, 1, 2, 5, 10, 15, 20, 25, 30, 50};
  const double alpha_bar = CmgTimeOptimalLaw{}.alpha_bar_x();  // alpha H / I_x (eq. 37)
  const double radius = 1e-5;
  const double t_cycle = 4.0;  // the limit cycle is measured over [4 s, 6 s]
  StudyRunner runner(o.out_dir + "/delay", o.dds);
  std::ostringstream md, dat;
  md << "| sensor delay (ms) | amplitude (rad) | period (s) | alpha_bar tau^2 (rad) | 1e-5 rad "
        "held |\n"
        "|---|---|---|---|---|\n";
  dat << "# delay_s amplitude_rad period_s alpha_bar_tau2\n";
  std::printf(
      "Sensor delay study: time-optimal law from (x1, x2) = (7.5e-4 rad, 0), 1 ms steps, "
      "6 s; limit cycle over t >= %.0f s\n",
      t_cycle);
  std::printf("  %8s %14s %11s %16s %6s\n", "delay", "amplitude", "period", "alpha_bar tau^2",
              "held");
  int first_lost = -1;
  for (int d : delays_ms) {
    const std::string dir =
        runner.run("delay_" + std::to_string(d) + "ms", "cmg_initial_state",
                   {"step=1ms", "duration=6s", "sensor.delay_steps=" + std::to_string(d),
                    "recorder.record=[plant.state]"});
    const CsvTable t = StudyRunner::signal(dir, "plant.state");
    const int ct = t.column("t"), cx = t.column("theta_x"), cy = t.column("theta_y");
    double amplitude = 0.0;
    std::vector<double> crossings;
    double prev = NAN;
    for (const auto& row : t.rows) {
      if (row[ct] < t_cycle) continue;
      amplitude = std::max(amplitude, std::hypot(row[cx], row[cy]));
      if (!std::isnan(prev) && prev < 0.0 && row[cx] >= 0.0) crossings.push_back(row[ct]);
      prev = row[cx];
    }
    const double period = crossings.size() >= 2 ? (crossings.back() - crossings.front()) /
                                                      static_cast<double>(crossings.size() - 1)
                                                : NAN;
    const double tau = d * 1e-3;
    const double ref = alpha_bar * tau * tau;
    const bool held = amplitude <= radius;
    if (!held && first_lost < 0) first_lost = d;
    std::printf("  %6d ms %14.3e %10.4fs %16.3e %6s\n", d, amplitude, period, ref,
                held ? "yes" : "no");
    char row[256];
    std::snprintf(row, sizeof(row), "| %d | %.3e | %.4f | %.3e | %s |\n", d, amplitude, period, ref,
                  held ? "yes" : "no");
    md << row;
    dat << tau << " " << amplitude << " " << period << " " << ref << "\n";
  }
  if (first_lost >= 0)
    std::printf("  the 1e-5 rad region is no longer held from a delay of %d ms on\n", first_lost);
  else
    std::printf("  the 1e-5 rad region is held at every delay tried\n");
  runner.write_file("delay.md", md.str());
  runner.write_file("delay.dat", dat.str());
  runner.gnuplot(
      "delay.gp",
      "set terminal pngcairo size 900,600 noenhanced\n"
      "set output '" +
          runner.path("delay_amplitude.png") +
          "'\n"
          "set title 'CMG time-optimal law with sensor delay: limit-cycle amplitude'\n"
          "set xlabel 'sensor delay tau (s)'\nset ylabel 'amplitude of (theta_x, theta_y) (rad)'\n"
          "set logscale xy\nset grid\nset key left top\n"
          "plot '" +
          runner.path("delay.dat") +
          "' using 1:($2>0?$2:1/0) with linespoints pt 7 "
          "title 'co-simulation (1 ms steps)', "
          "'" +
          runner.path("delay.dat") +
          "' using 1:4 with lines dt 2 title 'alpha_bar tau^2', "
          "1e-5 with lines lc rgb 'gray' title '1e-5 rad region'\n");
  std::printf("written: %s, %s\n", runner.path("delay.md").c_str(),
              runner.path("delay_amplitude.png").c_str());
  return 0;
}

}  // namespace cosim

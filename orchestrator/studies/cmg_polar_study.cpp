// Section IV-G and the appendix of NASA CR-66904: the polar-coordinate feedback. Figures 14-17
// of the report show the Table A-1 / Figure A-1 feedback on the reduced problem (A-1)-(A-4) in
// the p-r plane and the z1-z3 plane for two initial points; this study draws the same for two
// points of ours (the report's points A and B are not legible), and adds a co-simulation of
// the Table A-2 law on the eq. (23) plant (deploy/scenarios/cmg_polar.yaml).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "cmg_polar_law.hpp"
#include "cosim/orchestrator/cmg_studies.hpp"
#include "cosim/orchestrator/study_runner.hpp"
#include "polar_reduced_model.hpp"

namespace cosim {

int cmg_polar_study(const StudyOptions& o) {
  constexpr double kPi = std::numbers::pi;
  struct Start {
    const char* name;
    PolarReducedState q0;
  };
  const Start starts[] = {{"A", {0.03, 0.02, kPi / 2.0}}, {"B", {0.05, 0.01, -2.0 * kPi / 3.0}}};
  StudyRunner runner(o.out_dir + "/polar", o.dds);
  const double h = 1e-3, p_tol = 4e-4, r_tol = 4e-4;
  std::printf("Polar-coordinate feedback (Table A-1, Figure A-1 switch at psi = +-pi/6, square "
              "region) on the reduced problem (A-1)-(A-4), 1 ms steps\n");
  int failures = 0;
  for (const auto& st : starts) {
    const PolarReducedModel model;
    ReducedRectState z = from_polar(st.q0, 0.3);
    std::ostringstream dat;
    dat << "# t p r psi z1 z2 z3 z4\n";
    double reached = -1;
    for (int k = 0; k < 3000; ++k) {
      const PolarReducedState q = to_polar(z);
      dat << k * h << " " << q.p << " " << q.r << " " << q.psi << " " << z.z1 << " " << z.z2
          << " " << z.z3 << " " << z.z4 << "\n";
      if (q.p <= p_tol && q.r <= r_tol) {
        reached = k * h;
        break;
      }
      const PolarTableResult c = polar_table_a1(q.p, q.r, q.psi, model.k(), {});
      z = model.step(z, v_from_w(c.w, velocity_angle(z)), h);
    }
    std::printf("  point %s (p, r, psi) = (%.3f, %.3f, %+.3f): reaches (p, r) <= (%.0e, %.0e) at "
                "%.3f s\n",
                st.name, st.q0.p, st.q0.r, st.q0.psi, p_tol, r_tol, reached);
    if (reached < 0) ++failures;
    const std::string file = std::string("reduced_") + st.name + ".dat";
    runner.write_file(file, dat.str());
    const std::string d = runner.path(file);
    runner.gnuplot(std::string("polar_") + st.name + ".gp",
                   "set terminal pngcairo size 1200,550 noenhanced\n"
                   "set output '" + runner.path(std::string("polar_point_") + st.name + ".png") +
                       "'\nset multiplot layout 1,2 title 'Polar feedback, point " + st.name +
                       " (cf. report Figures 14-17)'\n"
                       "set grid\nset xlabel 'r'\nset ylabel 'p'\nset title 'p-r plane'\n"
                       "plot '" + d + "' using 3:2 with lines lw 2 title 'feedback trajectory'\n"
                       "set xlabel 'z1'\nset ylabel 'z3'\nset title 'z1-z3 plane'\n"
                       "plot '" + d + "' using 5:7 with lines lw 2 title 'feedback trajectory'\n"
                       "unset multiplot\n");
  }
  // The Table A-2 law on the full eq. (23) plant, through DDS.
  const std::string dir = runner.run("cosim_table_a2", "cmg_polar", {});
  const auto m = StudyRunner::manifest(dir);
  std::printf("  co-simulation, Table A-2 on eq. (23) from (x1, x3) = (7.5e-4, 3e-4) rad: settles "
              "within 1e-5 rad at %s s\n",
              m["metrics"]["settle_time_s"].dump().c_str());
  runner.gnuplot("polar_cosim.gp",
                 "set terminal pngcairo size 700,600 noenhanced\n"
                 "set output '" + runner.path("polar_cosim_x1_x3.png") + "'\n"
                 "set title 'Polar law (Table A-2) on the eq. (23) plant, co-simulation'\n"
                 "set grid\nset xlabel 'theta_x (rad)'\nset ylabel 'theta_y (rad)'\n"
                 "set datafile separator ','\n"
                 "plot '" + dir + "/plant.state.csv' every ::1 using 3:5 with lines lw 2 "
                 "title 'x1-x3 path'\n");
  std::printf("written: %s, %s, %s\n", runner.path("polar_point_A.png").c_str(),
              runner.path("polar_point_B.png").c_str(),
              runner.path("polar_cosim_x1_x3.png").c_str());
  return failures == 0 ? 0 : 1;
}

}  // namespace cosim

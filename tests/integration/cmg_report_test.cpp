// The NASA CR-66904 numbers, checked through real co-simulations (`cosim run` of the shipped
// scenarios): each test names the table or equation it checks and its tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cosim/core/csv_signal_file.hpp"
#include "outer_gimbal_min_time.hpp"
#include "run_helpers.hpp"

using namespace cosim::testing;

namespace {

std::string run_scenario(const std::string& name, const std::vector<std::string>& sets = {}) {
  const std::string dir = scratch_dir(name);
  std::vector<std::string> args = {"run", scenario(name), "--out", dir, "--quiet"};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = run_cosim(args, 300);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

}  // namespace

// Section IV-C: from (x5, x6) = (0, 1.2e-3 rad/s) the outer-gimbal law reaches the origin at
// t_f = (1 + sqrt 2) b / delta = 25.54 s (report: 25.5 s), delta = I beta / I_z. Reached means
// |x6| < delta h and |x5| < 1e-6 rad + 2 V h, V = b/sqrt(2) the speed at the switch (the sampled
// law switches up to one step late). Asserted within 1 %.
TEST(CmgReport, SectionIVC_OuterGimbalReachesTheOriginAtTheClosedFormTime) {
  const std::string dir = run_scenario("cmg_outer_gimbal");
  const double delta = cosim::outer_gimbal_delta(13.0, 0.1745, 20000.0);
  const double b = 1.2e-3, h = 0.005;
  const double t_f = cosim::outer_gimbal_min_time(0.0, b, delta);
  EXPECT_NEAR(t_f, 25.54, 0.005);
  const auto t = cosim::read_csv_table(dir + "/plant.state.csv");
  const int ct = t.column("t"), c5 = t.column("theta_z"), c6 = t.column("theta_z_dot");
  double reached = -1;
  for (const auto& row : t.rows)
    if (std::abs(row[c6]) < delta * h &&
        std::abs(row[c5]) < 1e-6 + 2.0 * (b / std::sqrt(2.0)) * h && row[ct] > 1.0) {
      reached = row[ct];
      break;
    }
  std::printf("outer gimbal: closed form %.3f s, co-simulation %.3f s (report 25.5 s)\n", t_f,
              reached);
  ASSERT_GT(reached, 0.0) << "never reached the origin";
  EXPECT_NEAR(reached, t_f, 0.01 * t_f);
}

// Table I: the maximum theta_y deviation caused by coupling stays below 1.6e-5 degrees for the
// report's five disturbances about x (our run: 1 ms steps, 1.9 s for the step, 4 s otherwise).
TEST(CmgReport, TableI_CouplingKeepsThetaYBelow1p6e5Degrees) {
  for (const char* c : {"step", "ramp", "sin_pi", "sin_4pi", "sin_10pi"}) {
    const std::string dir = run_scenario(std::string("cmg_table1_") + c);
    const auto m = read_manifest(dir);
    const double deg = m["metrics"]["max_abs_theta_y"].get<double>() * 180.0 / std::numbers::pi;
    std::printf("Table I %-9s max |theta_y| = %.3g deg (bound 1.6e-5)\n", c, deg);
    EXPECT_LT(deg, 1.6e-5) << c;
    EXPECT_GT(deg, 0.0) << c << ": no coupling at all is suspicious";
  }
}

// The report's central claim (section I): laws designed on the simplified model (eq. 23) also
// stabilize the "original equations". Through DDS: the time-optimal law from (7.5e-4 rad, 0)
// at 1 ms enters and stays in the 1e-5 rad circle on every plant model within 1.5x the
// double-integrator minimum of 1.077 s (Table II's criterion).
TEST(CmgReport, LawsDesignedOnEq23StabilizeTheNonlinearAndGimbalInertiaPlants) {
  for (const char* model : {"simplified", "nonlinear", "gimbal_inertia"}) {
    const std::string dir =
        run_scenario("cmg_initial_state", {"step=1ms", "duration=2s",
                                           std::string("plant.model=") + model});
    const auto m = read_manifest(dir);
    ASSERT_FALSE(m["metrics"]["settle_time_s"].is_null()) << model;
    const double settle = m["metrics"]["settle_time_s"].get<double>();
    std::printf("plant %-15s settles (enter and stay in 1e-5 rad) at %.3f s\n", model, settle);
    EXPECT_LE(settle, 1.5 * 1.077) << model;
  }
}

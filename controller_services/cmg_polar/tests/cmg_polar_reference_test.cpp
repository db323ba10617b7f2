// Reference tests of the polar-coordinate feedback of NASA CR-66904 appendix (Table A-1 with the
// Figure A-1 psi = +-pi/6 switch) on the reduced system of eqs. (105)-(107), and of Table A-2 on
// the eq. (23) plant. Each test names what it checks and its tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "cmg_plant_stepper.hpp"
#include "cmg_polar_law.hpp"
#include "polar_reduced_model.hpp"

namespace cosim {
namespace {

constexpr double kPi = std::numbers::pi;

struct ReducedRun {
  double time = -1.0;  // first step end inside the target; -1 if never
  PolarReducedState end;
  double max_p = 0.0;
};

// Closed loop on the reduced system: Table A-1 at each step start, (v1, v2) from (w1, w2) by
// eqs. (81), (82) with the current Theta, held over the step (RK4 substeps of eqs. A-1..A-4).
ReducedRun run_reduced(PolarReducedState q0, double h, double t_max, double p_tol, double r_tol,
                       PolarTableParameters t = {}) {
  const PolarReducedModel model;
  ReducedRectState z = from_polar(q0, 0.3);
  ReducedRun out;
  const int n = static_cast<int>(std::ceil(t_max / h));
  for (int k = 0; k < n; ++k) {
    const PolarReducedState q = to_polar(z);
    const PolarTableResult c = polar_table_a1(q.p, q.r, q.psi, model.k(), t);
    z = model.step(z, v_from_w(c.w, velocity_angle(z)), h);
    const PolarReducedState e = to_polar(z);
    out.max_p = std::max(out.max_p, e.p);
    if (e.p <= p_tol && e.r <= r_tol) {
      out.time = (k + 1) * h;
      out.end = e;
      return out;
    }
  }
  out.end = to_polar(z);
  return out;
}

// Target ("near the origin of the p-r plane"): p <= 4e-4 rad-s and r <= 4e-4 rad, i.e. with the
// I_x/H = 40 s scaling of eqs. (45)-(46) |(theta_x, theta_y)| <= 1e-5 rad (Table II's circle) and
// |(theta_x_dot, theta_y_dot)| <= 1e-5 rad/s.
constexpr double kPTol = 4e-4;
constexpr double kRTol = 4e-4;

// Appendix, Figures 14-17: the Table A-1 / Figure A-1 feedback drives two initial points to the
// origin of the p-r plane (the figures' points A, B are not legible in the OCR text; these two
// are in the figures' range, p <= 0.05: A moving sideways, B moving away). 1 ms steps, both
// control regions, within 3 s.
TEST(CmgPolarReference, AppendixTableA1_TwoInitialPointsReachTheOrigin) {
  struct Start {
    const char* name;
    PolarReducedState q0;
  };
  const Start starts[] = {{"A", {0.03, 0.02, kPi / 2.0}}, {"B", {0.05, 0.01, -2.0 * kPi / 3.0}}};
  for (const Start& st : starts) {
    for (const PolarControlRegion reg :
         {PolarControlRegion::kSquare, PolarControlRegion::kCircular}) {
      PolarTableParameters t;
      t.region = reg;
      const ReducedRun r = run_reduced(st.q0, 1e-3, 3.0, kPTol, kRTol, t);
      std::printf(
          "point %s (p, r, psi) = (%.3f, %.3f, %+.3f), %s region: reached at %.3f s, end "
          "(p, r) = (%.2e, %.2e), peak p %.3f\n",
          st.name, st.q0.p, st.q0.r, st.q0.psi,
          reg == PolarControlRegion::kSquare ? "square" : "circular", r.time, r.end.p, r.end.r,
          r.max_p);
      EXPECT_GT(r.time, 0.0) << "point " << st.name << " did not reach the origin";
    }
  }
}

// Along psi = 0 the reduced system is the double integrator p'' = -w1 (eqs. 105, 106; the K r^2
// term is cancelled by w2 = -K r^3, Table A-1 cases 1 and 3), so from rest at p0 the feedback
// must take the time-optimal 2 sqrt(p0 / alpha) = 1.355 s for p0 = 0.04: checked within 1 %.
TEST(CmgPolarReference, AppendixTableA1_RadialCaseIsTimeOptimal) {
  const double p0 = 0.04;
  const double t_opt = 2.0 * std::sqrt(p0 / PolarTableParameters{}.alpha);
  const ReducedRun r = run_reduced({p0, 0.0, 0.0}, 1e-3, 3.0, kPTol, kRTol);
  std::printf("radial from p = %.3f: reached at %.4f s, time-optimal %.4f s\n", p0, r.time, t_opt);
  ASSERT_GT(r.time, 0.0);
  EXPECT_NEAR(r.time, t_opt, 0.01 * t_opt);
}

// Table A-2 on the eq. (23) plant (CmgPlantStepper, 1 ms ZOH, from CmgState): from
// (x1, x3) = (7.5e-4, 3e-4) rad the loop enters the 1e-5 rad circle in the x1-x3 plane within
// 3 s, and |x6| stays below 1e-6 rad/s: u3 of eq. (103) = (26) makes x6' = 0 at each step start,
// but x7, x8 move while u3 is held, so the zero-order hold leaves an O(h) residue (2.3e-7 seen).
TEST(CmgPolarReference, TableA2_OnTheSimplifiedPlantEntersThe1em5Circle) {
  const CmgPolarLaw law;
  CmgPlantStepper plant;
  CmgState x;
  x.theta_x = 7.5e-4;
  x.theta_y = 3e-4;
  const double h = 1e-3;
  double t_in = -1.0;
  double max_x6 = 0.0;
  for (int k = 0; k < 3000 && t_in < 0.0; ++k) {
    x = plant.step(x, law(to_measurement(x)), CmgDisturbance{}, k * h, h);
    max_x6 = std::max(max_x6, std::abs(x.theta_z_dot));
    if (std::hypot(x.theta_x, x.theta_y) <= 1e-5) t_in = (k + 1) * h;
  }
  std::printf(
      "Table A-2 on eq. (23): entered the 1e-5 rad circle at %.3f s; gimbals (%.3e, %.3e, %.3e) "
      "rad, x10 %.3e rad/s, peak |x6| %.2e rad/s\n",
      t_in, x.theta1, x.theta2, x.theta3, x.theta3_dot, max_x6);
  EXPECT_GT(t_in, 0.0);
  EXPECT_LT(max_x6, 1e-6);
}

}  // namespace
}  // namespace cosim

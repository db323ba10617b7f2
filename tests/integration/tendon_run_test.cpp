// The tendon arm through DDS: `cosim run deploy/scenarios/tendon_step.yaml` reproduces the
// model alone bit for bit, and so the memo's Table 2-1 (MIT AI Memo 617).
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/core/csv_signal_file.hpp"
#include "full_tendon_model.hpp"
#include "reduced_tendon_model.hpp"
#include "run_helpers.hpp"
#include "tendon_memo_tables.hpp"
#include "cosim/sim_time.hpp"
#include "tendon_plant_stepper.hpp"

using namespace cosim::testing;

namespace {

std::string last_dir;

cosim::CsvTable run_tendon(const std::string& name, const std::string& model) {
  const std::string dir = scratch_dir(name);
  last_dir = dir;
  const auto r = run_cosim({"run", scenario("tendon_step"), "--out", dir, "--quiet", "--set",
                            "plant.model=" + model});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return cosim::read_csv_table(dir + "/plant.state.csv");
}

// The model alone, stepped exactly as the plant service steps it: one 5 ms TendonPlantStepper
// step per co-simulation step, t_k from integer nanoseconds.
std::vector<cosim::TendonState> alone(const cosim::TendonModel& m) {
  cosim::TendonPlantStepper stepper(m, cosim::default_tendon_cvode_settings(),
                                    cosim::TendonDomainPolicy::kContinue);
  std::vector<cosim::TendonState> xs{cosim::TendonState{}};
  const cosim::SimTimeNs h = 5'000'000;
  for (cosim::StepIndex k = 0; k < 36; ++k)
    xs.push_back(stepper
                     .step(xs.back(), {0, 4, 0, 4}, cosim::to_seconds(cosim::step_start(k, h)),
                           cosim::to_seconds(h))
                     .state);
  return xs;
}

}  // namespace

TEST(TendonRun, ReducedModelThroughDdsIsTheModelAloneAndTable21b) {
  const auto t = run_tendon("tendon_reduced", "reduced");
  const auto ref = alone(cosim::ReducedTendonModel{});
  ASSERT_GE(t.rows.size(), ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) {
    // Bit for bit: the same stepper, the same held inputs, %.17g on disk.
    EXPECT_EQ(t.rows[k][2], ref[k].theta) << "step " << k;
    EXPECT_EQ(t.rows[k][3], ref[k].phi) << "step " << k;
    EXPECT_EQ(t.rows[k][5], ref[k].theta_dot) << "step " << k;
    EXPECT_EQ(t.rows[k][6], ref[k].phi_dot) << "step " << k;
  }
  // Table 2-1(b), every printed row, to its printed precision (4 decimals, +-1 in the last).
  for (const auto& row : cosim::tendon_memo::kTable21b) {
    const auto k = static_cast<std::size_t>(std::lround(row[0] / 5.0));
    EXPECT_NEAR(t.rows[k][2], row[1], 1.5e-4) << "theta at " << row[0] << " ms";
    EXPECT_NEAR(t.rows[k][3], row[2], 1.5e-4) << "phi at " << row[0] << " ms";
    EXPECT_NEAR(t.rows[k][5], row[3], 1.5e-4) << "theta_dot at " << row[0] << " ms";
    EXPECT_NEAR(t.rows[k][6], row[4], 1.5e-4) << "phi_dot at " << row[0] << " ms";
  }
}

TEST(TendonRun, FullModelThroughDdsIsTheModelAloneAndTable21aTo80ms) {
  const auto t = run_tendon("tendon_full", "full");
  const auto ref = alone(cosim::FullTendonModel{});
  ASSERT_GE(t.rows.size(), ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) {
    EXPECT_EQ(t.rows[k][2], ref[k].theta) << "step " << k;
    EXPECT_EQ(t.rows[k][4], ref[k].psi) << "step " << k;
    EXPECT_EQ(t.rows[k][7], ref[k].psi_dot) << "step " << k;
  }
  // The memo's run continues past a pushing tendon and unwraps pair 3-4: both are events.
  const auto events = read_manifest(last_dir)["events"];
  bool violation = false, wrapping = false;
  for (const auto& e : events) {
    violation |= e["kind"] == "domain_violation";
    wrapping |= e["kind"] == "wrapping";
  }
  EXPECT_TRUE(violation) << events.dump();
  EXPECT_TRUE(wrapping) << events.dump();
  // Table 2-1(a): theta, phi, psi, theta_dot to the last printed digit up to 80 ms.
  for (const auto& row : cosim::tendon_memo::kTable21a) {
    if (row[0] > 80) break;
    const auto k = static_cast<std::size_t>(std::lround(row[0] / 5.0));
    for (int c = 1; c <= 4; ++c)
      EXPECT_NEAR(t.rows[k][static_cast<std::size_t>(c) + 1], row[static_cast<std::size_t>(c)],
                  1.5e-4)
          << "column " << c << " at " << row[0] << " ms";
  }
}

TEST(TendonRun, DomainViolationStopsTheRunWithTheValuesByDefault) {
  const std::string dir = scratch_dir("tendon_stop");
  const auto r = run_cosim({"run", scenario("tendon_step"), "--out", dir, "--quiet", "--set",
                            "plant.on_domain_violation=stop"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("would have to push"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("F3 = -"), std::string::npos) << r.output;
  EXPECT_EQ(read_manifest(dir)["status"], "aborted");
}

TEST(TendonRun, LqrRegulatorHoldsTheFigure41TargetOnTheFullPlant) {
  // Chapter 5 / eq. (6.3) through DDS: from 0.05 rad away the regulator brings the full plant to
  // (theta, phi, psi) = (0.3614, 0.3876, 0) rad, the (30 deg, 45 deg) target of Figure 4-1.
  const std::string dir = scratch_dir("tendon_regulate");
  const auto r = run_cosim({"run", scenario("tendon_regulate"), "--out", dir, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto t = cosim::read_csv_table(dir + "/plant.state.csv");
  const auto& last = t.rows.back();
  EXPECT_NEAR(last[2], 0.3614, 1e-3);   // theta (the figure's 4 digits)
  EXPECT_NEAR(last[3], 0.3876, 1e-3);   // phi
  EXPECT_NEAR(last[4], 0.0, 1e-6);      // psi
  EXPECT_NEAR(last[5], 0.0, 1e-6);      // theta_dot
}

TEST(TendonDesign, GainsCommandPrintsOneJsonObjectWithAStableDesign) {
  const auto r = run_command(bin_dir() + "/tendon_design gains --alpha 30 --beta 45 --psi 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["u_f"].size(), 4u);
  ASSERT_EQ(j["G"].size(), 4u);
  for (const auto& row : j["G"]) EXPECT_EQ(row.size(), 6u);
  ASSERT_EQ(j["eigenvalues"].size(), 6u);
  for (const auto& ev : j["eigenvalues"]) EXPECT_LT(ev[0].get<double>(), 0.0);
  double sum = 0;
  for (const auto& u : j["u_f"]) sum += u.get<double>();
  EXPECT_NEAR(sum, 7.0, 1e-9);  // eq. (5.14), k = 7
}

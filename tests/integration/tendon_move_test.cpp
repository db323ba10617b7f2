// The two-phase controller of AI Memo 617 chapter 6 through DDS: `cosim run
// deploy/scenarios/tendon_move.yaml` moves the full plant from upright to the target and holds
// it within 0.01 rad, in online and table mode, and with the backward-difference velocity
// sensor of section 7.2 (1b). Every check reads the recorded CSVs and the manifest.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;

using namespace cosim::testing;

namespace {

struct Move {
  std::string dir;
  nlohmann::json manifest;
  cosim::CsvTable state;
  cosim::CsvTable command;
};

Move run_move(const std::string& name, const std::string& scenario_name,
              const std::vector<std::string>& sets) {
  Move m;
  m.dir = scratch_dir(name);
  std::vector<std::string> args{"run", scenario(scenario_name), "--out", m.dir, "--quiet"};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = run_cosim(args, 300);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  m.manifest = read_manifest(m.dir);
  m.state = cosim::read_csv_table(m.dir + "/plant.state.csv");
  m.command = cosim::read_csv_table(m.dir + "/controller.command.csv");
  return m;
}

// (theta, phi) of (alpha, beta) (figure 2-4; tendon_setpoint.hpp), independent of the code.
std::pair<double, double> joint(double alpha_deg, double beta_deg) {
  const double a = alpha_deg * std::numbers::pi / 180, b = beta_deg * std::numbers::pi / 180;
  return {std::asin(std::sin(a) * std::sin(b)), std::atan2(std::sin(a) * std::cos(b), std::cos(a))};
}

// The last step outside `radius` of the target, from the CSV (-1: never outside).
long last_outside(const cosim::CsvTable& t, double theta, double phi, double psi, double radius) {
  long last = -1;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    if (std::hypot(r[2] - theta, r[3] - phi, r[4] - psi) > radius) last = static_cast<long>(i);
  }
  return last;
}

const nlohmann::json* event(const Move& m, const std::string& kind) {
  for (const auto& e : m.manifest["events"])
    if (e["kind"] == kind) return &e;
  return nullptr;
}

// Reaches and stays: inside 0.01 rad well before the end, the manifest's settle time is the
// CSV's, the switch to phase 2 happened at the plan's t_f, currents within 0 <= u <= 4.4 A.
void expect_reaches_and_stays(const Move& m, double alpha, double beta, double psi_deg) {
  const auto [theta, phi] = joint(alpha, beta);
  const double psi = psi_deg * std::numbers::pi / 180;
  ASSERT_GT(m.state.rows.size(), 300u);
  const long out = last_outside(m.state, theta, phi, psi, 0.01);
  ASSERT_GE(out, 0) << "never left the target: not a move";
  ASSERT_LT(out + 1, static_cast<long>(m.state.rows.size()) - 100)
      << "not inside 0.01 rad for the last 0.5 s";
  const auto& x = m.manifest["metrics"];
  ASSERT_TRUE(x["settle_time_s"].is_number()) << x.dump();
  EXPECT_DOUBLE_EQ(x["settle_time_s"].get<double>(), m.state.rows[out + 1][1]);
  EXPECT_NEAR(x["target_theta"].get<double>(), theta, 1e-12);
  EXPECT_NEAR(x["target_phi"].get<double>(), phi, 1e-12);
  EXPECT_LT(x["final_error"].get<double>(), 1e-3);
  const auto& last = m.state.rows.back();
  EXPECT_NEAR(x["final_error"].get<double>(),
              std::hypot(last[2] - theta, last[3] - phi, last[4] - psi), 1e-15);
  for (const auto& r : m.command.rows)
    for (int c = 2; c < 6; ++c) {
      EXPECT_GE(r[static_cast<std::size_t>(c)], 0.0);
      EXPECT_LE(r[static_cast<std::size_t>(c)], 4.4);
    }
  // Phase 2 took over once, at the step of the plan's t_f (from the planning event).
  const auto* planning = event(m, "planning");
  const auto* phase = event(m, "phase");
  ASSERT_NE(planning, nullptr) << m.manifest["events"].dump();
  ASSERT_NE(phase, nullptr) << m.manifest["events"].dump();
  const std::string d = (*planning)["detail"];
  const double t_f = std::strtod(d.c_str() + d.find("t_f = ") + 6, nullptr);
  EXPECT_GT(t_f, 0.1);
  EXPECT_EQ((*phase)["step"].get<long>(), std::lround(t_f / 0.005)) << d;
  EXPECT_DOUBLE_EQ(x["switch_time_s"].get<double>(), (*phase)["step"].get<long>() * 0.005);
}

TEST(TendonMove, OnlineModeReachesAndStaysWithin001RadOfTheFigure41Target) {
  const Move m = run_move("tendon_move_online", "tendon_move", {"controller.mode=online"});
  expect_reaches_and_stays(m, 30, 45, 0);
  // Online: the planning time is measured and reported (not asserted: wall clock).
  const std::string d = (*event(m, "planning"))["detail"];
  EXPECT_NE(d.find("online mode"), std::string::npos) << d;
  EXPECT_NE(d.find("planning "), std::string::npos) << d;
}

TEST(TendonMove, OnlineModeReachesAnOffAxisTargetWithTwist) {
  const Move m = run_move(
      "tendon_move_online_b", "tendon_move",
      {"controller.target.alpha=40", "controller.target.beta=120", "controller.target.psi=10"});
  expect_reaches_and_stays(m, 40, 120, 10);
}

TEST(TendonMove, TableModeReachesAndStaysAtARegionCentreAndOffCentre) {
  // The memo's scheme (sections 6.2-6.4): tables built at start for the figure 6-4 partition.
  // (30, 45) deg is the centre of its region: the table's straight-line control is the one of
  // the exact target. (40, 120, 10) deg is 10 deg off its region's centre (30, 135): phase 1
  // ends near the centre and the LQR has to make up the difference.
  const Move a = run_move("tendon_move_table_a", "tendon_move", {"controller.mode=table"});
  expect_reaches_and_stays(a, 30, 45, 0);
  const std::string d = (*event(a, "planning"))["detail"];
  EXPECT_NE(d.find("table: region"), std::string::npos) << d;
  const Move b = run_move("tendon_move_table_b", "tendon_move",
                          {"controller.mode=table", "controller.target.alpha=40",
                           "controller.target.beta=120", "controller.target.psi=10"});
  expect_reaches_and_stays(b, 40, 120, 10);
}

TEST(TendonMove, TableModeUsesTableFilesMadeByTendonDesign) {
  // A finer partition than figure 6-4's, as files: the controller says it loaded them and uses
  // the region of the file's partition.
  const std::string tables = scratch_dir("tendon_move_tables");
  const auto made = run_command(bin_dir() + "/tendon_design table --out " + tables +
                                " --partition '15:1,30:4,45:8'");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const Move m = run_move(
      "tendon_move_table_files", "tendon_move",
      {"controller.mode=table", "controller.table=" + tables + "/trajectory_table.json",
       "controller.gain_table=" + tables + "/gain_table.json", "controller.target.alpha=40",
       "controller.target.beta=120", "controller.target.psi=10"});
  expect_reaches_and_stays(m, 40, 120, 10);
  const std::string d = (*event(m, "planning"))["detail"];
  EXPECT_NE(d.find("tables (15:1,30:4,45:8, 13 regions) loaded"), std::string::npos) << d;
  // A missing file is named with the setting that gave it.
  const std::string dir = scratch_dir("tendon_move_no_table");
  const auto r =
      run_cosim({"run", scenario("tendon_move"), "--out", dir, "--quiet", "--set",
                 "controller.mode=table", "--set", "controller.table=" + tables + "/missing.json"});
  // Refused by the controller's own set-up before anything starts (issue 15).
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --set controller.table: participant 'controller': 'table' "
                          "cannot use the tables"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/manifest.json"));
}

TEST(TendonMove, LiveSwapInPhaseOneHandsOverTheSupervisorStateBitForBit) {
  // controller_b is configured for another target (10, 200, 0) deg; at 0.1 s (cell 20 of the
  // 45-cell open loop) it takes over with the outgoing controller's exported state: it plans
  // for the handed-over target and continues the same cell, so the plant recording is
  // byte-identical to the run without the swap.
  const std::string with = scratch_dir("tendon_move_swap");
  const std::string without = scratch_dir("tendon_move_noswap");
  const auto r = run_cosim({"run", scenario("tendon_move_swap"), "--out", with, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto r0 = run_cosim(
      {"run", scenario("tendon_move_swap"), "--out", without, "--quiet", "--set", "swaps=[]"});
  ASSERT_EQ(r0.exit_code, 0) << r0.output;
  EXPECT_EQ(read_file(with + "/plant.state.csv"), read_file(without + "/plant.state.csv"));
  // Before the swap controller_b computed (in shadow) the commands of its own target.
  const auto a = cosim::read_csv_table(with + "/controller.command.csv");
  const auto b = cosim::read_csv_table(with + "/controller_b.command.csv");
  ASSERT_GT(b.rows.size(), 20u);
  bool differed = false;
  for (std::size_t k = 0; k < 20; ++k)
    for (int c = 2; c < 6; ++c) differed |= a.rows[k][c] != b.rows[k][c];
  EXPECT_TRUE(differed) << "the standby had the same plan: the handover is not what is tested";
  const auto m = read_manifest(with);
  bool imported = false;
  for (const auto& e : m["events"])
    imported |= e["kind"] == "handover" && e["participant"] == "controller_b" && e["step"] == 20;
  EXPECT_TRUE(imported) << m["events"].dump();
  EXPECT_TRUE(m["metrics"]["settle_time_s"].is_number());
}

TEST(TendonMove, BackwardDifferenceSensorVariantReachesAndStays) {
  const Move m = run_move("tendon_move_sensor", "tendon_move_sensor", {});
  expect_reaches_and_stays(m, 30, 45, 0);
  // The controller saw the plant's angles and backward differences of them, not the plant's
  // velocities: bit for bit from the recorded CSVs.
  const auto meas = cosim::read_csv_table(m.dir + "/sensor.measurement.csv");
  ASSERT_EQ(meas.rows.size(), m.state.rows.size());
  const double h = 0.005;
  for (std::size_t k = 0; k < meas.rows.size(); ++k) {
    for (int c = 2; c <= 4; ++c) EXPECT_EQ(meas.rows[k][c], m.state.rows[k][c]) << k;
    for (int c = 5; c <= 7; ++c) {
      const double expected =
          k == 0 ? 0.0 : (m.state.rows[k][c - 3] - m.state.rows[k - 1][c - 3]) / h;
      EXPECT_EQ(meas.rows[k][c], expected) << "step " << k << " column " << c;
    }
  }
  // And they differ from the true velocities while the arm moves.
  EXPECT_NE(meas.rows[30][5], m.state.rows[30][5]);
}

TEST(TendonMove, TargetOutsideTheWorkingSpaceNamesTheSettingAndEq61) {
  // The controller's own set-up refuses it before anything starts (issue 15: cosim run runs
  // every participant's set-up first), with one line naming the setting; nothing is started.
  const std::string dir = scratch_dir("tendon_move_bad");
  const auto r = run_cosim({"run", scenario("tendon_move"), "--out", dir, "--quiet", "--set",
                            "controller.target.alpha=60"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --set controller.target.alpha: participant 'controller': "
                          "'target.alpha' cannot move there"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("outside the arm's working space of eq. (6.1)"), std::string::npos)
      << r.output;
  const std::string dir2 = scratch_dir("tendon_move_bad_mode");
  const auto r2 = run_cosim(
      {"run", scenario("tendon_move"), "--out", dir2, "--quiet", "--set", "controller.mode=tabel"});
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_NE(r2.output.find("error: --set controller.mode: participant 'controller': 'mode'"),
            std::string::npos)
      << r2.output;
  EXPECT_NE(r2.output.find("unknown mode 'tabel' (known: online, table)"), std::string::npos)
      << r2.output;
  EXPECT_FALSE(fs::exists(dir + "/manifest.json"));
}

}  // namespace

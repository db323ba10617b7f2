// Issue 18 through real processes: the tendon arm's planner and regulator as separate
// participants exchanging a TendonPlan on an event port (deploy/scenarios/tendon_move_planner.yaml,
// tendon_targets.yaml). Every check reads the recorded CSVs and the manifest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

std::string run_scenario(const std::string& dir_name, const std::string& scenario_name,
                         const std::vector<std::string>& extra) {
  const std::string dir = scratch_dir(dir_name);
  std::vector<std::string> args = {"run", scenario(scenario_name), "--out", dir, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cosim(args, 300);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(dir)["status"], "completed") << r.output;
  return dir;
}

// (theta, phi) of (alpha, beta) (figure 2-4), independent of the code under test.
std::pair<double, double> joint(double alpha_deg, double beta_deg) {
  const double a = alpha_deg * std::numbers::pi / 180, b = beta_deg * std::numbers::pi / 180;
  return {std::asin(std::sin(a) * std::sin(b)), std::atan2(std::sin(a) * std::cos(b), std::cos(a))};
}

double distance(const std::vector<double>& row, double theta, double phi, double psi) {
  return std::hypot(row[2] - theta, row[3] - phi, row[4] - psi);  // step, t, theta, phi, psi
}

// The first step from which the state stays within `radius` of the target up to `end`
// (exclusive), or -1.
long settle_step(const cosim::CsvTable& state, long begin, long end, double theta, double phi,
                 double psi, double radius) {
  long settled = -1;
  for (long i = begin; i < end; ++i) {
    const bool in = distance(state.rows[static_cast<std::size_t>(i)], theta, phi, psi) <= radius;
    if (!in) settled = -1;
    if (in && settled < 0) settled = i;
  }
  return settled;
}

// tendon_targets.yaml with `extra_participants` inserted before its recorder and `tail`
// appended, written to DIR/scenario_in.yaml (tests of standbys the shipped file does not have).
std::string targets_scenario_with(const std::string& dir, const std::string& extra_participants,
                                  const std::string& tail) {
  std::string text = read_file(scenario("tendon_targets"));
  const auto at = text.find("  recorder:\n");
  EXPECT_NE(at, std::string::npos);
  text.insert(at, extra_participants);
  // Beside the run directory, which run_file() makes afresh.
  const std::string path =
      (fs::path(dir).parent_path() / (fs::path(dir).filename().string() + "_scenario.yaml"))
          .string();
  std::ofstream(path) << text << tail;
  return path;
}

std::string run_file(const std::string& dir_name, const std::string& path,
                     const std::vector<std::string>& extra) {
  const std::string dir = scratch_dir(dir_name);
  std::vector<std::string> args = {"run", path, "--out", dir, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cosim(args, 300);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_manifest(dir)["status"], "completed") << r.output;
  return dir;
}

const char* const kStandbyExecutor = R"(  controller_b:
    service: tendon_plan_executor
    role: controller
    standby: true
    shadow: true
    inputs: {state: plant.state, plan: planner.plan}
)";

}  // namespace

class TendonPlannerVendors : public ::testing::TestWithParam<const char*> {};

// With planning_delay 0 the split changes nothing the plant sees: its recording is
// byte-identical to the single-process two-phase controller's (tendon_move.yaml, online mode),
// on every vendor; the plan crosses once and is recorded once.
TEST_P(TendonPlannerVendors, PlantRecordingIsByteIdenticalToTheSingleProcessMove) {
  static const std::string single =
      run_scenario("planner_single_process", "tendon_move", {"--set", "controller.mode=online"});
  const std::string dds = GetParam();
  const std::string split =
      run_scenario(std::string("planner_split_") + dds, "tendon_move_planner", {"--dds", dds});
  for (const char* f : {"plant.state.csv", "plant.outputs.csv", "controller.command.csv"})
    expect_same_file(single + "/" + f, split + "/" + f);
  const auto plans = cosim::read_csv_table(split + "/planner.plan.csv");
  ASSERT_EQ(plans.rows.size(), 1u);
  EXPECT_EQ(plans.rows[0][0], 0.0);  // sent at step 0
  const int cells = plans.require_column("cells");
  const auto cell_rows = cosim::read_csv_table(split + "/planner.plan.cells.csv");
  EXPECT_EQ(static_cast<double>(cell_rows.rows.size()), plans.rows[0][cells]);
  EXPECT_GT(cell_rows.rows.size(), 30u);  // Figure 4-1's move takes about 45 cells
  // The plan's recording is the same on every vendor too.
  static const std::string reference =
      run_scenario("planner_split_reference", "tendon_move_planner", {"--dds", "cyclone"});
  for (const char* f : {"planner.plan.csv", "planner.plan.cells.csv"})
    expect_same_file(reference + "/" + f, split + "/" + f);
  const auto m = read_manifest(split);
  EXPECT_EQ(events_of_kind(m, "planning").size(), 1u);
  EXPECT_EQ(events_of_kind(m, "plan").size(), 1u);
  ASSERT_TRUE(m["metrics"].contains("settle_time_s")) << m["metrics"].dump();
}

INSTANTIATE_TEST_SUITE_P(Dds, TendonPlannerVendors, ::testing::Values("cyclone", "fast", "mixed"));

// tendon_targets.yaml: three targets at 0, 1.5 and 3 s; the arm is within 0.01 rad of each
// before the next starts, each target and each plan is recorded once, at its step.
TEST(TendonPlanner, ThreeTargetsAreEachReachedBeforeTheNextStarts) {
  const std::string dir = run_scenario("planner_three_targets", "tendon_targets", {});
  const auto state = cosim::read_csv_table(dir + "/plant.state.csv");
  const auto targets = cosim::read_csv_table(dir + "/targets.target.csv");
  const auto plans = cosim::read_csv_table(dir + "/planner.plan.csv");
  ASSERT_EQ(targets.rows.size(), 3u);
  ASSERT_EQ(plans.rows.size(), 3u);
  const long starts[] = {0, 300, 600};
  const double polar[3][2] = {{30, 45}, {20, 135}, {10, 270}};
  const auto manifest = read_manifest(dir);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(targets.rows[static_cast<std::size_t>(i)][0], starts[i]);
    EXPECT_EQ(plans.rows[static_cast<std::size_t>(i)][0], starts[i]);
    const auto [theta, phi] = joint(polar[i][0], polar[i][1]);
    const long end = i < 2 ? starts[i + 1] : static_cast<long>(state.rows.size());
    ASSERT_LE(end, static_cast<long>(state.rows.size()));
    const long settled = settle_step(state, starts[i], end, theta, phi, 0.0, 0.01);
    EXPECT_GE(settled, 0) << "target " << i + 1 << " not held within 0.01 rad before step " << end;
    EXPECT_LT(settled, end - 20) << "target " << i + 1;
    // The manifest's metrics per target say the same (counted from the target's time).
    const auto& metrics = manifest["metrics"];
    ASSERT_TRUE(metrics.contains("targets")) << metrics.dump();
    const auto& t = metrics["targets"][static_cast<std::size_t>(i)];
    EXPECT_EQ(t["target_id"], i + 1);
    EXPECT_NEAR(t["settle_time_s"].get<double>(), (settled - starts[i]) * 0.005, 1e-9) << i;
    EXPECT_EQ(metrics["target_" + std::to_string(i + 1) + "_settle_time_s"], t["settle_time_s"]);
  }
  const auto m = read_manifest(dir);
  EXPECT_EQ(events_of_kind(m, "planning").size(), 3u);
  EXPECT_EQ(events_of_kind(m, "plan").size(), 3u);
  EXPECT_TRUE(events_of_kind(m, "plan_refused").empty());
  // Between values the ports send nothing: the schedule and the planner promise ahead.
  std::vector<std::string> ports;
  for (const auto& e : events_of_kind(m, "event_port")) ports.push_back(e["detail"]);
  std::sort(ports.begin(), ports.end());
  EXPECT_EQ(ports,
            (std::vector<std::string>{"plan: 3 values, 0 promise-only samples in 900 steps",
                                      "target: 3 values, 0 promise-only samples in 900 steps"}));
  // The same bytes in every recorded file on Fast DDS in strict lock step, and in-process.
  for (const auto& other :
       {run_scenario("planner_three_targets_fast", "tendon_targets",
                     {"--dds", "fast", "--window", "1"}),
        run_scenario("planner_three_targets_inproc", "tendon_targets", {"--inproc"})}) {
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".csv") {
        ++files;
        expect_same_file(e.path().string(), other + "/" + e.path().filename().string());
      }
    EXPECT_EQ(files, 6);  // plant x2, targets, plan, plan cells, command
  }
}

// A schedule that cannot be one is refused before anything runs, naming the place.
TEST(TendonPlanner, ABadScheduleIsOneLineNamingTheEntry) {
  const auto r = run_cosim({"validate", scenario("tendon_targets"), "--set",
                            "targets.schedule=[{at: 1s, alpha: 10}, {at: 0.5s, alpha: 20}]"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("entry 1 is not later than entry 0"), std::string::npos) << r.output;
  const auto run =
      run_cosim({"run", scenario("tendon_targets"), "--out", scratch_dir("planner_bad_schedule"),
                 "--set", "targets.schedule=[{at: 0s, alpha: 10, beta: 0, speed: 3}]"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("'speed' is not a key of a scheduled target"), std::string::npos)
      << run.output;
}

// planning_delay: the plan goes out that much later, the executor holds the arm upright
// meanwhile (inside the model's domain), and the settle time grows with the delay.
TEST(TendonPlanner, PlanningDelayHoldsTheArmAndDelaysTheSettle) {
  const auto [theta, phi] = joint(30, 45);
  double previous_settle = -1;
  for (const int delay_ms : {0, 20, 50, 100}) {
    const std::string dir =
        run_scenario("planner_delay_" + std::to_string(delay_ms), "tendon_move_planner",
                     {"--set", "planner.planning_delay=" + std::to_string(delay_ms) + "ms"});
    const auto state = cosim::read_csv_table(dir + "/plant.state.csv");
    const auto plans = cosim::read_csv_table(dir + "/planner.plan.csv");
    ASSERT_EQ(plans.rows.size(), 1u);
    const long start = delay_ms / 5;
    EXPECT_EQ(plans.rows[0][0], start) << delay_ms;
    // The wait is one promise-only sample at step 0 ("nothing before step `start`").
    const auto port = events_of_kind(read_manifest(dir), "event_port");
    ASSERT_EQ(port.size(), 1u);
    EXPECT_EQ(port[0]["detail"],
              std::string("plan: 1 value, ") +
                  (delay_ms ? "1 promise-only sample" : "0 promise-only samples") +
                  " in 400 steps");
    for (long i = 0; i < start; ++i)  // held upright while waiting
      EXPECT_LT(distance(state.rows[static_cast<std::size_t>(i)], 0, 0, 0), 1e-6) << i;
    for (const auto& r : state.rows) {
      EXPECT_LT(std::abs(r[2]), std::numbers::pi / 2);
      EXPECT_LT(std::abs(r[3]), std::numbers::pi / 2);
    }
    const long settled =
        settle_step(state, 0, static_cast<long>(state.rows.size()), theta, phi, 0.0, 0.01);
    ASSERT_GE(settled, 0) << delay_ms;
    const double settle_s = settled * 0.005;
    EXPECT_GT(settle_s, previous_settle) << delay_ms;
    previous_settle = settle_s;
  }
}

// A live swap of the planner (fast -> memo) between two targets, and a failover of a killed
// planner (tendon_targets_swap.yaml): the run completes, every target is still reached, and the
// regulator's commands have a row at every step.
TEST(TendonPlanner, ALiveSwapBetweenTargetsHandsThePlanningToTheStandby) {
  const std::string dir = run_scenario("planner_swap", "tendon_targets_swap", {});
  const auto m = read_manifest(dir);
  const auto swaps = events_of_kind(m, "swap");
  ASSERT_EQ(swaps.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(swaps[0]["step"], 200);
  EXPECT_EQ(cosim::read_csv_table(dir + "/controller.command.csv").rows.size(), 900u);
  // Both instances planned every target; after the swap the standby's plans are the ones used
  // (shadow 0), the outgoing instance's are marked (shadow 1).
  const auto fast = cosim::read_csv_table(dir + "/planner.plan.csv");
  const auto memo = cosim::read_csv_table(dir + "/planner_b.plan.csv");
  ASSERT_EQ(fast.rows.size(), 3u);
  ASSERT_EQ(memo.rows.size(), 3u);
  const int shadow = fast.require_column("shadow");
  EXPECT_EQ(fast.rows[0][static_cast<std::size_t>(shadow)], 0.0);
  EXPECT_EQ(fast.rows[1][static_cast<std::size_t>(shadow)], 1.0);
  EXPECT_EQ(memo.rows[0][static_cast<std::size_t>(shadow)], 1.0);
  EXPECT_EQ(memo.rows[1][static_cast<std::size_t>(shadow)], 0.0);
  const auto state = cosim::read_csv_table(dir + "/plant.state.csv");
  const double polar[3][2] = {{30, 45}, {20, 135}, {10, 270}};
  for (int i = 0; i < 3; ++i) {
    const auto [theta, phi] = joint(polar[i][0], polar[i][1]);
    const long end = i < 2 ? 300L * (i + 1) : 900L;
    EXPECT_GE(settle_step(state, 300L * i, end, theta, phi, 0.0, 0.01), 0) << "target " << i + 1;
  }
}

TEST(TendonPlanner, AKilledPlannerFailsOverAndTheRegulatorHoldsWithoutAGap) {
  const std::string dir = scratch_dir("planner_failover");
  const pid_t pid = start_background(
      bin_dir() + "/cosim",
      {"run", scenario("tendon_targets_swap"), "--out", dir, "--quiet", "--set", "swaps=[]"},
      dir + ".log");
  ASSERT_FALSE(wait_for_run_id(dir).empty()) << read_file(dir + ".log");
  ASSERT_TRUE(wait_for_lines(dir + "/plant.state.csv", 100)) << read_file(dir + ".log");
  const auto k = run_cosim({"kill", dir, "--participant", "planner", "--signal", "KILL"});
  EXPECT_EQ(k.exit_code, 0) << k.output;
  EXPECT_EQ(wait_exit(pid), 0) << read_file(dir + ".log");
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  const auto fo = events_of_kind(m, "failover");
  ASSERT_EQ(fo.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(fo[0]["from"], "planner");
  EXPECT_EQ(fo[0]["to"], "planner_b");
  EXPECT_EQ(cosim::read_csv_table(dir + "/controller.command.csv").rows.size(), 900u);
  // The second and third targets were planned by the promoted standby and reached.
  const auto memo = cosim::read_csv_table(dir + "/planner_b.plan.csv");
  ASSERT_EQ(memo.rows.size(), 3u);
  EXPECT_EQ(memo.rows[2][static_cast<std::size_t>(memo.require_column("shadow"))], 0.0);
  const auto state = cosim::read_csv_table(dir + "/plant.state.csv");
  const auto [theta, phi] = joint(10, 270);
  EXPECT_GE(settle_step(state, 600, 900, theta, phi, 0.0, 0.01), 0);
}

// planner: table, the memo's own scheme as a planner process: the plant sees exactly what the
// single-process controller in table mode gives it (tendon_move.yaml, mode table).
TEST(TendonPlanner, TheTableMethodMakesTheMoveOfTheSingleProcessTableMode) {
  const std::string single =
      run_scenario("planner_table_single", "tendon_move", {"--set", "controller.mode=table"});
  const std::string split = run_scenario("planner_table_split", "tendon_move_planner",
                                         {"--set", "planner.planner=table"});
  for (const char* f : {"plant.state.csv", "plant.outputs.csv", "controller.command.csv"})
    expect_same_file(single + "/" + f, split + "/" + f);
  const auto planning = events_of_kind(read_manifest(split), "planning");
  ASSERT_EQ(planning.size(), 1u);
  const std::string d = planning[0]["detail"];
  EXPECT_NE(d.find("table: region"), std::string::npos) << d;
  EXPECT_NE(d.find("tables (15:1,45:8, 9 regions) built at start"), std::string::npos) << d;
}

// The tables hold moves from upright rest only: in tendon_targets.yaml the first target is
// planned, the two that arrive with the arm at a previous target are refused (naming the
// state), and the executor holds the first target to the end.
TEST(TendonPlanner, TheTableMethodRefusesATargetAwayFromUprightRest) {
  const std::string dir =
      run_scenario("planner_table_targets", "tendon_targets", {"--set", "planner.planner=table"});
  EXPECT_EQ(cosim::read_csv_table(dir + "/planner.plan.csv").rows.size(), 1u);
  const auto m = read_manifest(dir);
  const auto refused = events_of_kind(m, "plan_refused");
  ASSERT_EQ(refused.size(), 2u) << m["events"].dump(1);
  for (const auto& e : refused) {
    const std::string d = e["detail"];
    EXPECT_NE(d.find("the memo's tables hold moves from upright rest only"), std::string::npos)
        << d;
    EXPECT_NE(d.find("the executor keeps its current target"), std::string::npos) << d;
  }
  EXPECT_EQ(refused[0]["step"], 300);
  EXPECT_EQ(cosim::read_csv_table(dir + "/controller.command.csv").rows.size(), 900u);
  const auto state = cosim::read_csv_table(dir + "/plant.state.csv");
  const auto [theta, phi] = joint(30, 45);
  EXPECT_GE(settle_step(state, 0, 900, theta, phi, 0.0, 0.01), 0);
  EXPECT_TRUE(m["metrics"]["target_2_settle_time_s"].is_null()) << m["metrics"].dump();
  EXPECT_FALSE(m["metrics"]["target_1_settle_time_s"].is_null()) << m["metrics"].dump();
}

// A shadowing standby executor gets the same states and plans and computes the same commands
// (the executor is memoryless): a live swap in the middle of the second move, or a failover of
// the killed executor, leaves the plant's recording byte-identical to the run without a standby.
TEST(TendonPlanner, AStandbyExecutorTakesOverMidMoveWithoutChangingABit) {
  const std::string reference = run_scenario("planner_executor_reference", "tendon_targets", {});
  const std::string dir = scratch_dir("planner_executor_swap");
  const std::string file =
      targets_scenario_with(dir, kStandbyExecutor,
                            "swaps:\n  - {at: 1.6s, role: controller, to: controller_b}\n"
                            "faults: {lease: 1s, step_deadline: 10s, policy: failover}\n");
  const std::string swapped = run_file("planner_executor_swap", file, {});
  const auto swaps = events_of_kind(read_manifest(swapped), "swap");
  ASSERT_EQ(swaps.size(), 1u);
  EXPECT_EQ(swaps[0]["step"], 320);  // 0.1 s into the second move's open loop
  for (const char* f : {"plant.state.csv", "plant.outputs.csv"})
    expect_same_file(reference + "/" + f, swapped + "/" + f);
  const auto b = cosim::read_csv_table(swapped + "/controller_b.command.csv");
  ASSERT_EQ(b.rows.size(), 900u);
  const auto shadow = static_cast<std::size_t>(b.require_column("shadow"));
  EXPECT_EQ(b.rows[319][shadow], 1.0);
  EXPECT_EQ(b.rows[320][shadow], 0.0);

  const std::string fo_dir = scratch_dir("planner_executor_failover");
  const pid_t pid = start_background(bin_dir() + "/cosim",
                                     {"run", file, "--out", fo_dir, "--quiet", "--set", "swaps=[]",
                                      "--pace", "1"},  // real time: the kill lands mid-run
                                     fo_dir + ".log");
  ASSERT_FALSE(wait_for_run_id(fo_dir).empty()) << read_file(fo_dir + ".log");
  ASSERT_TRUE(wait_for_lines(fo_dir + "/plant.state.csv", 400)) << read_file(fo_dir + ".log");
  const auto k = run_cosim({"kill", fo_dir, "--participant", "controller", "--signal", "KILL"});
  EXPECT_EQ(k.exit_code, 0) << k.output;
  EXPECT_EQ(wait_exit(pid), 0) << read_file(fo_dir + ".log");
  const auto m = read_manifest(fo_dir);
  EXPECT_EQ(m["status"], "completed");
  const auto fo = events_of_kind(m, "failover");
  ASSERT_EQ(fo.size(), 1u) << m["events"].dump(1);
  EXPECT_EQ(fo[0]["to"], "controller_b");
  for (const char* f : {"plant.state.csv", "plant.outputs.csv"})
    expect_same_file(reference + "/" + f, fo_dir + "/" + f);
}

// A standby planner that is not shadowing (shadow: false) has sent nothing when it is promoted
// while a delayed plan is still queued (target 2 at step 300, its plan due at step 320, the swap
// at step 310). It planned the target itself, re-sends its promise at its first active step, and
// sends the plan when due: the plant's recording is byte-identical to the run without a standby.
TEST(TendonPlanner, ASilentStandbyPromotedWithADelayedPlanQueuedSendsItWhenDue) {
  const std::vector<std::string> delay = {"--set", "planner.planning_delay=100ms"};
  const std::string reference = run_scenario("planner_silent_reference", "tendon_targets", delay);
  const std::string dir = run_scenario(
      "planner_silent_swap", "tendon_targets_swap",
      {"--set", "planner.planning_delay=100ms", "--set", "planner_b.planning_delay=100ms", "--set",
       "planner_b.planner=fast", "--set", "planner_b.shadow=false", "--set",
       "swaps=[{at: 1.55s, role: planner, to: planner_b}]"});
  const auto swaps = events_of_kind(read_manifest(dir), "swap");
  ASSERT_EQ(swaps.size(), 1u);
  EXPECT_EQ(swaps[0]["step"], 310);
  for (const char* f : {"plant.state.csv", "controller.command.csv"})  // what the swap records
    expect_same_file(reference + "/" + f, dir + "/" + f);
  const auto b = cosim::read_csv_table(dir + "/planner_b.plan.csv");
  ASSERT_EQ(b.rows.size(), 2u);  // silent before the swap: plans 2 and 3 only
  EXPECT_EQ(b.rows[0][0], 320.0);
  EXPECT_EQ(b.rows[1][0], 620.0);
  const auto a = cosim::read_csv_table(dir + "/planner.plan.csv");
  ASSERT_FALSE(a.rows.empty());
  EXPECT_EQ(a.rows[0][0], 20.0);
  const auto shadow = static_cast<std::size_t>(a.require_column("shadow"));
  for (std::size_t i = 1; i < a.rows.size(); ++i) EXPECT_EQ(a.rows[i][shadow], 1.0) << i;
}

// run_metrics.hpp: the manifest's metrics come from the provider of the scenario's plant, read
// from the CSVs on disk; a run without a known plant gets an empty object.
#include "cosim/orchestrator/run_metrics.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

class RunMetrics : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("run_metrics_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& file, const std::string& text) {
    std::ofstream(dir_ / file) << text;
  }
  fs::path dir_;
};

constexpr const char* kCmgScenario = R"(name: m
step: 100ms
duration: 300ms
participants:
  plant: {service: cmg_plant, inputs: {command: controller.command}}
  sensor: {service: cmg_sensor, inputs: {state: plant.state}}
  controller: {service: cmg_time_optimal, inputs: {measurement: sensor.measurement}}
  recorder: {service: recorder}
metrics: {settle_radius: 1.0e-5}
)";

constexpr const char* kCmgState =
    "step,t,theta_x,theta_x_dot,theta_y,theta_y_dot,theta_z,theta_z_dot,theta1,theta2,theta3,"
    "theta3_dot\n"
    "0,0,1e-4,0,0,0,0,0,0,0,0,0\n"
    "1,0.1,1e-6,0,0,0,0,0,0.01,0,0,0\n"
    "2,0.2,0,0,0,0,3e-6,0,0.02,0,0,0\n";

}  // namespace

TEST_F(RunMetrics, TheCmgPlantsRecordedStateGivesTheCmgMetrics) {
  write("plant.state.csv", kCmgState);
  const auto m = cosim::run_metrics(cosim::parse_scenario(kCmgScenario, "m.yaml"), dir_,
                                    nlohmann::json::array());
  EXPECT_EQ(m.value("signal", ""), "plant.state");
  EXPECT_DOUBLE_EQ(m.at("final_theta_z").get<double>(), 3e-6);
  EXPECT_DOUBLE_EQ(m.at("settle_time_s").get<double>(), 0.1);  // enter and stay from row 1
  EXPECT_DOUBLE_EQ(m.at("settle_radius").get<double>(), 1e-5);
}

TEST_F(RunMetrics, EveryNumberTheMetricsHoldIsAColumnTheProviderDeclares) {
  // What a sweep checks --plot and --until against before any run (metric_columns).
  write("plant.state.csv", kCmgState);
  const auto sc = cosim::parse_scenario(kCmgScenario, "m.yaml");
  const auto m = cosim::run_metrics(sc, dir_, nlohmann::json::array());
  const auto columns = cosim::metric_columns(sc);
  std::size_t numbers = 0;
  for (const auto& [name, v] : m.items()) {
    if (!v.is_number() && !v.is_boolean() && !v.is_null()) continue;
    if (name == "saturation_events") continue;  // an object when there is a saturation CSV
    ++numbers;
    EXPECT_NE(std::find(columns.begin(), columns.end(), "metrics." + name), columns.end())
        << name << " is not declared in run_metrics.cpp";
  }
  EXPECT_EQ(numbers, columns.size()) << "every declared column is reported";
  EXPECT_TRUE(cosim::is_metric_column(sc, "metrics.peak_abs_u2"));
  EXPECT_FALSE(cosim::is_metric_column(sc, "metrics.peak_abs_u4"));
  EXPECT_FALSE(cosim::is_metric_column(sc, "peak_abs_u2")) << "a results.csv column";
  EXPECT_TRUE(
      cosim::metric_columns(cosim::parse_scenario("name: n\nstep: 1ms\nduration: 1ms\n"
                                                  "participants:\n  r: {service: recorder}\n",
                                                  "n.yaml"))
          .empty());
}

TEST(RunMetricColumns, TheTendonArmsPerTargetColumnsTakeAnyTargetNumber) {
  const auto sc = cosim::parse_scenario(R"(name: t
step: 5ms
duration: 10ms
participants:
  plant: {service: tendon_plant, inputs: {command: controller.command}}
  controller: {service: tendon_lqr, inputs: {state: plant.state}}
  recorder: {service: recorder}
)",
                                        "t.yaml");
  EXPECT_TRUE(cosim::is_metric_column(sc, "metrics.envelope_ratio"));
  EXPECT_TRUE(cosim::is_metric_column(sc, "metrics.target_2_final_error"));
  EXPECT_TRUE(cosim::is_metric_column(sc, "metrics.target_17_settle_time_s"));
  EXPECT_FALSE(cosim::is_metric_column(sc, "metrics.target__final_error"));
  EXPECT_FALSE(cosim::is_metric_column(sc, "metrics.target_x_final_error"));
  EXPECT_FALSE(cosim::is_metric_column(sc, "metrics.final_theta_x")) << "the CMG's";
}

TEST_F(RunMetrics, ABadCsvIsAnErrorInTheMetricsNotAFailedRun) {
  write("plant.state.csv", "step,t,theta_x\n0,0,1e-4\n");  // columns missing
  const auto m = cosim::run_metrics(cosim::parse_scenario(kCmgScenario, "m.yaml"), dir_,
                                    nlohmann::json::array());
  ASSERT_TRUE(m.contains("error"));
  EXPECT_NE(m["error"].get<std::string>().find("theta_y"), std::string::npos) << m.dump();
}

TEST_F(RunMetrics, MaximaAfterTheLastRowAreAnErrorNotZeros) {
  write("plant.state.csv", kCmgState);
  std::string text = kCmgScenario;
  const std::string metrics = "metrics: {settle_radius: 1.0e-5}";
  text.replace(text.find(metrics), metrics.size(), "metrics: {settle_radius: 1.0e-5, after: 100}");
  const auto m =
      cosim::run_metrics(cosim::parse_scenario(text, "m.yaml"), dir_, nlohmann::json::array());
  ASSERT_TRUE(m.contains("error")) << m.dump();
  EXPECT_NE(m["error"].get<std::string>().find("past the last recorded step"), std::string::npos);
  EXPECT_FALSE(m.contains("max_abs_theta_x"));
}

TEST_F(RunMetrics, AHeaderWithoutRowsIsAnEmptyObject) {
  // Aborted at step 0: the recorder wrote the header only.
  write("plant.state.csv", std::string(kCmgState).substr(0, std::string(kCmgState).find('\n') + 1));
  EXPECT_TRUE(cosim::run_metrics(cosim::parse_scenario(kCmgScenario, "m.yaml"), dir_,
                                 nlohmann::json::array())
                  .empty());
}

TEST_F(RunMetrics, NoRecordedPlantStateIsAnEmptyObject) {
  // Aborted before the recorder wrote anything: nothing to measure.
  const auto m = cosim::run_metrics(cosim::parse_scenario(kCmgScenario, "m.yaml"), dir_,
                                    nlohmann::json::array());
  EXPECT_TRUE(m.is_object());
  EXPECT_TRUE(m.empty()) << m.dump();
}

TEST_F(RunMetrics, AnyPlantOfTheCmgStateGetsTheCmgMetricsNotOnlyCmgPlant) {
  // The SDK's linear CMG plant (the FMU plant is the same case): its state is a CmgState.
  std::string text = kCmgScenario;
  const std::string plant = "plant: {service: cmg_plant, inputs: {command: controller.command}}";
  text.replace(text.find(plant), plant.size(),
               "plant: {service: cmg_linear_plant, inputs: {command: controller.command}}");
  const auto sc = cosim::parse_scenario(text, "m.yaml");
  ASSERT_NE(cosim::first_plant_of(sc, cosim::TypeId::cmg_state), nullptr);
  EXPECT_EQ(cosim::first_plant_of(sc, cosim::TypeId::cmg_state)->name, "plant");
  EXPECT_EQ(cosim::first_plant_of(sc, cosim::TypeId::tendon_state), nullptr);
  write("plant.state.csv", kCmgState);
  EXPECT_EQ(cosim::run_metrics(sc, dir_, nlohmann::json::array()).value("signal", ""),
            "plant.state");
}

TEST(RunMetricsProviders, OnePerPlantStateTypeAndEachPrintsOnlyItsOwn) {
  const auto& ps = cosim::run_metrics_providers();
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].state_type, cosim::TypeId::tendon_state);
  EXPECT_EQ(ps[1].state_type, cosim::TypeId::cmg_state);
  // A tendon provider's printer given CMG metrics (and the reverse) prints nothing.
  ::testing::internal::CaptureStdout();
  ps[0].print(nlohmann::json{{"final_theta_x", 0.0}});
  ps[1].print(nlohmann::json{{"final_error", 0.0}, {"target_theta", 0.0}});
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
}

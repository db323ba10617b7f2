// Channel settings as `cosim validate` checks them (ServiceSpec::check_settings): every bad
// impairment is one error naming the key (and the file), before anything runs; good ones parse
// to what the channel services build from.
#include "cosim/core/channel_settings.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cosim/core/step_graph.hpp"

namespace cosim {
namespace {

const char* kScenario = R"(name: ch
step: 5ms
duration: 1s
participants:
  plant:
    service: cmg_plant
    inputs: {command: controller.command}
  sensor:
    service: cmg_sensor
    inputs: {state: plant.state}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: sensor.measurement}
)";

// The error message of validating the scenario with `sets`, or "" when it is valid.
std::string error_of(const std::vector<std::string>& sets) {
  std::vector<Override> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  try {
    StepGraph::build(parse_scenario(kScenario, "ch.yaml", ov));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

ChannelSettings settings_of(const std::vector<std::string>& sets) {
  std::vector<Override> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  const Scenario sc = parse_scenario(kScenario, "ch.yaml", ov);
  return parse_channel_settings(sc.find("sensor")->settings, sc,
                                {{"theta_x", "theta_y", "theta_z"}, {"theta_x"}},
                                ChannelKind::sensor);
}

void expect_error(const std::vector<std::string>& sets, const std::string& part) {
  const std::string e = error_of(sets);
  EXPECT_NE(e.find(part), std::string::npos) << "'" << e << "' should say '" << part << "'";
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(ChannelSettings, ValidImpairmentsParse) {
  EXPECT_EQ(error_of({"sensor.delay=12.5ms",
                      "sensor.jitter={distribution: normal, mean: 1ms, std: 0.5ms}",
                      "sensor.loss.model=bernoulli", "sensor.loss.p=0.2", "sensor.on_loss=hold",
                      "sensor.quantization=1e-6", "sensor.bias={theta_y: 1e-5}",
                      "sensor.saturation=[-0.1, 0.1]"}),
            "");
  const ChannelSettings c = settings_of({"sensor.delay=12.5ms", "sensor.noise_std=1e-6"});
  EXPECT_EQ(c.delay_ns, 12'500'000);
  EXPECT_EQ(sensor_sampling_lag(c, 5'000'000), 2'500'000);
  EXPECT_EQ(c.noise_std[0], 1e-6);  // a scalar noise_std is on the noise fields only
  EXPECT_EQ(c.noise_std[1], 0.0);
  EXPECT_TRUE(settings_of({}).ideal());
}

TEST(ChannelSettings, DelayStepsIsAShorthandThatMayNotContradictDelay) {
  EXPECT_EQ(settings_of({"sensor.delay_steps=3"}).delay_ns, 15'000'000);
  EXPECT_EQ(settings_of({"sensor.delay_steps=0", "sensor.delay=2.5ms"}).delay_ns, 2'500'000);
  expect_error({"sensor.delay_steps=2", "sensor.delay=2.5ms"}, "contradicts delay_steps");
  // null removes a delay as it removes any impairment: a scenario's delay_steps, replaced by a
  // sweep's --grid sensor.delay=... (cosim study limit_cycle does this to cmg_delay.yaml).
  EXPECT_EQ(settings_of({"sensor.delay_steps=2", "sensor.delay_steps=null", "sensor.delay=2.5ms"})
                .delay_ns,
            2'500'000);
  EXPECT_EQ(settings_of({"sensor.delay=null"}).delay_ns, 0);
  EXPECT_EQ(error_of({"sensor.buffer=null", "sensor.delay_steps=3"}), "");
}

TEST(ChannelSettings, APlainNumberOfAJitterIsSecondsWhetherWholeOrNot) {
  // Not parse_duration's bare nanoseconds for 2 and seconds for 2.5.
  const auto whole =
      settings_of({"sensor.jitter={distribution: uniform, min: 0, max: 2}", "sensor.buffer=10s"});
  EXPECT_DOUBLE_EQ(whole.jitter.max, 2.0);
  const auto half =
      settings_of({"sensor.jitter={distribution: uniform, min: 0, max: 2.5}", "sensor.buffer=10s"});
  EXPECT_DOUBLE_EQ(half.jitter.max, 2.5);
  EXPECT_DOUBLE_EQ(
      settings_of({"sensor.jitter={distribution: uniform, min: 1ms, max: 0.004}"}).jitter.max,
      0.004);
  expect_error({"sensor.jitter={distribution: uniform, min: -5ms, max: 2ms}"},
               "'min' must be >= 0");
}

TEST(ChannelSettings, ADelayInStepsTooLongForNanosecondsIsRefusedNotWrapped) {
  // 3689348814742 steps of 5 ms wrapped round to 0.45 ms before.
  expect_error({"sensor.delay_steps=3689348814742"}, "'delay_steps' = 3689348814742 steps");
  expect_error({"sensor.buffer_steps=10000000000000"}, "longer than any run");
}

TEST(ChannelSettings, EachBadImpairmentIsOneErrorNamingTheKey) {
  expect_error({"sensor.delay=-5ms"},
               "'delay' invalid duration '-5ms': a duration cannot be negative");
  expect_error({"sensor.delay_steps=-1"}, "'delay_steps' must be >= 0");
  expect_error({"sensor.delay=6s"}, "longer than the channel's buffer of 5.12 s");
  expect_error({"sensor.jitter={distribution: uniform, min: 1ms}"}, "'max' is missing");
  expect_error({"sensor.jitter={distribution: normal, mean: 1ms}"}, "'std' is missing");
  expect_error({"sensor.jitter={distribution: gamma}"}, "unknown distribution 'gamma'");
  expect_error({"sensor.jitter={mean: 1ms}"}, "needs a distribution");
  expect_error({"sensor.jitter={distribution: uniform, min: 0ms, max: 6s}"},
               "longer than the channel's buffer");
  expect_error({"sensor.loss={model: bernoulli, p: 1.5}"}, "'p' must be a probability in [0, 1]");
  expect_error({"sensor.loss={model: bernoulli}"}, "'p' is missing");
  expect_error({"sensor.loss={model: gilbert_elliott, p_good_to_bad: 0.1}"},
               "'p_bad_to_good' is missing");
  expect_error({"sensor.on_loss=drop"}, "'on_loss' must be 'hold'");
  expect_error({"sensor.quantization=0"}, "'quantization' must be > 0");
  expect_error({"sensor.bias={theta_w: 1}"}, "'bias.theta_w' is not a field");
  expect_error({"sensor.saturation=[1, -1]"}, "lo <= hi");
  // The error points into the scenario (or at the --set that caused it).
  EXPECT_NE(error_of({"sensor.loss={model: bernoulli, p: -0.1}"}).find("sensor"),
            std::string::npos);
}

class EmpiricalFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("cosim_channel_settings_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  std::filesystem::path dir_;
};

TEST_F(EmpiricalFile, ValuesHistogramsAndErrorsNamingTheFileAndLine) {
  const std::string plain = write("plain.txt", "# measured\n0.001\n0.002\n");
  const std::string hist = write("hist.csv", "delay_us,count\n500,3\n1500,1\n");
  const std::string neg = write("neg.txt", "0.001\n-0.002\n");
  auto jitter = [](const std::string& f) {
    return "sensor.jitter={distribution: empirical, file: " + f + "}";
  };
  EXPECT_EQ(settings_of({jitter(plain)}).jitter.values, (std::vector<double>{0.001, 0.002}));
  const ChannelSettings h = settings_of({jitter(hist)});
  EXPECT_EQ(h.jitter.values, (std::vector<double>{0.0005, 0.0015}));
  EXPECT_EQ(h.jitter.weights, (std::vector<double>{3, 1}));
  expect_error({jitter(neg)}, neg + ":2: holds a negative or non-finite delay");
  // One column with a header: what `cosim latency --out` writes.
  const std::string measured =
      write("latency.csv", "# one-way latency = round trip / 2\ndelay_us\n5226.85\n5222.5\n");
  EXPECT_EQ(settings_of({jitter(measured)}).jitter.values,
            (std::vector<double>{0.00522685, 0.0052225}));
  expect_error({jitter((dir_ / "absent.txt").string())}, "absent.txt' cannot be read");
}

}  // namespace
}  // namespace cosim

// The settings of `service: fmu` (cosim/core/fmu_settings.hpp): the parameters' names, the port
// fields' variables, and the checks `cosim validate` runs, each error naming its key.
#include "cosim/core/fmu_settings.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cosim/core/scenario.hpp"
#include "fmu_test_support.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

using cosim::fmu_testing::error_of;
using cosim::fmu_testing::project_fmu;

Settings settings_of(const std::string& yaml) {
  return Settings(YAML::Load(yaml), "test.yaml", "participant 'plant'");
}

TEST(FmuSettings, DottedAndNestedParameterKeysNameOneVariable) {
  const auto p = fmu_parameters(
      settings_of("parameters: {initial_state.theta_x: 1.5e-4, initial_state: {theta_y: 2}, "
                  "model: 1}"));
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], (std::pair<std::string, double>{"initial_state.theta_x", 1.5e-4}));
  EXPECT_EQ(p[1], (std::pair<std::string, double>{"initial_state.theta_y", 2.0}));
  EXPECT_EQ(p[2], (std::pair<std::string, double>{"model", 1.0}));
}

TEST(FmuSettings, NonNumericParameterIsRefused) {
  const std::string e = error_of([] { fmu_parameters(settings_of("parameters: {model: abc}")); });
  EXPECT_NE(e.find("participant 'plant': 'model' must be a number, got 'abc'"), std::string::npos)
      << e;
}

TEST(FmuSettings, PortFieldsDefaultToTheirNames) {
  const auto s = settings_of("variables: {command: {u2: gimbal_rate_2}}");
  EXPECT_EQ(fmu_port_variables(s, "command", {"u1", "u2", "u3"}),
            (std::vector<std::string>{"u1", "gimbal_rate_2", "u3"}));
  const std::string e = error_of([&] { fmu_port_variables(s, "command", {"u1", "u3"}); });
  EXPECT_NE(e.find("'u2' is not a field of port 'command'"), std::string::npos) << e;
}

TEST(FmuSettings, CheckAcceptsTheProjectFmuAndRefusesWhatItLacks) {
  Scenario sc;
  sc.origin = "<test>";
  const std::string base = "service: fmu\nfmu: " + project_fmu() + "\n";
  EXPECT_NO_THROW(check_fmu_settings(
      settings_of(base + "outputs: {state: CmgState}\ninputs: {command: c.command}\n"
                         "parameters: {initial_state.theta_x: 1.0e-4}\n"),
      sc));
  const std::string missing_var = error_of([&] {
    check_fmu_settings(settings_of(base + "outputs: {state: CmgMeasurement}\n"
                                          "variables: {state: {theta1: gimbal_1}}\n"),
                       sc);
  });
  EXPECT_NE(missing_var.find("'theta1' fmu file " + project_fmu() + " has no variable 'gimbal_1'"),
            std::string::npos)
      << missing_var;
  const std::string bad_param = error_of([&] {
    check_fmu_settings(settings_of(base + "outputs: {state: CmgState}\nparameters: {mass: 3}\n"),
                       sc);
  });
  EXPECT_NE(bad_param.find("'parameters' fmu file " + project_fmu() + " has no variable 'mass'"),
            std::string::npos)
      << bad_param;
  const std::string no_file = error_of([&] {
    check_fmu_settings(settings_of("service: fmu\nfmu: /nonexistent/p.fmu\noutputs: {x: CmgState}"),
                       sc);
  });
  EXPECT_NE(no_file.find("'fmu' file /nonexistent/p.fmu does not exist"), std::string::npos)
      << no_file;
}

}  // namespace
}  // namespace cosim

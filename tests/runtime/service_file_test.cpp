// A service's catalog entry in its own folder (cosim/core/service_file.hpp): what a file says
// becomes the ServiceSpec every process reads, and a file that says something wrong is refused
// with one line naming FILE:LINE:COL and the key.
#include "cosim/core/service_file.hpp"

#include <gtest/gtest.h>

#include "cosim/core/scenario.hpp"

namespace cosim {
namespace {

TEST(ServiceFile, GivesTheSpecItDescribes) {
  const ServiceSpec s = parse_service_file(
      "name: my_plant\n"
      "description: a plant\n"
      "inputs:\n"
      "  command: {type: CmgCommand, feedthrough: false}\n"
      "  torque: {type: CmgDisturbance, required: false}\n"
      "  measurement: CmgMeasurement\n"
      "outputs: {state: CmgState}\n"
      "settings: {gain: {kind: number, help: a gain}}\n"
      "has_update: true\n",
      "my_plant.service.yaml");
  EXPECT_EQ(s.name, "my_plant");
  EXPECT_EQ(s.executable, "my_plant");
  EXPECT_TRUE(s.has_update);
  ASSERT_EQ(s.inputs.size(), 3u);
  EXPECT_EQ(s.inputs[0].type, TypeId::cmg_command);
  EXPECT_FALSE(s.inputs[1].required);
  EXPECT_TRUE(s.inputs[2].required);
  const Settings none;
  EXPECT_FALSE(s.feedthrough(none, "command"));
  EXPECT_TRUE(s.feedthrough(none, "torque"));
  EXPECT_TRUE(s.feedthrough(none, "measurement"));
  ASSERT_EQ(s.outputs.size(), 1u);
  EXPECT_EQ(s.outputs[0].type, TypeId::cmg_state);
  ASSERT_EQ(s.settings.size(), 1u);
  EXPECT_EQ(s.settings[0].kind, SettingKind::number);
}

std::string refusal(const std::string& text) {
  try {
    parse_service_file(text, "x.service.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ServiceFile, RefusesWhatItCannotUseNamingThePlace) {
  EXPECT_EQ(refusal("description: no name\n"),
            "x.service.yaml:1:1: service file: 'name' missing: the service's name (what "
            "scenarios say)");
  EXPECT_EQ(refusal("name: a\noutputs: {state: WarpState}\n"),
            "x.service.yaml:2:18: service file: 'state' unknown data type 'WarpState'");
  EXPECT_EQ(refusal("name: a\nport: 1\n"),
            "x.service.yaml:2:7: service file: 'port' is not a key of a service file (known: "
            "name, executable, description, inputs, outputs, settings, has_update)");
  EXPECT_EQ(refusal("name: a\nsettings: {k: {kind: real}}\n"),
            "x.service.yaml:2:22: service file: 'kind' unknown kind 'real' (known: "
            "number, integer, boolean, string, duration, mapping, list)");
  EXPECT_EQ(refusal("name: [a\n").substr(0, 16), "x.service.yaml:2");
}

}  // namespace
}  // namespace cosim

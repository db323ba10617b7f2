// The `python` service's catalog entry: ports from `outputs:` and the `inputs:` wiring (typed
// by the wired output), feedthrough from `feedthrough:`, and the script resolved against the
// scenario file's directory.
#include "cosim/core/python_service_spec.hpp"

#include <gtest/gtest.h>

#include "cosim/core/step_graph.hpp"

namespace cosim {
namespace {

const std::string kScript =
    COSIM_DEFAULT_SOURCE_DIR "/controller_services/cmg_time_optimal/python/cmg_time_optimal.py";

std::string loop_text(const std::string& b_feedthrough) {
  return "name: pyloop\nstep: 5ms\nduration: 1s\nparticipants:\n"
         "  a: {service: python, script: " +
         kScript +
         ", inputs: {x: b.y}, outputs: {y: CmgCommand}}\n"
         "  b: {service: python, script: " +
         kScript + ", inputs: {x: a.y}, outputs: {y: CmgCommand}" + b_feedthrough + "}\n";
}

std::string controller_text(const std::string& controller_extra) {
  return "name: py\nstep: 5ms\nduration: 1s\nparticipants:\n"
         "  plant: {service: cmg_plant, inputs: {command: controller.command}}\n"
         "  sensor: {service: cmg_sensor, inputs: {state: plant.state}}\n"
         "  controller: {service: python, script: " +
         kScript + ", inputs: {measurement: sensor.measurement}" + controller_extra + "}\n";
}

std::string build_error(const std::string& text) {
  try {
    StepGraph::build(parse_scenario(text, "g.yaml"));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(PythonServiceSpec, InputsAreTheWiringTypedByTheWiredOutput) {
  const Scenario sc = parse_scenario(controller_text(", outputs: {command: CmgCommand}"), "g.yaml");
  const StepGraph g = StepGraph::build(sc);
  EXPECT_EQ(g.order(), (std::vector<std::string>{"plant", "sensor", "controller"}));
  const ServiceSpec& svc = *find_service("python");
  const auto in = inputs_of(svc, *sc.find("controller"), sc);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].name, "measurement");
  EXPECT_EQ(in[0].type, TypeId::cmg_measurement);
  for (const auto& e : g.edges())
    if (e.consumer == "controller") {
      EXPECT_TRUE(e.feedthrough);
    }
}

TEST(PythonServiceSpec, AnOutputOfTheWrongTypeIsRefusedAtTheConsumer) {
  EXPECT_NE(build_error(controller_text(", outputs: {command: CmgState}"))
                .find("input 'command' expects CmgCommand but controller.command is CmgState"),
            std::string::npos);
}

TEST(PythonServiceSpec, AnInputReadingNoOutputIsNamed) {
  const std::string text = controller_text(", outputs: {command: CmgCommand}");
  const std::string e =
      build_error(text.substr(0, text.find("sensor.measurement")) + "sensor.nope" +
                  text.substr(text.find("sensor.measurement") + 18));
  EXPECT_NE(e.find("input 'measurement' reads 'sensor.nope', which is no participant's output"),
            std::string::npos)
      << e;
}

TEST(PythonServiceSpec, FeedthroughFalseBreaksAnAlgebraicLoop) {
  EXPECT_NE(build_error(loop_text("")).find("algebraic loop: "), std::string::npos);
  EXPECT_EQ(build_error(loop_text(", feedthrough: false")), "");
  EXPECT_EQ(build_error(loop_text(", feedthrough: []")), "");
  EXPECT_NE(build_error(loop_text(", feedthrough: [x]")).find("algebraic loop: "),
            std::string::npos);
}

TEST(PythonServiceSpec, ARelativeScriptIsRelativeToTheScenarioFile) {
  const Scenario sc = parse_scenario(controller_text(""), "/some/where/g.yaml");
  Settings s(YAML::Load("{script: ../laws/law.py}"), "g.yaml", "participant 'controller'");
  EXPECT_EQ(python_script_path(s, sc), "/some/laws/law.py");
  Settings abs(YAML::Load("{script: /abs/law.py}"), "g.yaml", "participant 'controller'");
  EXPECT_EQ(python_script_path(abs, sc), "/abs/law.py");
}

}  // namespace
}  // namespace cosim

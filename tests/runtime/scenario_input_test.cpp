// Scenario input that `cosim run` could not carry or that yaml-cpp would read silently wrong
// (issue 17, defects 6 and 7): each is refused by parse_scenario with file:line:col.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "cosim/core/run_id.hpp"
#include "cosim/core/scenario.hpp"
#include "wire_fields.hpp"

using cosim::Override;
using cosim::parse_scenario;
using cosim::ScenarioError;

// The limits are the wire's: read its bounds from the transport's field lists (which the
// backends static_assert against the generated types), not from second literals.
#define COSIM_STRING_BOUND(field, kind, b) \
  if (std::string_view(#field) == wanted) bound = b;
constexpr std::size_t roster_entry_bound(std::string_view wanted) {
  std::size_t bound = 0;
  COSIM_WIRE_ROSTER_ENTRY_FIELDS(COSIM_STRING_BOUND)
  return bound;
}
constexpr std::size_t run_config_bound(std::string_view wanted) {
  std::size_t bound = 0;
  COSIM_WIRE_RUN_CONFIG_FIELDS(COSIM_STRING_BOUND)
  return bound;
}
#undef COSIM_STRING_BOUND
static_assert(cosim::kMaxParticipants == cosim::wire_fields::kRosterEntriesBound);
static_assert(cosim::kMaxNameLength <= roster_entry_bound("name"));
static_assert(cosim::kMaxNameLength <= roster_entry_bound("role"));
static_assert(cosim::kMaxScenarioNameLength <= run_config_bound("scenario_name"));

namespace {

const char* kBody = R"(step: 5ms
duration: 1s
participants:
  plant:
    service: cmg_plant
    inputs: {command: controller.command}
  controller:
    service: cmg_time_optimal
    inputs: {measurement: plant.state}
)";

std::string error_of(const std::string& text, const std::vector<Override>& ov = {}) {
  try {
    parse_scenario(text, "s.yaml", ov);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string named(const std::string& name) { return "name: " + name + "\n" + kBody; }

// `count` disturbances (no inputs), one per line from line 5 on.
std::string with_participants(std::size_t count) {
  std::string text = "name: many\nstep: 5ms\nduration: 1s\nparticipants:\n";
  for (std::size_t i = 0; i < count; ++i)
    text += "  d" + std::to_string(i) + ": {service: cmg_disturbance, preset: step25}\n";
  return text;
}

}  // namespace

TEST(ScenarioInput, GeneratedRunIdOfTheLongestNameFitsTheIdlBound) {
  // make_run_id: NAME + "_" + pid + "_" + 8 hex digits; Linux pids stay below 2^22.
  const std::string longest_id = std::string(cosim::kMaxScenarioNameLength, 'n') + "_" +
                                 std::to_string((1 << 22) - 1) + "_" + "ffffffff";
  EXPECT_LE(longest_id.size(), cosim::kRunIdBound);
  EXPECT_EQ(cosim::run_id_problem(longest_id), std::nullopt);  // what run_session checks
  EXPECT_EQ(parse_scenario(named(std::string(47, 'n')), "s.yaml").name, std::string(47, 'n'));
}

TEST(ScenarioInput, NameTooLongForTheRunIdIsRefused) {
  const std::string e = error_of(named(std::string(50, 'n')));
  EXPECT_EQ(e.rfind("s.yaml:1:7: scenario name '", 0), 0u) << e;
  EXPECT_NE(e.find("has 50 characters: a scenario name is 1-47 letters, digits or '_'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("64 characters"), std::string::npos) << e;
}

TEST(ScenarioInput, NameMustBePlainAndTheOffendingCharacterIsNamed) {
  EXPECT_NE(error_of(named("'*'")).find("s.yaml:1:7: scenario name '*' contains '*'"),
            std::string::npos)
      << error_of(named("'*'"));
  EXPECT_NE(error_of(named("cmg-step")).find("contains '-'"), std::string::npos);
  EXPECT_NE(error_of(named("caf\xC3\xA9")).find("contains a non-ASCII character"),
            std::string::npos);
  // From the command line the place is the --set.
  const std::string e = error_of(named("ok"), {{"name", "run*"}});
  EXPECT_EQ(e.rfind("--set name: scenario name 'run*' contains '*'", 0), 0u) << e;
}

TEST(ScenarioInput, NonScalarNameOrDescriptionIsRefusedWithItsPlace) {
  // The issue's reproduction: --set name=[a] used to be "yaml-cpp: ... bad conversion", exit 1.
  EXPECT_EQ(error_of(named("ok"), {{"name", "[a]"}}),
            "--set name: name: must be a plain name such as cmg_step");
  EXPECT_EQ(error_of(named("{a: 1}")), "s.yaml:1:7: name: must be a plain name such as cmg_step");
  EXPECT_EQ(error_of(named("ok") + "description: [a, b]\n"),
            "s.yaml:11:14: description: must be text (a scalar)");
  EXPECT_EQ(parse_scenario(named("ok") + "description: a b c\n", "s.yaml").description, "a b c");
}

TEST(ScenarioInput, RoleLongerThanTheIdlBoundOrNotPlainIsRefused) {
  std::string text = named("ok");
  const std::string at = "    service: cmg_time_optimal\n";
  EXPECT_NO_THROW(
      parse_scenario(std::string(text).insert(text.find(at) + at.size(),
                                              "    role: " + std::string(63, 'r') + "\n"),
                     "s.yaml"));
  const std::string e = error_of(std::string(text).insert(
      text.find(at) + at.size(), "    role: " + std::string(64, 'r') + "\n"));
  EXPECT_EQ(e.rfind("s.yaml:10:11: participant 'controller': role 'rrr", 0), 0u) << e;
  EXPECT_NE(e.find("has 64 characters: a role is 1-63 letters, digits or '_'"), std::string::npos)
      << e;
  EXPECT_NE(error_of(text, {{"controller.role", "ctl*"}})
                .find("--set controller.role: participant 'controller': role 'ctl*' contains '*'"),
            std::string::npos);
}

TEST(ScenarioInput, AtMostTheRostersParticipantsAreTaken) {
  EXPECT_EQ(parse_scenario(with_participants(256), "s.yaml").participants.size(), 256u);
  const std::string e = error_of(with_participants(257));
  // Participant 257 (d256) is on line 4 + 257.
  EXPECT_EQ(e,
            "s.yaml:261:3: participant 'd256' is number 257 of 257: a run has at most 256 "
            "participants (the roster's bound)");
}

TEST(ScenarioInput, Utf16IsRefusedAsNotUtf8) {
  const std::string utf8 = named("ok");
  std::string with_bom = "\xFF\xFE", without_bom;
  for (char c : utf8) {
    with_bom += std::string{c, '\0'};
    without_bom += std::string{c, '\0'};
  }
  EXPECT_EQ(error_of(with_bom).rfind("s.yaml:1:1: not UTF-8: the file starts with a UTF-16 byte "
                                     "order mark",
                                     0),
            0u)
      << error_of(with_bom);
  EXPECT_EQ(error_of(without_bom), "s.yaml:1:2: not UTF-8: a NUL byte (a UTF-16 or binary file?)");
  // Latin-1 text: the first byte that is no UTF-8 is placed (line 11, after "description: caf").
  EXPECT_EQ(error_of(utf8 + "description: caf\xE9\n"),
            "s.yaml:11:17: not UTF-8: byte 0xE9 does not start a valid UTF-8 character");
  EXPECT_NE(error_of(utf8 + "description: \xED\xA0\x80\n").find("not UTF-8: byte 0xED"),
            std::string::npos);                       // a UTF-16 surrogate encoded as UTF-8
  EXPECT_EQ(error_of(utf8 + "description: caf\xC3"),  // cut off inside a character
            "s.yaml:11:17: not UTF-8: byte 0xC3 does not start a valid UTF-8 character");
  // UTF-8, with or without its byte order mark, is taken.
  EXPECT_EQ(
      parse_scenario("\xEF\xBB\xBF" + utf8 + "description: caf\xC3\xA9 \xE2\x9C\x93\n", "s.yaml")
          .description,
      "caf\xC3\xA9 \xE2\x9C\x93");
}

TEST(ScenarioInput, DuplicateKeysAreRefusedNamingBothLines) {
  EXPECT_EQ(
      error_of(named("ok") + "step: 1ms\n"),
      "s.yaml:11:1: duplicate key 'step' (first at line 2): YAML would keep only one of them");
  // In a participant, and a participant defined twice.
  std::string text = named("ok");
  text.insert(text.find("    inputs: {command"), "    service: cmg_sensor\n");
  EXPECT_EQ(error_of(text),
            "s.yaml:7:5: duplicate key 'service' (first at line 6): YAML would keep only one of "
            "them");
  EXPECT_EQ(error_of(named("ok") + "  plant: {service: cmg_plant}\n"),
            "s.yaml:11:3: duplicate key 'plant' (first at line 5): YAML would keep only one of "
            "them");
  // In a flow mapping, and in a --set value (no line there).
  EXPECT_NE(
      error_of(named("ok") + "metrics: {k: 1, k: 2}\n").find("s.yaml:11:17: duplicate key 'k'"),
      std::string::npos);
  EXPECT_EQ(error_of(named("ok"), {{"plant.initial_state", "{theta_x: 1, theta_x: 2}"}}),
            "--set plant.initial_state: duplicate key 'theta_x': YAML would keep only one of them");
}

TEST(ScenarioInput, MappingKeysMustBeNames) {
  EXPECT_EQ(error_of(named("ok") + "[a, b]: 1\n"),
            "s.yaml:11:1: a mapping key must be a name, not a list");
  EXPECT_EQ(error_of(named("ok") + "? {a: 1}\n: 2\n"),
            "s.yaml:11:3: a mapping key must be a name, not a mapping");
  std::string text = named("ok");
  text.insert(text.find("  controller:"), "  ~: {service: cmg_plant}\n");
  EXPECT_EQ(error_of(text), "s.yaml:8:3: a mapping key must be a name, not null");
  EXPECT_EQ(error_of(named("ok"), {{"plant.initial_state", "{[x]: 1}"}}),
            "--set plant.initial_state: a mapping key must be a name, not a list");
}

TEST(ScenarioInput, ASecondDocumentIsRefusedAtItsStart) {
  const std::string e = error_of(named("ok") + "---\nname: other\n");
  EXPECT_EQ(e.rfind("s.yaml:11:1: a second YAML document", 0), 0u) << e;
  EXPECT_NE(error_of(named("ok") + "...\n---\n").find("s.yaml:12:1: a second YAML document"),
            std::string::npos);
  // One document with its markers is fine.
  EXPECT_EQ(parse_scenario("---\n" + named("ok") + "...\n", "s.yaml").name, "ok");
}

TEST(ScenarioInput, MetricsKeysAndValuesAreCheckedBeforeTheRun) {
  EXPECT_EQ(error_of(named("ok") + "metrics: {settle: 1e-5}\n"),
            "s.yaml:11:19: metrics: 'settle' is not a metrics setting (known: settle_radius, "
            "after, k, diverge_bound)");
  EXPECT_EQ(error_of(named("ok") + "metrics: {settle_radius: -1}\n"),
            "s.yaml:11:26: metrics: 'settle_radius' must be > 0 (rad), got -1");
  EXPECT_EQ(error_of(named("ok") + "metrics: {diverge_bound: 0.5}\n"), "");
  EXPECT_EQ(error_of(named("ok") + "metrics: {after: soon}\n"),
            "s.yaml:11:18: metrics: 'after' must be a number, got 'soon'");
  EXPECT_EQ(error_of(named("ok") + "metrics: [1]\n"),
            "s.yaml:11:10: metrics: expected a mapping such as {settle_radius: 1e-5}");
  EXPECT_DOUBLE_EQ(parse_scenario(named("ok") + "metrics: {settle_radius: 2e-5}\n", "s.yaml")
                       .metrics.get_double("settle_radius", 0),
                   2e-5);
}

TEST(ScenarioInput, FaultsMustBeAMapping) {
  // A list used to be ignored silently, leaving every fault setting at its default.
  EXPECT_EQ(error_of(named("ok") + "faults: [1s]\n"),
            "s.yaml:11:9: faults: expected a mapping such as {lease: 1s, policy: failover}");
  EXPECT_EQ(error_of(named("ok"), {{"faults", "2s"}}),
            "--set faults: faults: expected a mapping such as {lease: 1s, policy: failover}");
}

TEST(ScenarioInput, ASettingThatIsNoNumberSaysWhatItIsAndAnOverflowIsNamed) {
  // metrics goes through Settings::get_double, as every participant setting does.
  EXPECT_EQ(error_of(named("ok") + "metrics: {after: [1]}\n"),
            "s.yaml:11:18: metrics: 'after' must be a number, got a list");
  EXPECT_EQ(error_of(named("ok") + "metrics: {after: {a: 1}}\n"),
            "s.yaml:11:18: metrics: 'after' must be a number, got a mapping");
  EXPECT_EQ(error_of(named("ok") + "metrics: {after: 1e400}\n"),
            "s.yaml:11:18: metrics: 'after' is out of the range of a double (about 1.8e308), got "
            "'1e400'");
  EXPECT_EQ(error_of(named("ok") + "metrics: {after: .inf}\n"),
            "s.yaml:11:18: metrics: 'after' must be a finite number, got '.inf'");
}

TEST(ScenarioInput, AnEmptySetValueIsRefusedNotTakenForTheDefault) {
  // `--set sensor.delay=$DELAY` with DELAY unset would otherwise run with the default delay.
  EXPECT_EQ(error_of(named("ok"), {{"controller.alpha", ""}}),
            "--set controller.alpha: no value after '=' (e.g. --set controller.alpha=VALUE)");
  EXPECT_EQ(error_of(named("ok"), {{"duration", "  "}}),
            "--set duration: no value after '=' (e.g. --set duration=VALUE)");
  EXPECT_EQ(error_of(named("ok"), {{"controller.alpha", "null"}}), "") << "an explicit null";
}

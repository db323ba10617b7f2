// recording.mcap of real runs (real processes, real DDS), read by an independent reader:
// Foxglove's reference TypeScript MCAP reader and OMG IDL/CDR decoder, installed from the npm
// registry into this build directory (cached there: installed once per build dir), decode
// every message with the schema embedded in the file (mcap_reader.mjs); the values must equal
// the CSV recording of the same run (`recorder.format: both`) to the bit. Without the registry
// the install fails and so does every test here (they cannot pass without the reader).
//
// Also: one scenario and seed give the same file bytes on Cyclone DDS and on Fast DDS (the
// file holds no wall-clock, host, pid or vendor value: nothing is excluded from the
// comparison), an aborted run leaves a finished file of every step it completed, and a bad
// `recorder.format` is refused by `cosim validate` and `cosim run` in one line naming the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cosim/core/csv_signal_file.hpp"
#include "run_helpers.hpp"

namespace cosim::testing {
namespace {

namespace fs = std::filesystem;

// Pinned, so that the reader is the same on every machine.
const char* const kPackages =
    "@mcap/core@2.2.2 @foxglove/omgidl-parser@1.1.0 @foxglove/omgidl-serialization@1.0.3 "
    "fzstd@0.1.1";

std::vector<std::string>& created() {
  static std::vector<std::string> dirs;
  return dirs;
}

std::string run_dir(const std::string& name) {
  const std::string d = scratch_dir("mcap_" + name);
  created().push_back(d);
  return d;
}

// The npm packages, installed under <build>/npm/mcap_reader once (a marker file names the
// versions). Into a private directory first, renamed when complete, with npm's cache inside it
// so that nothing outside the build directory changes. Empty string + failure on error.
std::string reader_modules() {
  static std::string dir;
  static std::string error;
  if (!dir.empty() || !error.empty()) {
    if (!error.empty()) ADD_FAILURE() << error;
    return dir;
  }
  const fs::path base = fs::path(bin_dir()).parent_path() / "npm" / "mcap_reader";
  const fs::path marker = base / "installed.txt";
  if (fs::exists(marker) && read_file(marker.string()) == kPackages) return dir = base.string();
  fs::create_directories(base.parent_path());
  const fs::path tmp = base.string() + ".tmp." + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const auto r = run_command(
      "npm install --prefix '" + tmp.string() + "' --cache '" + (tmp / ".npm-cache").string() +
          "' --no-audit --no-fund --no-update-notifier --loglevel=error " + kPackages,
      300);
  if (r.exit_code != 0) {
    fs::remove_all(tmp);
    error = "npm install of the reference MCAP reader failed (exit " + std::to_string(r.exit_code) +
            "; is the npm registry reachable?); the recording cannot be checked without it:\n" +
            r.output;
    ADD_FAILURE() << error;
    return "";
  }
  fs::remove_all(tmp / ".npm-cache");
  std::ofstream(tmp / "installed.txt") << kPackages;
  std::error_code ec;
  fs::remove_all(base, ec);
  fs::rename(tmp, base, ec);
  if (ec) {  // another test process installed it meanwhile
    fs::remove_all(tmp);
    if (!fs::exists(marker) || read_file(marker.string()) != kPackages) {
      error = "cannot move the npm install into " + base.string() + ": " + ec.message();
      ADD_FAILURE() << error;
      return "";
    }
  }
  return dir = base.string();
}

// The reader's view of DIR/recording.mcap (mcap_reader.mjs), or null after a failure.
nlohmann::json read_with_reference_reader(const std::string& dir) {
  const std::string modules = reader_modules();
  if (modules.empty()) return nullptr;
  const std::string out = dir + "/reader.json";
  const auto r =
      run_command("node '" + source_dir() + "/plant_services/recorder/tests/mcap_reader.mjs' '" +
                      modules + "' '" + dir + "/recording.mcap' '" + out + "'",
                  120);
  if (r.exit_code != 0) {
    ADD_FAILURE() << "the reference reader refused " << dir << "/recording.mcap:\n" << r.output;
    return nullptr;
  }
  return nlohmann::json::parse(read_file(out));
}

std::string hex_bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(b));
  return s;
}

// Every channel of the file against SOURCE.PORT.csv of the same run: the same rows (part 0 of
// each step's sample), the same field names in the same order, every value the same float64.
// Returns the number of messages checked.
std::size_t expect_matches_csv(const nlohmann::json& rd, const std::string& dir,
                               std::int64_t step_ns) {
  std::size_t messages = 0;
  std::set<std::string> csvs;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string stem = e.path().stem().string();
    // A plan's currents: SOURCE.PORT.cells.csv, compared with the message's sequence below.
    const bool cells = stem.size() > 6 && stem.compare(stem.size() - 6, 6, ".cells") == 0;
    if (e.path().extension() == ".csv" && !cells) csvs.insert(stem);
  }
  std::set<std::string> topics;
  for (const auto& [topic, ch] : rd["channels"].items()) {
    SCOPED_TRACE(topic);
    topics.insert(topic);
    EXPECT_EQ(ch["message_encoding"], "cdr");
    const CsvTable csv = read_csv_table(dir + "/" + topic + ".csv");
    const bool per_instance = ch["metadata"]["per_instance"] == "true";
    const std::size_t nfields = csv.header.size() - 2 - (per_instance ? 1 : 0);
    const std::string source = topic.substr(0, topic.find('.'));
    std::size_t row = 0;
    std::uint32_t sequence = 0;
    for (const auto& m : ch["messages"]) {
      ++messages;
      const auto& h = m["hdr"];
      const std::int64_t step = std::stoll(h["step"].get<std::string>());
      const std::uint64_t log_time = std::stoull(m["log_time"].get<std::string>());
      EXPECT_EQ(log_time, static_cast<std::uint64_t>(step * step_ns)) << "step " << step;
      EXPECT_EQ(m["publish_time"], m["log_time"]);
      EXPECT_EQ(m["sequence"], sequence++);
      EXPECT_EQ(h["source"], source);
      if (h["part"] != 0) continue;  // sub-step parts: the CSV has the step's part 0
      if (row >= csv.rows.size()) {
        ADD_FAILURE() << "more step samples than CSV rows (" << csv.rows.size() << ")";
        break;
      }
      const auto& r = csv.rows[row++];
      EXPECT_EQ(static_cast<std::int64_t>(r[0]), step);
      auto fields = m["fields"];
      // An event type with a sequence (TendonPlan.currents): the CSV row has the fields before
      // it, SOURCE.PORT.cells.csv the sequence in long form (plan_id, cell, I1..I4).
      if (!fields.empty() && fields.back()[1].is_array()) {
        const auto currents = fields.back()[1];
        fields.erase(fields.size() - 1);
        const CsvTable cells = read_csv_table(dir + "/" + topic + ".cells.csv");
        std::size_t i = 0, csv_cells = 0;
        for (const auto& c : cells.rows) {
          if (static_cast<std::int64_t>(c[0]) != step) continue;
          ++csv_cells;
          for (std::size_t k = 4; k < 8 && i < currents.size(); ++k)
            EXPECT_EQ(currents[i++], hex_bits(c[k])) << "step " << step;
        }
        EXPECT_EQ(4 * csv_cells, currents.size()) << "step " << step << ": cells differ";
      }
      if (fields.size() != nfields) {
        ADD_FAILURE() << "step " << step << ": " << fields.size() << " fields, the CSV has "
                      << nfields;
        break;
      }
      for (std::size_t i = 0; i < nfields; ++i) {
        EXPECT_EQ(fields[i][0], csv.header[2 + i]);
        EXPECT_EQ(fields[i][1], hex_bits(r[2 + i]))
            << "step " << step << " " << csv.header[2 + i] << " = " << r[2 + i];
      }
      if (per_instance) {
        EXPECT_EQ(h["shadow"].get<bool>(), r.back() == 1.0);
      }
    }
    EXPECT_EQ(row, csv.rows.size()) << "CSV rows without a message";
  }
  EXPECT_EQ(topics, csvs) << "one channel per recorded signal";
  return messages;
}

// What every finished recording says about itself, against the run directory.
void expect_finished_file(const nlohmann::json& rd, const std::string& dir, std::size_t messages,
                          std::int64_t steps_recorded, bool complete) {
  EXPECT_EQ(rd["header"]["library"], "cosim-dds");
  EXPECT_EQ(rd["statistics"]["message_count"], std::to_string(messages));
  EXPECT_EQ(rd["streamed"]["messages"], messages);
  EXPECT_TRUE(rd["streamed"]["dataEnd"].get<bool>());
  EXPECT_TRUE(rd["streamed"]["footer"].get<bool>());
  EXPECT_GE(rd["statistics"]["chunk_count"].get<int>(), 1);
  EXPECT_EQ(rd["chunk_indexes"], rd["statistics"]["chunk_count"]);
  ASSERT_TRUE(rd["attachments"].contains("scenario.yaml"));
  EXPECT_EQ(rd["attachments"]["scenario.yaml"]["media_type"], "application/yaml");
  EXPECT_EQ(rd["attachments"]["scenario.yaml"]["text"], read_file(dir + "/scenario.yaml"));
  const auto& rec = rd["metadata"]["cosim.recording"];
  EXPECT_EQ(rec["steps_recorded"], std::to_string(steps_recorded));
  EXPECT_EQ(rec["last_step"], std::to_string(steps_recorded - 1));
  EXPECT_EQ(rec["complete"], complete ? "true" : "false");
  const auto m = read_manifest(dir);
  const auto& man = rd["metadata"]["cosim.manifest"];
  EXPECT_EQ(man["scenario"], m["scenario"]);
  EXPECT_EQ(man["seed"], std::to_string(m["seed"].get<std::uint64_t>()));
  EXPECT_EQ(man["step_ns"], std::to_string(m["step_ns"].get<std::int64_t>()));
  EXPECT_EQ(man["steps_planned"], std::to_string(m["steps_planned"].get<std::int64_t>()));
}

struct CmgRun {
  std::string dir;
  CommandResult result;
};

CmgRun run_cmg(const std::string& vendor) {
  CmgRun r{run_dir("cmg_" + vendor), {}};
  r.result = run_cosim({"run", scenario("cmg_initial_state"), "--out", r.dir, "--quiet", "--dds",
                        vendor, "--set", "recorder.format=both"});
  return r;
}

const CmgRun& cmg_cyclone() {
  static const CmgRun r = run_cmg("cyclone");
  return r;
}

class McapRecording : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    for (const auto& d : created()) fs::remove_all(d);
    std::error_code ec;
    if (!created().empty()) fs::remove(fs::path(created().front()).parent_path(), ec);  // if empty
  }
};

TEST_F(McapRecording, CmgInitialStateReadsBackAsItsCsvBitForBit) {
  const CmgRun& r = cmg_cyclone();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const auto m = read_manifest(r.dir);
  ASSERT_EQ(m["status"], "completed");
  const auto rd = read_with_reference_reader(r.dir);
  ASSERT_FALSE(rd.is_null());
  // plant.state, plant.saturation, sensor.measurement, sensor.draws, controller.command.
  EXPECT_EQ(rd["channels"].size(), 5u);
  EXPECT_TRUE(rd["channels"].contains("sensor.draws"));
  EXPECT_EQ(rd["channels"]["plant.state"]["schema"], "cosim::wire::CmgState");
  EXPECT_EQ(rd["channels"]["sensor.draws"]["schema"], "cosim::wire::ChannelDraw");
  EXPECT_EQ(rd["channels"]["plant.state"]["metadata"]["dds_topic"], "cosim/d/plant/state");
  const std::size_t n = expect_matches_csv(rd, r.dir, m["step_ns"].get<std::int64_t>());
  EXPECT_EQ(n, 5u * 600);
  expect_finished_file(rd, r.dir, n, 600, true);
  EXPECT_EQ(rd["statistics"]["message_end_time"], std::to_string(599ll * 5'000'000));
}

TEST_F(McapRecording, OneScenarioAndSeedGiveTheSameFileOnCycloneAndFastDds) {
  // Nothing is excluded from the comparison: the file holds no wall-clock, pid, host or vendor.
  const CmgRun& cyc = cmg_cyclone();
  ASSERT_EQ(cyc.result.exit_code, 0) << cyc.result.output;
  const CmgRun fast = run_cmg("fast");
  ASSERT_EQ(fast.result.exit_code, 0) << fast.result.output;
  EXPECT_EQ(read_manifest(fast.dir)["participants"][0]["dds"], "fast");
  const std::string a = read_file(cyc.dir + "/recording.mcap");
  const std::string b = read_file(fast.dir + "/recording.mcap");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "recording.mcap differs between cyclone (" << a.size()
                      << " bytes) and fast (" << b.size() << " bytes)";
}

TEST_F(McapRecording, TendonStepReadsBackAsItsCsvBitForBit) {
  const std::string dir = run_dir("tendon");
  const auto r = run_cosim(
      {"run", scenario("tendon_step"), "--out", dir, "--quiet", "--set", "recorder.format=both"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rd = read_with_reference_reader(dir);
  ASSERT_FALSE(rd.is_null());
  EXPECT_EQ(rd["channels"]["plant.state"]["schema"], "cosim::wire::TendonArmState");
  EXPECT_EQ(rd["channels"]["plant.outputs"]["schema"], "cosim::wire::TendonArmOutputs");
  EXPECT_EQ(rd["channels"]["controller.command"]["schema"], "cosim::wire::TendonArmCommand");
  const std::size_t n = expect_matches_csv(rd, dir, 5'000'000);
  expect_finished_file(rd, dir, n, 37, true);
}

// Issue 18's event ports: a target and a plan are one message per new value (no message for
// the steps in between, nor for promise-only samples), the plan's bounded sequence decoded by
// the reference reader from the embedded schema, bit for bit the CSVs'.
TEST_F(McapRecording, EventSignalsAreOneMessagePerNewValueWithTheirSequence) {
  const std::string dir = run_dir("tendon_targets");
  const auto r = run_cosim({"run", scenario("tendon_targets"), "--out", dir, "--quiet", "--set",
                            "recorder.format=both"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rd = read_with_reference_reader(dir);
  ASSERT_FALSE(rd.is_null());
  EXPECT_EQ(rd["channels"]["planner.plan"]["schema"], "cosim::wire::TendonPlan");
  EXPECT_EQ(rd["channels"]["planner.plan"]["messages"].size(), 3u);
  EXPECT_EQ(rd["channels"]["targets.target"]["messages"].size(), 3u);
  EXPECT_EQ(rd["channels"]["targets.target"]["messages"][1]["hdr"]["next_step"], "600");
  const std::size_t n = expect_matches_csv(rd, dir, 5'000'000);
  EXPECT_EQ(n, 3u * 900 + 3 + 3);  // plant.state, plant.outputs, controller.command; events
  expect_finished_file(rd, dir, n, 900, true);
}

TEST_F(McapRecording, SubStepPartsAreOneMessageEachInPartOrder) {
  // A sensor delay of 1.5 steps makes the plant send, with each step's state, the state half
  // a step earlier (SampleHeader parts): two DDS samples per step, two messages.
  const std::string dir = run_dir("parts");
  const auto r =
      run_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set",
                 "recorder.format=both", "--set", "sensor.delay=7.5ms", "--set", "duration=0.25s"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rd = read_with_reference_reader(dir);
  ASSERT_FALSE(rd.is_null());
  const auto& msgs = rd["channels"]["plant.state"]["messages"];
  ASSERT_EQ(msgs.size(), 2u * 50);
  for (std::size_t i = 0; i < msgs.size(); ++i) {
    EXPECT_EQ(msgs[i]["hdr"]["parts"], 2);
    EXPECT_EQ(msgs[i]["hdr"]["part"], i % 2);
    EXPECT_EQ(msgs[i]["hdr"]["offset_ns"], i % 2 ? "-2500000" : "0");
  }
  const std::size_t n = expect_matches_csv(rd, dir, 5'000'000);
  expect_finished_file(rd, dir, n, 50, true);
}

TEST_F(McapRecording, AStandbysSignalsArePerInstanceWithTheirShadowFlag) {
  // controller_b stands by in shadow and takes over at step 200: both instances' commands
  // are recorded, each its own channel, hdr.shadow as the CSV's shadow column.
  const std::string dir = run_dir("swap");
  const auto r = run_cosim({"run", scenario("cmg_swap"), "--out", dir, "--quiet", "--set",
                            "recorder.format=both", "--set", "duration=1.25s"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rd = read_with_reference_reader(dir);
  ASSERT_FALSE(rd.is_null());
  for (const char* t : {"controller.command", "controller_b.command"}) {
    ASSERT_TRUE(rd["channels"].contains(t)) << t;
    EXPECT_EQ(rd["channels"][t]["metadata"]["per_instance"], "true") << t;
  }
  std::size_t shadowed = 0;
  for (const auto& m : rd["channels"]["controller_b.command"]["messages"])
    shadowed += m["hdr"]["shadow"].get<bool>() ? 1 : 0;
  EXPECT_GE(shadowed, 199u);  // in shadow until the swap
  const std::size_t n = expect_matches_csv(rd, dir, 5'000'000);
  expect_finished_file(rd, dir, n, 250, true);
}

TEST_F(McapRecording, AnAbortedRunLeavesAFinishedFileOfEveryCompletedStep) {
  // The tendon arm's step response reaches a tendon that would have to push (F < 0) near
  // 140 ms; with on_domain_violation: stop the plant fails that step and the run aborts.
  const std::string dir = run_dir("aborted");
  const auto r = run_cosim({"run", scenario("tendon_step"), "--out", dir, "--quiet", "--set",
                            "recorder.format=both", "--set", "plant.on_domain_violation=stop"});
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const auto m = read_manifest(dir);
  ASSERT_EQ(m["status"], "aborted");
  const auto rd = read_with_reference_reader(dir);
  ASSERT_FALSE(rd.is_null());
  const std::size_t n = expect_matches_csv(rd, dir, 5'000'000);
  const auto rows = read_csv_table(dir + "/controller.command.csv").rows.size();
  EXPECT_GT(rows, 10u);
  EXPECT_LT(rows, 37u);
  expect_finished_file(rd, dir, n, static_cast<std::int64_t>(rows), false);
}

TEST_F(McapRecording, ABadFormatIsOneLineNamingTheKeyFromValidateAndRun) {
  for (const char* cmd : {"validate", "run"}) {
    const std::string dir = run_dir(std::string("bad_format_") + cmd);
    std::vector<std::string> args = {cmd, scenario("cmg_initial_state"), "--set",
                                     "recorder.format=hdf5"};
    if (std::string(cmd) == "run") args.insert(args.end(), {"--out", dir, "--quiet"});
    const auto r = run_cosim(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    const auto lines = lines_of(r.output);
    ASSERT_EQ(lines.size(), 1u) << r.output;
    EXPECT_NE(lines[0].find("'format' must be csv, mcap or both, got 'hdf5'"), std::string::npos)
        << r.output;
  }
}

TEST_F(McapRecording, TwoRecordersCannotBothWriteTheMcapFile) {
  const std::string dir = run_dir("two_recorders");
  fs::create_directories(dir);
  std::ofstream(dir + "/two.yaml") << "name: two\nstep: 5ms\nduration: 10ms\nseed: 1\n"
                                      "participants:\n"
                                      "  controller: {service: tendon_constant_current}\n"
                                      "  rec_a: {service: recorder, format: both}\n"
                                      "  rec_b: {service: recorder, format: mcap}\n";
  const auto r = run_cosim({"validate", dir + "/two.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'format' asks for recording.mcap in 2 recorders; only one recorder "
                          "of a run may write it"),
            std::string::npos)
      << r.output;
}

TEST_F(McapRecording, FormatMcapWritesNoCsvAndListsTheFileInRunJson) {
  const std::string dir = run_dir("mcap_only");
  const auto r = run_cosim({"run", scenario("cmg_initial_state"), "--out", dir, "--quiet", "--set",
                            "recorder.format=mcap", "--set", "duration=0.1s"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/recording.mcap"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".csv") << e.path();
  const auto files = nlohmann::json::parse(read_file(dir + "/run.json"))["files"];
  EXPECT_NE(std::find(files.begin(), files.end(), "recording.mcap"), files.end()) << files;
  const auto rd = read_with_reference_reader(dir);
  ASSERT_FALSE(rd.is_null());
  EXPECT_EQ(rd["channels"]["plant.state"]["messages"].size(), 20u);
  EXPECT_EQ(rd["metadata"]["cosim.recording"]["complete"], "true");
}

}  // namespace
}  // namespace cosim::testing

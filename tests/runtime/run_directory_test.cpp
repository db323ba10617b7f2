#include "cosim/orchestrator/run_directory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("run_directory_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(RunDirectory, DefaultNamesAreDistinctEvenWithinOneSecond) {
  // The same default name (one-second resolution) asked for three times while all are held.
  const fs::path base = fresh_dir("defaults") / "runs" / "cmg_step-20261213-101010";
  cosim::RunDirectory a("", base, "run_a"), b("", base, "run_b"), c("", base, "run_c");
  EXPECT_EQ(a.path(), base);
  EXPECT_EQ(b.path().string(), base.string() + "-2");
  EXPECT_EQ(c.path().string(), base.string() + "-3");
}

TEST(RunDirectory, IsHeldByOneRunAtATimeAndNamesTheHolder) {
  const fs::path dir = fresh_dir("held");
  {
    cosim::RunDirectory first(dir.string(), "", "holder_run");
    try {
      cosim::RunDirectory second(dir.string(), "", "other_run");
      FAIL() << "a second run took a held directory";
    } catch (const cosim::RunDirectoryRefused& e) {
      EXPECT_EQ(std::string(e.what()).rfind("run directory " + dir.string() +
                                                " is in use by run 'holder_run' (pid " +
                                                std::to_string(::getpid()) + " on host ",
                                            0),
                0u)
          << e.what();
    }
  }
  // Released with its holder.
  EXPECT_NO_THROW(cosim::RunDirectory(dir.string(), "", "next_run"));
}

TEST(RunDirectory, ClearsExactlyTheFilesThePreviousRunListed) {
  const fs::path dir = fresh_dir("reuse");
  const fs::path outside = dir.parent_path() / "outside.csv";
  fs::create_directories(dir / "logs");
  for (const fs::path& f :
       {dir / "plant.state.csv", dir / "logs" / "plant.log", dir / "manifest.json",
        dir / "scenario.yaml", dir / "notes.txt", dir / "other.csv", outside})
    std::ofstream(f) << "x\n";
  const nlohmann::json previous = {
      {"run_id", "old"}, {"files", {"plant.state.csv", "logs/plant.log", "../outside.csv"}}};
  std::ofstream(dir / "run.json") << previous.dump();

  cosim::RunDirectory rd(dir.string(), "", "new_run");
  for (const char* gone :
       {"plant.state.csv", "logs/plant.log", "manifest.json", "scenario.yaml", "run.json"})
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  // Not the previous run's (not listed, or outside the directory): left alone.
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "other.csv"));
  EXPECT_TRUE(fs::exists(outside));
}

TEST(RunDirectory, ClearsARunOfAnOlderCosimByTheFilesItsScenarioImplies) {
  const fs::path dir = fresh_dir("older");
  fs::create_directories(dir / "logs");
  std::ofstream(dir / "run.json") << R"({"run_id": "older"})";  // no file list yet
  std::ofstream(dir / "scenario.yaml") << R"(name: t
step: 5ms
duration: 10ms
participants:
  dist: {service: cmg_disturbance}
  recorder: {service: recorder}
)";
  for (const fs::path& f : {dir / "dist.torque.csv", dir / "logs" / "dist.log", dir / "keep.csv"})
    std::ofstream(f) << "x\n";
  cosim::RunDirectory rd(dir.string(), "", "new_run");
  EXPECT_FALSE(fs::exists(dir / "dist.torque.csv"));
  EXPECT_FALSE(fs::exists(dir / "logs" / "dist.log"));
  EXPECT_TRUE(fs::exists(dir / "keep.csv"));
}

TEST(RunDirectory, RefusesADirectoryWithARunOfUnknownFiles) {
  const fs::path dir = fresh_dir("unknown");
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << R"({"run_id": "older"})";
  EXPECT_THROW(cosim::RunDirectory(dir.string(), "", "new_run"), cosim::RunDirectoryRefused);
  EXPECT_TRUE(fs::exists(dir / "run.json"));
}

TEST(RunDirectory, NeverOverwritesAFileNoRunOfOursListed) {
  // `cosim run scenario.yaml --out .` in the user's own folder: their scenario.yaml (and a CSV
  // the run would write) stay as they were, and the refused folder keeps no lock file.
  const fs::path dir = fresh_dir("users");
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml") << "# my notes\n";
  EXPECT_THROW(cosim::RunDirectory(dir.string(), "", "new_run", {"plant.state.csv"}),
               cosim::RunDirectoryRefused);
  EXPECT_EQ(read(dir / "scenario.yaml"), "# my notes\n");
  EXPECT_FALSE(fs::exists(dir / "run.lock"));
  fs::remove(dir / "scenario.yaml");
  std::ofstream(dir / "plant.state.csv") << "mine\n";
  EXPECT_THROW(cosim::RunDirectory(dir.string(), "", "new_run", {"plant.state.csv"}),
               cosim::RunDirectoryRefused);
  EXPECT_EQ(read(dir / "plant.state.csv"), "mine\n");
  // A symbolic link under such a name is refused too (the recorder would write through it).
  fs::remove(dir / "plant.state.csv");
  fs::create_symlink("/nonexistent/elsewhere.csv", dir / "plant.state.csv");
  EXPECT_THROW(cosim::RunDirectory(dir.string(), "", "new_run", {"plant.state.csv"}),
               cosim::RunDirectoryRefused);
  fs::remove(dir / "plant.state.csv");
  cosim::RunDirectory rd(dir.string(), "", "new_run", {"plant.state.csv"});
  EXPECT_TRUE(fs::exists(dir / "run.lock"));
}

TEST(RunDirectory, WritesTheManifestWholeIntoItsReservation) {
  const fs::path dir = fresh_dir("manifest");
  cosim::RunDirectory rd(dir.string(), "", "run");
  EXPECT_EQ(fs::file_size(dir / "manifest.json.tmp"), cosim::kManifestReserveBytes);
  EXPECT_FALSE(fs::exists(dir / "manifest.json"));
  rd.write_manifest("{\"status\": \"completed\"}\n");
  EXPECT_EQ(read(dir / "manifest.json"), "{\"status\": \"completed\"}\n");
  EXPECT_FALSE(fs::exists(dir / "manifest.json.tmp"));
  rd.write_file("scenario.yaml", "name: x\n");
  EXPECT_EQ(read(dir / "scenario.yaml"), "name: x\n");
}

TEST(RunDirectory, ListsEveryRecordedSignalAndTheLogsOfLaunchedParticipants) {
  const auto sc = cosim::parse_scenario(R"(name: t
step: 5ms
duration: 10ms
participants:
  plant: {service: cmg_plant, inputs: {command: controller.command}}
  sensor: {service: cmg_sensor, inputs: {state: plant.state}}
  controller: {service: cmg_time_optimal, inputs: {measurement: sensor.measurement}}
  recorder: {service: recorder, record: [plant.state, controller.command]}
)",
                                        "t.yaml", {});
  EXPECT_EQ(cosim::run_files(sc, false),
            (std::vector<std::string>{"plant.state.csv", "controller.command.csv"}));
  EXPECT_EQ(cosim::run_files(sc, true).size(), 6u);
  EXPECT_EQ(cosim::run_files(sc, true).back(), "logs/recorder.log");
}

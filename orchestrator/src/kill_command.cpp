#include "cosim/orchestrator/kill_command.hpp"

#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "cosim/core/run_id.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/orchestrator/run_directory.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

const std::map<std::string, int> kSignals = {
    {"TERM", SIGTERM}, {"KILL", SIGKILL}, {"STOP", SIGSTOP}, {"CONT", SIGCONT},
    {"INT", SIGINT},   {"HUP", SIGHUP},   {"USR1", SIGUSR1}, {"USR2", SIGUSR2}};

std::optional<int> parse_signal(std::string s) {
  if (s.rfind("SIG", 0) == 0) s = s.substr(3);
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (const auto it = kSignals.find(s); it != kSignals.end()) return it->second;
  if (!s.empty() && s.find_first_not_of("0123456789") == std::string::npos && s.size() < 3) {
    const int n = std::stoi(s);
    if (n >= 1 && n < NSIG) return n;
  }
  return std::nullopt;
}

std::string signal_name(int sig) {
  for (const auto& [name, n] : kSignals)
    if (n == sig) return "SIG" + name;
  return "signal " + std::to_string(sig);
}

// The pid a run directory lists for `name`: run.json's launched participants, else the
// manifest's (its pid as announced).
std::optional<int> listed_pid(const fs::path& dir, const std::string& name, std::string& file) {
  for (const char* f : {"run.json", "manifest.json"}) {
    const auto j = read_json_file(dir / f);
    if (!j || !j->contains("participants") || !(*j)["participants"].is_array()) continue;
    for (const auto& p : (*j)["participants"])
      if (p.value("name", "") == name && p.contains("pid") && p["pid"].is_number_integer()) {
        file = (dir / f).string();
        return p["pid"].get<int>();
      }
  }
  return std::nullopt;
}

std::vector<int> matching_processes(const std::string& name, const std::string& run_id) {
  std::vector<int> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string d = e.path().filename();
    if (d.find_first_not_of("0123456789") != std::string::npos) continue;
    const int pid = std::stoi(d);
    if (command_line_is_participant(process_command_line(pid), name, run_id)) out.push_back(pid);
  }
  return out;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s.size() > 200 ? s.substr(0, 200) + "..." : s;
}

}  // namespace

std::vector<std::string> process_command_line(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::vector<std::string> words;
  std::string w;
  while (std::getline(in, w, '\0')) words.push_back(w);
  return words;
}

bool command_line_is_participant(const std::vector<std::string>& words, const std::string& name,
                                 const std::string& run_id) {
  bool has_name = false, has_run = false;
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {
    if (words[i] == "--name" && words[i + 1] == name) has_name = true;
    if (words[i] == "--run" && words[i + 1] == run_id) has_run = true;
  }
  return has_name && has_run;
}

int run_kill_command(const KillCommand& cmd) {
  const auto sig = parse_signal(cmd.signal);
  if (!sig) {
    std::fprintf(stderr,
                 "error: --signal %s: not a signal (TERM, KILL, STOP, CONT, INT, HUP, USR1, USR2 "
                 "or a number)\n",
                 cmd.signal.c_str());
    return 2;
  }
  if (cmd.participant.empty()) {
    std::fprintf(stderr, "error: --participant NAME is required\n");
    return 2;
  }
  std::string run_id = cmd.run;
  std::optional<int> pid;
  std::string where;
  if (fs::is_directory(cmd.run)) {
    const auto live = read_json_file(fs::path(cmd.run) / "run.json");
    if (!live || !live->contains("run_id")) {
      std::fprintf(stderr,
                   "error: %s has no readable run.json: is it the directory of a cosim run?\n",
                   cmd.run.c_str());
      return 2;
    }
    run_id = (*live)["run_id"].get<std::string>();
    // Threads of cosim, not processes: the pids its files list are the orchestrator's.
    if (live->value("dds", "") == "inproc") {
      std::fprintf(stderr,
                   "error: %s is an in-process run (cosim run --inproc): its participants are "
                   "threads of cosim, not processes to signal\n",
                   cmd.run.c_str());
      return 2;
    }
    // A name the run's scenario does not have: say so rather than look for its process.
    try {
      const Scenario sc = load_scenario_file((fs::path(cmd.run) / "scenario.yaml").string());
      if (sc.find(cmd.participant) == nullptr) {
        std::string names;
        for (const auto& p : sc.participants) names += (names.empty() ? "" : ", ") + p.name;
        std::fprintf(stderr, "error: '%s' is not a participant of this run (participants: %s)\n",
                     cmd.participant.c_str(), names.c_str());
        return 2;
      }
    } catch (const std::exception&) {
      // No readable scenario: the pid lookup below says what it finds.
    }
    std::string file;
    pid = listed_pid(cmd.run, cmd.participant, file);
    where = pid ? "listed in " + file : "";
  } else if (cmd.run.find('/') != std::string::npos) {
    std::fprintf(stderr, "error: %s: no such run directory\n", cmd.run.c_str());
    return 2;
  }
  // An empty or patterned id would match every run's processes.
  if (!check_run_id(run_id)) return 2;
  if (pid && !command_line_is_participant(process_command_line(*pid), cmd.participant, run_id)) {
    // The listed process is gone or its pid now belongs to someone else: look for the
    // participant itself (a replacement started by hand after a failover, say).
    const auto words = process_command_line(*pid);
    const auto found = matching_processes(cmd.participant, run_id);
    if (found.size() != 1) {
      if (words.empty())
        std::fprintf(stderr,
                     "error: participant '%s' of run '%s' is not running (pid %d, listed in %s, "
                     "is gone); nothing signalled\n",
                     cmd.participant.c_str(), run_id.c_str(), *pid, cmd.run.c_str());
      else
        std::fprintf(stderr,
                     "error: refused: pid %d (listed for '%s' in %s) is '%s', whose command line "
                     "lacks --name %s --run %s; nothing signalled\n",
                     *pid, cmd.participant.c_str(), cmd.run.c_str(), joined(words).c_str(),
                     cmd.participant.c_str(), run_id.c_str());
      return 1;
    }
    pid = found.front();
    where = "found by its command line";
  }
  if (!pid) {
    const auto found = matching_processes(cmd.participant, run_id);
    if (found.empty()) {
      std::fprintf(stderr,
                   "error: no process of participant '%s' in run '%s' is running (none has --name "
                   "%s --run %s on its command line); nothing signalled\n",
                   cmd.participant.c_str(), run_id.c_str(), cmd.participant.c_str(),
                   run_id.c_str());
      return 1;
    }
    if (found.size() > 1) {
      std::fprintf(stderr,
                   "error: %zu processes claim participant '%s' of run '%s' (pids %d, %d, ...); "
                   "nothing signalled\n",
                   found.size(), cmd.participant.c_str(), run_id.c_str(), found[0], found[1]);
      return 1;
    }
    pid = found.front();
    where = "found by its command line";
  }
  if (::kill(*pid, *sig) != 0) {
    std::fprintf(stderr, "error: cannot signal pid %d: %s\n", *pid, std::strerror(errno));
    return 1;
  }
  std::printf("sent %s to participant '%s' of run '%s' (pid %d, %s)\n", signal_name(*sig).c_str(),
              cmd.participant.c_str(), run_id.c_str(), *pid, where.c_str());
  return 0;
}

}  // namespace cosim

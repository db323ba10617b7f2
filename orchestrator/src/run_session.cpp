#include "cosim/orchestrator/run_session.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string_view>

#include "cosim/core/duration.hpp"
#include "cosim/core/handler_cpu.hpp"
#include "cosim/core/liveness.hpp"
#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/recording_format.hpp"
#include "cosim/core/run_id.hpp"
#include "cosim/core/security_dir.hpp"
#include "cosim/core/signal_flag.hpp"
#include "cosim/core/step_graph.hpp"
#include "cosim/orchestrator/coordinator.hpp"
#include "cosim/orchestrator/inproc_launcher.hpp"
#include "cosim/orchestrator/participant_command.hpp"
#include "cosim/orchestrator/plot_command.hpp"
#include "cosim/orchestrator/process_launcher.hpp"
#include "cosim/orchestrator/run_directory.hpp"
#include "cosim/orchestrator/run_metrics.hpp"
#include "cosim/orchestrator/run_placement.hpp"
#include "cosim/orchestrator/set_up_check.hpp"
#include "cosim/orchestrator/shell_command.hpp"
#include "cosim/service_registry/service_registry.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

// How long a `cosim orchestrate --run ID` listens for a live orchestrator of ID before it
// publishes anything (README, "The run directory"). Finding one took up to 3.3 s here, Fast DDS
// to Fast DDS (its participants re-announce every 3 s, so a missed first announcement costs up
// to that), so 5 s; a run started by hand waits far longer for its participants anyway.
constexpr std::chrono::milliseconds kRunIdCheck{5000};

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}

// NAME_PID_RANDOM. The suffix is at most kRunIdSuffixMax characters and parse_scenario keeps
// NAME within kMaxScenarioNameLength, so the id always fits the IDL's kRunIdBound.
std::string make_run_id(const std::string& name) {
  std::random_device rd;
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%08x", rd());
  return name + "_" + std::to_string(getpid()) + "_" + buf;
}

// Which vendor each participant uses: its own `dds:` if given, else the run's; `mixed`
// alternates cyclone, fast, cyclone, ... in scenario order (the orchestrator takes fast).
// In-process, everyone is on the in-process transport, whatever the scenario says.
std::vector<std::string> assign_vendors(const Scenario& sc, const std::string& dds, bool inproc) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < sc.participants.size(); ++i) {
    const auto& p = sc.participants[i];
    if (inproc)
      v.push_back(to_string(Vendor::inproc));
    else if (!p.dds.empty())
      v.push_back(p.dds);
    else if (dds == "mixed")
      v.push_back(i % 2 == 0 ? "cyclone" : "fast");
    else
      v.push_back(dds);
  }
  return v;
}

}  // namespace

std::optional<std::string> secured_mixed_vendors(const Scenario& sc,
                                                 const std::vector<std::string>& vendors) {
  std::string cyclone, fast;
  for (std::size_t i = 0; i < vendors.size(); ++i) {
    const std::string who = i < sc.participants.size()
                                ? "participant '" + sc.participants[i].name + "'"
                                : std::string("the orchestrator");
    if (vendors[i] == "cyclone" && cyclone.empty()) cyclone = who;
    if (vendors[i] == "fast" && fast.empty()) fast = who;
  }
  if (cyclone.empty() || fast.empty()) return std::nullopt;
  return "a secured run needs one DDS vendor for all its processes, and " + cyclone +
         " is on cyclone while " + fast +
         " is on fast: Cyclone DDS 0.10 cannot read the DDS-Security handshake request of Fast "
         "DDS 2.9 (\"Failed to convert octet sequence to ASN1 integer\"), so the run would "
         "never join; run it with --dds cyclone or --dds fast";
}

namespace {

// Swaps and failovers, step by step: "step 200 (t = 1 s): controller -> controller_b
// (scheduled)".
void print_handovers(const nlohmann::json& events) {
  for (const auto& e : events) {
    const std::string kind = e.value("kind", "");
    if (kind != "swap" && kind != "failover") continue;
    const std::string mode = e.value("mode", "");
    std::printf("%-12s step %lld (t = %g s): %s -> %s%s\n", kind.c_str(), e.value("step", -1LL),
                e.value("t", 0.0), e.value("from", "?").c_str(), e.value("to", "?").c_str(),
                kind == "failover" ? (" (" + e.value("from", "?") + " lost)").c_str()
                : mode.empty()     ? ""
                                   : (" (" + mode + ")").c_str());
  }
}

// The data rows of a CSV (header excluded), or nothing when there is no such file.
std::optional<long long> csv_rows(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  long long lines = 0;
  char buf[1 << 16];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0)
    lines += std::count(buf, buf + in.gcount(), '\n');
  return std::max(0LL, lines - 1);
}

void print_summary(const nlohmann::json& m, const fs::path& dir, const std::string& plot) {
  std::printf("\n== %s: %s ==\n", m["scenario"].get<std::string>().c_str(),
              m["status"].get<std::string>().c_str());
  const long long steps = m["steps"].get<long long>();
  const long long recorded = m.value("steps_recorded", steps);
  std::printf("steps        %lld of %lld (step %s s)", steps, m["steps_planned"].get<long long>(),
              format_seconds(m["step_ns"].get<std::int64_t>()).c_str());
  if (recorded != steps) std::printf("; %lld in the plant's state CSV", recorded);
  std::printf("\n");
  std::printf("wall time    %.3f s, %.0f steps/s\n", m["wall_s"].get<double>(),
              m["steps_per_s"].get<double>());
  if (m.contains("pace")) {
    const auto& p = m["pace"];
    const long long late = p["deadline_misses"].get<long long>();
    std::printf("pace         %gx real time: %lld steps done late", p["factor"].get<double>(),
                late);
    if (late > 0)
      std::printf(" (worst %.3f ms, step %lld)", p["worst_lateness_s"].get<double>() * 1e3,
                  p["worst_step"].get<long long>());
    std::printf("\n");
  }
  if (m.contains("metrics")) print_run_metrics(m["metrics"]);
  print_handovers(m["events"]);
  if (m.contains("failure"))
    std::printf("failure      %s\n", m["failure"].get<std::string>().c_str());
  std::printf("results      %s\n", fs::absolute(dir).string().c_str());
  std::printf("plot         %s\n", plot.c_str());
}

// `cosim run --plot`: RUN_DIR/plot.png; else the command that draws it. A plot that cannot be
// drawn (no plant recorded, gnuplot failing) is said in the summary and changes no exit code.
std::string plot_line(const fs::path& dir, bool draw) {
  const std::string abs = fs::absolute(dir).string();
  bool csv = false, mcap = false;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    csv = csv || e.path().extension() == ".csv";
    mcap = mcap || e.path().filename() == kMcapRecordingFile;
  }
  // `cosim plot` reads the CSVs: an MCAP-only recording is for the robotics viewers.
  if (!csv && mcap)
    return "no CSV recording to plot (recorder.format: mcap): open recording.mcap in Foxglove "
           "or PlotJuggler";
  // A run that ended before its recorder wrote anything (interrupted while joining).
  if (!csv) return "nothing recorded to plot";
  if (!draw) return "cosim plot " + abs + "   (PNG of the plant's state and the events)";
  try {
    return write_run_plot({abs, {}, ""});
  } catch (const std::exception& e) {
    std::string why = e.what();
    return "not drawn: " + why.substr(0, why.find('\n'));
  }
}

}  // namespace

int execute_run(const RunRequest& rq) {
  signal_flag().install();
  Scenario sc;
  StepGraph graph;
  std::string scenario_text;  // the file as written: participants re-apply the overrides
  try {
    scenario_text = read_scenario_file(rq.scenario_path);
    sc = parse_scenario(scenario_text, rq.scenario_path, rq.overrides);
    graph = StepGraph::build(sc);
    check_participant_set_ups(sc, rq.overrides, SetUpCheckScope::this_host);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kRunBadInput;
  }
  if (rq.dds != "fast" && rq.dds != "cyclone" && rq.dds != "mixed") {
    std::fprintf(stderr, "error: --dds must be fast, cyclone or mixed, got '%s'\n", rq.dds.c_str());
    return kRunBadInput;
  }
  if (rq.inproc) {
    // Threads of this process cannot be placed on other hosts.
    std::string placed;
    for (const auto& p : sc.participants)
      if (!p.host.empty()) placed += (placed.empty() ? "" : ", ") + p.name + " on " + p.host;
    if (!sc.hosts.empty() || !placed.empty()) {
      std::fprintf(stderr,
                   "error: --inproc runs every participant as a thread of this process, but the "
                   "scenario places participants on hosts (%s): run it without --inproc\n",
                   placed.empty() ? "hosts:" : placed.c_str());
      return kRunBadInput;
    }
    if (!rq.launch) {
      std::fprintf(stderr, "error: --inproc needs `cosim run`: it starts the participants\n");
      return kRunBadInput;
    }
    for (const auto& p : sc.participants)
      if (p.service == "python") {
        std::fprintf(stderr,
                     "error: --inproc runs participants as threads of this process, but '%s' is "
                     "a python participant (a process of its own): run it without --inproc\n",
                     p.name.c_str());
        return kRunBadInput;
      } else if (!find_linked_service(p.service)) {
        // A service built outside cosim (the SDK's cmg_pd, a service of your own): a process.
        std::fprintf(stderr,
                     "error: --inproc runs participants as threads of this process, but service "
                     "'%s' of participant '%s' is not linked into cosim: run it without --inproc\n",
                     p.service.c_str(), p.name.c_str());
        return kRunBadInput;
      }
  }
  // Each participant's vendor, and this process's (the orchestrator's).
  const auto vendors = assign_vendors(sc, rq.dds, rq.inproc);
  const Vendor own_vendor = rq.inproc                               ? Vendor::inproc
                            : rq.dds == "fast" || rq.dds == "mixed" ? Vendor::fast
                                                                    : Vendor::cyclone;
  // DDS-Security: every identity of the run is checked before anything starts.
  const std::string security_dir = rq.security_dir.empty() ? sc.security_dir : rq.security_dir;
  std::string security_abs;
  if (!security_dir.empty()) {
    if (rq.inproc) {
      std::fprintf(stderr,
                   "error: --inproc runs over no network, so it has no DDS-Security: run the "
                   "secured scenario without --inproc\n");
      return kRunBadInput;
    }
    std::vector<std::string> v = vendors;
    v.push_back(to_string(own_vendor));  // the orchestrator, last
    if (const auto why = secured_mixed_vendors(sc, v)) {
      std::fprintf(stderr, "error: security: %s\n", why->c_str());
      return kRunBadInput;
    }
    security_abs = fs::absolute(security_dir).lexically_normal().string();
    std::vector<std::string> identities = {kOrchestratorIdentity};
    for (const auto& p : sc.participants) identities.push_back(p.name);
    for (const auto& id : identities)
      if (const auto missing = missing_security_file(security_files_for(security_abs, id), id)) {
        std::fprintf(stderr,
                     "error: security: cannot read %s; make the identities with `cosim pki init "
                     "%s --scenario %s`\n",
                     missing->c_str(), security_dir.c_str(), rq.scenario_path.c_str());
        return kRunBadInput;
      }
  }
  RunConfig cfg;
  cfg.run_id = rq.run_id.empty() ? make_run_id(sc.name) : rq.run_id;
  // The id names the DDS partition: a pattern would reach other runs (a generated id carries
  // the scenario name).
  if (!check_run_id(cfg.run_id)) return kRunBadInput;
  // Ours alone until the end (the lock), cleared of a previous run's files, manifest space
  // reserved; every write below is checked and a failed one ends the run as data lost.
  std::unique_ptr<RunDirectory> rundir;
  try {
    rundir =
        std::make_unique<RunDirectory>(rq.out_dir, fs::path("runs") / (sc.name + "-" + timestamp()),
                                       cfg.run_id, run_files(sc, rq.launch && !rq.inproc));
    rundir->write_file("scenario.yaml", sc.to_yaml());
  } catch (const RunDirectoryRefused& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kRunBadInput;
  } catch (const RunDirectoryWriteError& e) {
    std::fprintf(stderr, "error: %s: nothing was run\n", e.what());
    return kRunDataLost;
  }
  const fs::path dir = rundir->path();
  cfg.scenario_name = sc.name;
  cfg.scenario_yaml = scenario_text;
  cfg.scenario_origin = rq.scenario_path;
  for (const auto& ov : rq.overrides) cfg.overrides += ov.key + "=" + ov.value + "\n";
  cfg.step_ns = sc.step_ns;
  cfg.steps = sc.steps;
  cfg.seed = sc.seed;
  cfg.out_dir = fs::absolute(dir).string();

  std::vector<ExpectedParticipant> expected;
  const auto roles = step_roles(sc, graph);
  for (const auto& p : sc.participants) {
    const StepRole& r = roles.at(p.name);
    ExpectedParticipant e;
    e.name = p.name;
    e.role = p.role;
    e.service = p.service;
    e.needs_grant = r.needs_grant;
    e.reports_done = r.reports_done;
    e.standby = p.standby;
    e.shadow = p.shadow;
    e.exit_after_swap = p.exit_after_swap;
    e.fault_policy = sc.fault_policy(p.name);
    for (const auto& edge : graph.edges())
      if (edge.consumer == p.name &&
          std::find(e.sources.begin(), e.sources.end(), edge.source) == e.sources.end())
        e.sources.push_back(edge.source);
    expected.push_back(e);
  }
  CoordinatorOptions copts;
  copts.lease = std::chrono::milliseconds(sc.faults.lease_ns / 1'000'000);
  copts.step_deadline = std::chrono::milliseconds(sc.faults.step_deadline_ns / 1'000'000);
  copts.pause_timeout = std::chrono::milliseconds(sc.faults.pause_timeout_ns / 1'000'000);
  for (const auto& w : sc.swaps) copts.swaps.push_back({w.at_step, w.role, w.to, w.strict});
  if (rq.pace < 0 || !std::isfinite(rq.pace)) {
    std::fprintf(stderr, "error: --pace must be a positive number (1 = real time), got %g\n",
                 rq.pace);
    return kRunBadInput;
  }
  copts.pace = rq.pace;
  if (!security_abs.empty())
    copts.security = security_files_for(security_abs, kOrchestratorIdentity);
  if (rq.window < 0 || rq.window > topics::kMaxWindow) {
    std::fprintf(stderr, "error: --window must be 1 to %d (1 = strict lock step), got %d\n",
                 topics::kMaxWindow, rq.window);
    return kRunBadInput;
  }
  copts.window = lookahead_window(rq.window, rq.pace > 0);
  cfg.window = copts.window;
  // A given id may be a live run's (a generated one has this process's pid and 32 random bits).
  if (!rq.run_id.empty()) copts.run_id_check = kRunIdCheck;
  const std::string dds_label = rq.inproc ? to_string(Vendor::inproc) : rq.dds;

  nlohmann::json manifest;
  manifest["scenario"] = sc.name;
  manifest["scenario_file"] = rq.scenario_path;
  manifest["run_id"] = cfg.run_id;
  manifest["seed"] = sc.seed;
  manifest["step_ns"] = sc.step_ns;
  manifest["steps_planned"] = sc.steps;
  manifest["dds"] = dds_label;
  manifest["window"] = copts.window;
  // Threads of this process over the in-process transport: their messages are on this
  // process's stderr, there are no RUN_DIR/logs (README, "In-process runs").
  const std::string scheduling = launch_scheduling(rq, sc.has_standbys());
  if (rq.inproc)
    manifest["placement"] = "inproc";
  else
    manifest["scheduling"] = scheduling;
  manifest["orchestrator"] = {{"pid", getpid()}, {"dds", to_string(own_vendor)}};
  manifest["events"] = nlohmann::json::array();

  // Several hosts: this process and its children on its own host use that host's DDS files,
  // written before the first DDS entity exists.
  std::optional<RunPlacement> placement;
  if (!sc.hosts.empty()) {
    try {
      placement.emplace(sc, dir.string());
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return kRunBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s: nothing was run\n", e.what());
      return kRunDataLost;
    }
    manifest["orchestrator"]["host"] = placement->local_host();
  }

  const auto t_start = std::chrono::steady_clock::now();
  std::unique_ptr<Coordinator> coord;
  try {
    coord = std::make_unique<Coordinator>(own_vendor, cfg, rq.domain, expected, copts);
  } catch (const RunIdInUse& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kRunBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: cannot start DDS (%s): %s\n", to_string(own_vendor), e.what());
    return kRunAborted;
  }

  // What went wrong writing the run directory, first failure first: the run is then
  // `aborted` with exit code kRunDataLost, whatever else happened.
  std::vector<std::string> write_failures;
  // A participant that could not be started (a pipe, a fork that failed): the run ends aborted,
  // with its manifest.
  std::string launch_failure;
  // Where `cosim swap RUN_DIR` finds the running orchestrator (run id, DDS domain and vendor),
  // and the files this run writes, which the next run in this directory clears.
  nlohmann::json live;
  try {
    live = {{"run_id", cfg.run_id},
            {"domain", rq.domain},
            {"dds", to_string(own_vendor)},
            {"pid", getpid()},
            {"scenario", sc.name},
            {"step_ns", sc.step_ns},
            {"files", run_files(sc, rq.launch && !rq.inproc)}};
    if (!security_abs.empty()) live["security_dir"] = security_abs;
    rundir->write_file("run.json", live.dump(2) + "\n");
  } catch (const RunDirectoryWriteError& e) {
    write_failures.push_back(e.what());
  }

  const std::string security_flag = security_abs.empty() ? "" : " --security " + security_abs;
  // Processes, or threads of this process (--inproc).
  ProcessLauncher* processes = nullptr;
  InprocLauncher* threads = nullptr;
  std::unique_ptr<ParticipantLauncher> launcher;
  if (rq.inproc) {
    auto t = std::make_unique<InprocLauncher>();
    threads = t.get();
    launcher = std::move(t);
  } else {
    auto p = std::make_unique<ProcessLauncher>();
    if (scheduling == "batch") p->use_batch_scheduling();
    processes = p.get();
    launcher = std::move(p);
  }
  if (!write_failures.empty()) {
    // Nothing is started into a directory that cannot be written.
  } else if (threads) {
    for (const auto& p : sc.participants) {
      const ServiceEntry* entry = find_linked_service(p.service);
      ParticipantOptions po;
      po.name = p.name;
      po.run_id = cfg.run_id;
      po.vendor = Vendor::inproc;
      po.domain = rq.domain;
      // Its pid is ours: a probe would look at this process (whose command line has no run
      // id) and find the participant gone. Judged as remote: by its heartbeats and silence;
      // its end is reported by the launcher, with its exit code.
      coord->set_remote(p.name);
      threads->start(*entry, po);
    }
  } else if (rq.launch) {
    const std::string bin = executable_dir();
    // Standbys start once the other participants we launch have announced themselves, so
    // that they take the higher DDS participant indices, hence ports. Cyclone sends a sample
    // to its readers in the order of their ports: the active controller then gets the
    // sensor's measurement before its standby does, not after (measured: 12% of a step's
    // time, in about half the runs, when the standby's came first).
    std::vector<std::string> launched_first;
    const auto launch = [&](std::size_t i) -> bool {
      const auto& p = sc.participants[i];
      const ParticipantCommand command = participant_command(p, sc, bin);
      std::vector<std::string> prefix;
      if (placement) {
        const auto how = placement->launch_prefix(p);
        if (!how) {
          // A host `cosim run` cannot reach: the participant is started there by hand.
          std::string env;
          for (const auto& v : placement->files_of(p).environment()) env += v + " ";
          std::printf("start %s on %s with:\n  %s%s --name %s --run %s --dds %s --domain %u%s\n",
                      p.name.c_str(), placement->where(p).c_str(), env.c_str(),
                      command.shell_line().c_str(), p.name.c_str(), cfg.run_id.c_str(),
                      vendors[i].c_str(), rq.domain, security_flag.c_str());
          std::fflush(stdout);
          return true;
        }
        prefix = *how;
      }
      std::vector<std::string> args = command.args;
      args.insert(args.end(), {"--name", p.name, "--run", cfg.run_id, "--dds", vendors[i],
                               "--domain", std::to_string(rq.domain), "--die-with-parent"});
      if (!security_abs.empty()) args.insert(args.end(), {"--security", security_abs});
      try {
        const ChildProcess& c = processes->start(p.name, command.program, args,
                                                 (dir / "logs" / (p.name + ".log")).string(),
                                                 prefix, command.environment);
        // Behind a launch prefix the pid may be ssh's, not the participant's: such a
        // participant is judged as remote (the launcher still reports its prefix's exit).
        if (prefix.empty())
          coord->set_launched(p.name, c.pid);
        else
          coord->set_remote(p.name);
        if (!p.standby) launched_first.push_back(p.name);
      } catch (const std::exception& e) {
        // A log file the run directory does not take is a failed write of the run: the run
        // ends with its manifest (exit 5), like any other write that fails.
        if (std::string_view(e.what()).starts_with("cannot create ")) {
          write_failures.push_back(e.what());
        } else {
          launch_failure = "cannot start participant '" + p.name + "': " + e.what();
        }
        return false;
      }
      return true;
    };
    bool launched_all = true;
    for (std::size_t i = 0; i < sc.participants.size() && launched_all; ++i)
      if (!sc.participants[i].standby && !launch(i)) launched_all = false;
    // Not for long: one that fails at start is reported by the launcher, and readiness is
    // waited for below in any case.
    if (launched_all && sc.has_standbys())
      coord->wait_announced(launched_first, std::chrono::seconds(3));
    for (std::size_t i = 0; i < sc.participants.size() && launched_all; ++i)
      if (sc.participants[i].standby && !launch(i)) launched_all = false;

    // The launched participants' pids, for `cosim kill RUN --participant NAME` (which checks
    // the process's command line for the run id before it signals it).
    live["participants"] = nlohmann::json::array();
    for (const auto& c : processes->children())
      live["participants"].push_back({{"name", c.name}, {"pid", c.pid}});
    try {
      rundir->write_file("run.json", live.dump(2) + "\n");
    } catch (const RunDirectoryWriteError& e) {
      write_failures.push_back(e.what());
    }
  } else {
    std::printf("run id: %s\nstart each participant with:\n", cfg.run_id.c_str());
    for (std::size_t i = 0; i < sc.participants.size(); ++i) {
      const auto& p = sc.participants[i];
      std::printf("  %s --name %s --run %s --dds %s --domain %u%s\n",
                  participant_command(p, sc, executable_dir()).shell_line().c_str(), p.name.c_str(),
                  cfg.run_id.c_str(), vendors[i].c_str(), rq.domain, security_flag.c_str());
    }
    std::fflush(stdout);
  }

  StepIndex last_done = 0;
  auto abort_check = [&]() -> std::string {
    if (signal_flag().raised())
      return "interrupted by signal " + std::to_string(signal_flag().signal_number());
    for (const auto& c : launcher->poll()) {
      const std::string tail = launcher->last_words(c);
      // A participant that gave up on the orchestrator is the consequence, not the cause: say
      // so (the participant confirmed the lapse first, see participant_runtime.cpp).
      const std::string how =
          c.exit_code > 128 ? "was killed by signal " + std::to_string(c.exit_code - 128)
          : c.exit_code == kExitOrchestratorLost
              ? "exited with code " + std::to_string(c.exit_code) +
                    " because it lost the orchestrator (it found this orchestrator unresponsive)"
              : "exited with code " + std::to_string(c.exit_code);
      // The fault policy decides: a failover or a pause goes on, an abort ends the run.
      const std::string abort = coord->participant_lost(
          c.name, launcher->what_it_is() + " " + how + (tail.empty() ? "" : " (" + tail + ")"));
      if (!abort.empty()) return abort;
    }
    return "";
  };

  auto finish = [&](const std::string& status, StepIndex steps, double wall_s,
                    const std::string& failure, int code) {
    coord->shutdown(status == "completed" ? RunStatus::completed : RunStatus::aborted, steps - 1,
                    failure);
    // Fence whoever the run declared lost but still runs (a stalled process past the step
    // deadline): it is out of the roster and must not linger.
    for (const auto& r : coord->roster().entries)
      if (!r.present) launcher->kill_child(r.name);
    // A frozen child (SIGSTOP) would sit out both graces of stop_all: it cannot finish.
    for (const auto& c : launcher->snapshot())
      if (!c.exited && c.pid > 0 && probe_process(c.pid).state == ProcessState::stopped)
        launcher->kill_child(c.name);
    if (status == "completed") coord->wait_finished(std::chrono::seconds(10));
    launcher->stop_all(std::chrono::milliseconds(status == "completed" ? 10000 : 3000));
    // Lost data outranks the run's own outcome: a completed run that lost a log line or a
    // row is not complete on disk. The recorder reports its failed writes as events.
    for (const auto& e : launcher->write_errors()) write_failures.push_back(e);
    bool data_lost = !write_failures.empty();
    for (const auto& e : coord->events()) data_lost = data_lost || e.kind == "write_failed";
    std::string first_cause = failure;
    if (data_lost && first_cause.empty())
      first_cause = write_failures.empty() ? "a participant could not write its output"
                                           : write_failures.front();
    if (data_lost && code != kRunInterrupted) code = kRunDataLost;
    manifest["status"] = data_lost ? "aborted" : status;
    manifest["steps"] = steps;
    manifest["wall_s"] = wall_s;
    manifest["steps_per_s"] = wall_s > 0 ? static_cast<double>(steps) / wall_s : 0.0;
    if (const auto pace = coord->pace_report(); !pace.is_null()) manifest["pace"] = pace;
    manifest["total_wall_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    if (placement && !first_cause.empty()) {
      // Name the host of a placed participant the failure is about (a cut link shows here).
      for (const auto& p : sc.participants)
        if (!p.host.empty() && p.host != placement->local_host() &&
            first_cause.find("'" + p.name + "'") != std::string::npos) {
          first_cause += " ['" + p.name + "' was on " + placement->where(p) + "]";
          break;
        }
    }
    if (!first_cause.empty()) {
      manifest["failure"] = first_cause;
      if (!failure.empty())
        manifest["events"].push_back({{"step", steps}, {"kind", "fault"}, {"detail", failure}});
    }
    for (const auto& w : write_failures)
      manifest["events"].push_back(
          {{"kind", "write_failed"}, {"participant", "orchestrator"}, {"detail", w}});
    auto ann = coord->announcements();
    const auto children = launcher->snapshot();
    const Roster roster = coord->roster();
    auto events = coord->events();
    manifest["participants"] = nlohmann::json::array();
    for (std::size_t i = 0; i < sc.participants.size(); ++i) {
      const auto& p = sc.participants[i];
      nlohmann::json j = {
          {"name", p.name}, {"role", p.role}, {"service", p.service}, {"dds", vendors[i]}};
      auto it = ann.find(p.name);
      if (it != ann.end()) {
        j["pid"] = it->second.pid;
        j["host"] = it->second.host;
        j["dds"] = it->second.vendor;
      }
      for (const auto& c : children)
        if (c.name == p.name && c.exited) j["exit_code"] = c.exit_code;
      // Where the scenario placed it (`host` above is the machine's own name, the same for
      // every namespace of the test bed).
      if (placement) j["placed_on"] = p.host.empty() ? placement->local_host() : p.host;
      if (p.standby) j["standby"] = true;
      for (const auto& r : roster.entries)
        if (r.name == p.name) {
          j["active_at_end"] = r.active;
          if (!r.present) j["present_at_end"] = false;  // lost, or swapped out and gone
        }
      // $COSIM_MEASURE_HANDLERS (cosim bench --inproc): the CPU of its own step handlers.
      for (const auto& e : events)
        if (e.name == p.name && e.kind == kHandlerCpuEvent && steps > 0)
          j["handler_cpu_us_per_step"] = std::stod(e.detail) / 1000.0 / static_cast<double>(steps);
      manifest["participants"].push_back(j);
    }
    // Participants' events, ordered by step (arrival order differs between runs; the order
    // written must not).
    std::stable_sort(events.begin(), events.end(),
                     [](const ParticipantEvent& a, const ParticipantEvent& b) {
                       return a.step != b.step ? a.step < b.step : a.name < b.name;
                     });
    for (const auto& e : events)
      if (e.kind != kHandlerCpuEvent)  // in the participant's entry (above)
        manifest["events"].push_back(
            {{"step", e.step}, {"kind", e.kind}, {"participant", e.name}, {"detail", e.detail}});
    for (const auto& e : coord->run_events()) manifest["events"].push_back(e);
    for (const auto& s : coord->strays())
      manifest["events"].push_back(
          {{"kind", "stray"}, {"detail", "ignored samples of '" + s + "', not in the roster"}});
    // The steps the plant's state CSV holds (the one the metrics read): with a window,
    // participants compute past the last step all of them reported done (`steps`), and what
    // the recorder got of those is on disk too.
    const auto plants = plants_with_metrics(sc);
    if (!plants.empty())
      if (const auto recorded = csv_rows(dir / (plants.front()->name + ".state.csv")))
        manifest["steps_recorded"] = *recorded;
    // Metrics from what is on disk (run_metrics.hpp: one provider per plant state type).
    manifest["metrics"] = run_metrics(sc, dir, manifest["events"]);
    try {
      rundir->write_manifest(manifest.dump(2) + "\n");
    } catch (const RunDirectoryWriteError& e) {
      // The one place the outcome is still told: stderr.
      const std::string why = first_cause.empty() ? "" : " (" + first_cause + ")";
      std::fprintf(stderr, "error: %s: the run ended %s%s\n", e.what(),
                   manifest["status"].get<std::string>().c_str(), why.c_str());
      code = code == kRunInterrupted ? code : kRunDataLost;
    }
    print_summary(manifest, dir, plot_line(dir, rq.plot));
    return code;
  };

  if (!launch_failure.empty() && write_failures.empty()) {
    std::fprintf(stderr, "error: %s\n", launch_failure.c_str());
    return finish("aborted", 0, 0.0, launch_failure, kRunAborted);
  }
  if (!write_failures.empty()) {
    std::fprintf(stderr, "error: %s\n", write_failures.front().c_str());
    return finish("aborted", 0, 0.0, "", kRunDataLost);
  }
  if (auto err = coord->wait_ready(std::chrono::seconds(rq.join_timeout_s), abort_check)) {
    if (placement) {
      // Who never joined, and from which host (a host unreachable by DDS shows here).
      std::string where;
      for (const auto& p : sc.participants)
        if (err->find(p.name + " (never joined)") != std::string::npos)
          where += (where.empty() ? "" : ", ") + p.name + " on " + placement->where(p);
      if (!where.empty()) *err += "; placement: " + where;
    }
    std::fprintf(stderr, "error: %s\n", err->c_str());
    const bool interrupted = signal_flag().raised();
    return finish("aborted", 0, 0.0, *err, interrupted ? kRunInterrupted : kRunJoinFailed);
  }
  if (!rq.quiet)
    std::fprintf(stderr, "[cosim] %zu participants ready (%s); stepping %lld steps of %s s\n",
                 sc.participants.size(), dds_label.c_str(), static_cast<long long>(sc.steps),
                 format_seconds(sc.step_ns).c_str());
  const bool tty = isatty(STDERR_FILENO);
  auto progress = [&](const DriveProgress& p) {
    last_done = p.completed;
    if (rq.quiet) return;
    std::fprintf(stderr, "%s[cosim] step %lld/%lld  t = %s s  %.0f steps/s%s", tty ? "\r" : "",
                 static_cast<long long>(p.completed), static_cast<long long>(p.total),
                 format_seconds(step_start(p.completed, sc.step_ns)).c_str(),
                 p.wall_s > 0 ? static_cast<double>(p.completed) / p.wall_s : 0.0,
                 tty ? "   " : "\n");
  };
  const DriveOutcome out = coord->drive(progress, abort_check);
  if (!rq.quiet && tty) std::fprintf(stderr, "\n");
  if (out.completed) return finish("completed", out.steps_done, out.wall_s, "", kRunCompleted);
  std::fprintf(stderr, "error: run aborted at step %lld: %s\n",
               static_cast<long long>(out.steps_done), out.failure.c_str());
  return finish("aborted", out.steps_done, out.wall_s, out.failure,
                signal_flag().raised() ? kRunInterrupted : kRunAborted);
}

}  // namespace cosim

// cosim: the orchestrator command. `cosim run` launches a scenario's participants and drives
// lock-step time; `cosim orchestrate` drives participants started by hand; `cosim validate`
// checks a scenario without running it; `cosim services` lists the services; `cosim bench`
// measures DDS round trips and lock-step rates; `cosim swap` asks a running orchestrator to
// swap a role's active instance.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "cosim/core/command_line.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/service_catalog.hpp"
#include "cosim/core/step_graph.hpp"
#include "cosim/orchestrator/bench.hpp"
#include "cosim/orchestrator/channel_study.hpp"
#include "cosim/orchestrator/cmg_studies.hpp"
#include "cosim/orchestrator/delay_studies.hpp"
#include "cosim/orchestrator/inspect_command.hpp"
#include "cosim/orchestrator/kill_command.hpp"
#include "cosim/orchestrator/latency_command.hpp"
#include "cosim/orchestrator/pki_command.hpp"
#include "cosim/orchestrator/plot_command.hpp"
#include "cosim/orchestrator/replay_command.hpp"
#include "cosim/orchestrator/run_session.hpp"
#include "cosim/orchestrator/set_up_check.hpp"
#include "cosim/orchestrator/swap_command.hpp"
#include "cosim/orchestrator/sweep_command.hpp"
#include "cosim/orchestrator/tendon_studies.hpp"

namespace {

// A whole number of at least `min`, refused in words ("must be >= 1, got 0"): CLI11's
// PositiveNumber prints its range up to DBL_MAX in full.
CLI::Validator at_least(long long min) {
  return CLI::Validator(
      [min](std::string& v) -> std::string {
        try {
          std::size_t used = 0;
          const long long n = std::stoll(v, &used);
          if (used == v.size() && n >= min) return "";
        } catch (const std::exception&) {
        }
        return "must be a whole number >= " + std::to_string(min) + ", got " + v;
      },
      "");
}

void add_run_options(CLI::App& cmd, cosim::RunRequest& rq, std::vector<std::string>& sets) {
  cmd.add_option("scenario", rq.scenario_path, "scenario file (YAML)")->required();
  cmd.add_option("--out", rq.out_dir, "run directory (default runs/<name>-<timestamp>)");
  cmd.add_option("--set", sets,
                 "override a scenario value: KEY=VALUE (repeatable), e.g. "
                 "--set sensor.delay_steps=4 --set duration=2s");
  cmd.add_option("--dds", rq.dds, "DDS vendor of the participants: fast | cyclone | mixed")
      ->check(CLI::IsMember({"fast", "cyclone", "mixed"}))
      ->capture_default_str();
  // DDSI's port mapping (7400 + 250 * domain + ...) leaves no UDP port above domain 232.
  cmd.add_option("--domain", rq.domain, "DDS domain id, 0 to 232")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  cmd.add_option("--join-timeout", rq.join_timeout_s, "seconds to wait for every participant")
      ->check(at_least(1))
      ->capture_default_str();
  cmd.add_option("--security", rq.security_dir,
                 "DDS-Security: the directory `cosim pki init` made (overrides the scenario's "
                 "security: {dir})");
  cmd.add_flag("--quiet", rq.quiet, "no progress lines");
  cmd.add_option("--window", rq.window,
                 "STEPS granted at once (lookahead), 1 to " +
                     std::to_string(cosim::topics::kMaxWindow) +
                     ": 1 = strict lock step; default " + std::to_string(cosim::kDefaultWindow) +
                     "; paced runs always use 1. Results are the same "
                     "bytes for every window")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            // The same words as run_session's check of the upper bound (0 is "automatic"
            // inside, not a window a user asks for).
            try {
              if (std::stoi(v) >= 1) return "";
            } catch (const std::exception&) {
            }
            return "must be 1 to " + std::to_string(cosim::topics::kMaxWindow) +
                   " (1 = strict lock step), got " + v;
          },
          ""));
  cmd.add_option("--sched", rq.sched,
                 "POLICY of the participant processes: batch (Linux SCHED_BATCH: no wake-up "
                 "preemption, 3-5 % faster here) | normal | auto = batch, but normal with --pace "
                 "or standbys")
      ->check(CLI::IsMember({"auto", "batch", "normal"}))
      ->capture_default_str();
  cmd.add_option("--pace", rq.pace,
                 "REALTIME_FACTOR: release step k no earlier than k*step/FACTOR of wall-clock "
                 "time (1 = real time); late steps are counted in the manifest")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            try {
              const double x = std::stod(v);
              if (x > 0 && std::isfinite(x)) return "";
            } catch (const std::exception&) {
            }
            return "must be a positive number (1 = real time), got '" + v + "'";
          },
          "FACTOR"));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cosim: lock-step co-simulation over DDS (Fast DDS, Cyclone DDS)"};
  app.require_subcommand(1);

  cosim::RunRequest run_rq;
  std::vector<std::string> run_sets;
  auto* run = app.add_subcommand("run", "launch every participant of a scenario and run it");
  add_run_options(*run, run_rq, run_sets);
  run->add_flag("--plot", run_rq.plot,
                "also write RUN_DIR/plot.png: the plant's state and the events (cosim plot)");
  run->add_flag("--inproc", run_rq.inproc,
                "run every participant as a thread of this process over the in-process "
                "transport (no DDS; the participants' dds: are ignored); for sweeps "
                "and tests where the distribution is not under test. Not with hosts:")
      ->excludes("--dds");

  cosim::RunRequest orch_rq;
  orch_rq.launch = false;
  orch_rq.join_timeout_s = 120;
  std::vector<std::string> orch_sets;
  auto* orch = app.add_subcommand(
      "orchestrate", "drive a run whose participants are started by hand (this or other hosts)");
  add_run_options(*orch, orch_rq, orch_sets);
  orch->add_option("--run", orch_rq.run_id, "run id to use (default: generated and printed)");

  std::string validate_path;
  std::vector<std::string> validate_sets;
  auto* validate = app.add_subcommand("validate", "check a scenario (services, wiring, loops)");
  validate->add_option("scenario", validate_path, "scenario file (YAML)")->required();
  validate->add_option("--set", validate_sets, "override KEY=VALUE (repeatable)");

  auto* services = app.add_subcommand("services", "list the services and their ports");

  cosim::BenchRequest bench_rq;
  auto* bench = app.add_subcommand("bench", "measure DDS round trips and lock-step step rates");
  bench->add_option("--steps", bench_rq.steps, "steps per lock-step loop")->capture_default_str();
  bench->add_option("--pings", bench_rq.pings, "pings per vendor pair")->capture_default_str();
  bench->add_option("--scenario", bench_rq.scenario, "loop scenario (default bench_loop.yaml)");
  bench->add_option("--out", bench_rq.out_dir, "scratch directory");
  bench->add_option("--sweep-runs", bench_rq.sweep_runs,
                    "instead: sweep throughput, N short runs at 1, 2 and 4 jobs (runs/min)");
  bench->add_flag("--inproc", bench_rq.inproc,
                  "instead: steps/s of cosim run --inproc against Cyclone processes (the loop, "
                  "and cmg_initial_state or --scenario with recording on)");
  bench->add_flag("--event-ports", bench_rq.event_ports,
                  "instead: a TendonPlan's one-way time across DDS, and the cost per step of an "
                  "idle event port (the tendon move with the planner as its own process)");
  bench->add_flag("--security", bench_rq.security,
                  "instead: the CMG initial-state case with DDS-Security on against off, per "
                  "vendor");

  cosim::SwapCommand swap_cmd;
  auto* swap = app.add_subcommand(
      "swap", "ask a running orchestrator to make another instance of a role active");
  swap->add_option("run", swap_cmd.run, "the run directory (its run.json) or the run id")
      ->required();
  swap->add_option("--role", swap_cmd.role, "the role to swap")->capture_default_str();
  swap->add_option("--to", swap_cmd.to, "the instance (participant name) to make active")
      ->required();
  auto* at_step =
      swap->add_option("--at-step", swap_cmd.at_step, "first step under the new instance")
          ->check(at_least(0));
  swap->add_option("--at-time", swap_cmd.at_time,
                   "or a simulated time (first step starting at or after it), e.g. 1s")
      ->excludes(at_step);
  swap->add_flag("--strict", swap_cmd.strict,
                 "refuse the swap when the state cannot be handed over (different service, or "
                 "a service that exports none)");
  swap->add_option("--domain", swap_cmd.domain, "DDS domain (when RUN is a run id)")
      ->capture_default_str();
  swap->add_option("--dds", swap_cmd.dds, "DDS vendor to ask with (when RUN is a run id)")
      ->check(CLI::IsMember({"fast", "cyclone"}))
      ->capture_default_str();
  swap->add_option("--security", swap_cmd.security_dir,
                   "DDS-Security directory of the run (default: the run's, from run.json)");
  swap->add_option("--timeout", swap_cmd.timeout_s, "seconds to wait for the answer")
      ->check(at_least(1))
      ->capture_default_str();

  // Read-only looks into a live run (what `ros2 topic list / hz / echo` give).
  auto add_live_run = [](CLI::App* cmd, cosim::LiveRunArgs& target) {
    cmd->add_option("run", target.run, "the run directory (its run.json) or the run id")
        ->required();
    cmd->add_option("--domain", target.domain, "DDS domain (when RUN is a run id)")
        ->capture_default_str();
    cmd->add_option("--dds", target.dds, "DDS vendor to listen with (when RUN is a run id)")
        ->check(CLI::IsMember({"fast", "cyclone"}))
        ->capture_default_str();
    cmd->add_option("--timeout", target.timeout_s, "seconds to wait for the run to answer")
        ->check(at_least(1))
        ->capture_default_str();
  };
  cosim::InspectCommand inspect_cmd;
  auto* inspect = app.add_subcommand(
      "inspect",
      "list a live run's participants, signals, sample rates, current step and steps/s "
      "(read-only)");
  add_live_run(inspect, inspect_cmd.target);
  inspect->add_option("--watch", inspect_cmd.watch, "how long to measure the rates over")
      ->capture_default_str();
  cosim::EchoCommand echo_cmd;
  auto* echo = app.add_subcommand(
      "echo", "print a live run's samples of one signal as the recorder's CSV rows (read-only)");
  add_live_run(echo, echo_cmd.target);
  echo->add_option("signal", echo_cmd.signal, "PARTICIPANT.PORT, e.g. plant.state")->required();
  echo->add_option("--count", echo_cmd.count, "stop after N samples (default: until the run ends)")
      ->check(at_least(1));
  echo->add_option("--for", echo_cmd.duration,
                   "stop this long after the signal's writer is matched, e.g. 2s");
  echo->add_flag("--no-header", echo_cmd.no_header, "rows only");

  cosim::SweepRequest sweep_rq;
  auto* sweep = app.add_subcommand(
      "sweep",
      "run a scenario over a grid of values and seeds (or bisect a boundary), each point a "
      "co-simulation of its own; results.csv, a summary, a plot");
  sweep->add_option("scenario", sweep_rq.scenario_path, "scenario file (YAML)")->required();
  sweep->add_option("--grid", sweep_rq.grids,
                    "KEY=V1,V2,... (repeatable: the grids are crossed), e.g. "
                    "--grid actuator.delay=10ms,12.5ms,15ms");
  sweep->add_option("--seeds", sweep_rq.seeds, "run every point with seeds 1..N")
      ->check(at_least(1));
  sweep->add_option("--seed-list", sweep_rq.seed_list, "or with these seeds, e.g. 1,5,9")
      ->check(CLI::Validator(
          [](std::string& v) { return v.empty() ? std::string("is empty") : std::string(); }, ""));
  sweep->add_option("--set", sweep_rq.sets, "override KEY=VALUE in every run (repeatable)");
  sweep->add_option("--jobs", sweep_rq.jobs, "runs at a time (default: the machine's cores)")
      ->check(at_least(1));
  sweep
      ->add_option("--dds", sweep_rq.dds,
                   "DDS vendor of the runs: fast | cyclone | mixed, or inproc (each run's "
                   "participants as threads of its cosim process: cosim run --inproc)")
      ->check(CLI::IsMember({"fast", "cyclone", "mixed", "inproc"}))
      ->capture_default_str();
  sweep->add_option("--out", sweep_rq.out_dir, "sweep directory (results.csv, runs/)")->required();
  sweep->add_option("--plot", sweep_rq.plot,
                    "METRIC[:KEY]: PNG of a results.csv column against a grid key");
  sweep->add_option("--bisect", sweep_rq.bisect,
                    "KEY=LO:HI: the smallest KEY in [LO, HI] at which --until holds");
  sweep->add_option("--tol", sweep_rq.tol, "bisection tolerance, in KEY's units (e.g. 0.5ms)");
  sweep->add_option("--until", sweep_rq.until,
                    "'METRIC OP VALUE', e.g. 'metrics.envelope_ratio > 1' (OP: > >= < <=)");
  sweep->add_flag("--quiet", sweep_rq.quiet, "no progress lines");

  cosim::LatencyRequest latency_rq;
  auto* latency = app.add_subcommand(
      "latency",
      "DDS latency between two hosts of a scenario's hosts: (one way = round trip / 2), "
      "written as a distribution a channel's empirical jitter reads");
  std::vector<std::string> between;
  latency->add_option("--between", between, "HOST_A HOST_B: names of the scenario's hosts")
      ->expected(2)
      ->required();
  latency->add_option("--scenario", latency_rq.scenario_path,
                      "scenario whose hosts: are used (default cmg_multihost.yaml)");
  latency->add_option("--dds", latency_rq.dds, "DDS vendor of both ends")
      ->check(CLI::IsMember({"fast", "cyclone"}))
      ->capture_default_str();
  latency->add_option("--count", latency_rq.count, "round trips")->capture_default_str();
  latency
      ->add_option("--size", latency_rq.size,
                   "bytes per sample: 64 (the fixed fields) to 1048576; a plan or a camera "
                   "frame is bigger than a state")
      ->capture_default_str();
  latency->add_option("--out", latency_rq.out_file, "distribution file (delay_us rows)")
      ->required();

  cosim::StudyOptions study_opts;
  std::string study_name;
  auto* study = app.add_subcommand(
      "study", "reproduce a report table or run a study from real co-simulations");
  study
      ->add_option("name", study_name,
                   "table1 (CMG Table I), table2 (CMG Table II), delay (sensor delay study), "
                   "energy (time + energy k_bar sweep, PNG), polar (polar law trajectories, PNG), "
                   "tendon_move (two-phase tendon arm moves, figure 6-8, PNG), channels "
                   "(fractional delays, jitter and loss in both reports' loops, PNG), "
                   "limit_cycle (CMG limit cycle vs sensor delay 0-50 ms, limits off/on, jitter, "
                   "loss; a sweep preset, PNG), delay_margin (tendon LQR delay boundary by "
                   "bisection vs the analytic margins, positions, jitter; PNG)")
      ->required()
      ->check(CLI::IsMember({"table1", "table2", "delay", "energy", "polar", "tendon_move",
                             "channels", "limit_cycle", "delay_margin"}));
  study->add_option("--out", study_opts.out_dir, "directory for the runs and results")
      ->capture_default_str();
  study
      ->add_option("--dds", study_opts.dds,
                   "DDS vendor of the runs, or inproc (cosim run --inproc)")
      ->check(CLI::IsMember({"fast", "cyclone", "mixed", "inproc"}))
      ->capture_default_str();
  study->add_option(
      "--jobs", study_opts.jobs,
      "runs at a time in limit_cycle and delay_margin (default: the machine's cores)");

  cosim::PlotRequest plot_rq;
  auto* plot = app.add_subcommand(
      "plot",
      "PNG of a run's recorded fields against time, one panel per field, with its events "
      "(swaps, failovers, saturation, phase switches) as vertical lines");
  plot->add_option("run", plot_rq.run_dir, "the run directory")->required();
  plot->add_option("fields", plot_rq.fields,
                   "SIGNAL.FIELD (e.g. plant.state.theta_x) or SIGNAL (all its fields); "
                   "default: the plant's state");
  plot->add_option("--out", plot_rq.out,
                   "the PNG, or a directory for DIR/plot.png (default RUN_DIR/plot.png)");

  cosim::ReplayRequest replay_rq;
  auto* replay = app.add_subcommand(
      "replay",
      "run one participant live against the recorded outputs of all the others (open loop), "
      "in lock step; report the first step where its outputs depart from the recording");
  replay->add_option("run", replay_rq.run_dir, "the recorded run directory")->required();
  replay
      ->add_option("--replace", replay_rq.replace,
                   "ROLE=SERVICE (e.g. controller=cmg_time_energy) or ROLE={YAML mapping of "
                   "participant keys over the recorded ones} (e.g. 'controller={service: "
                   "cmg_time_energy, k_bar: 0.2}')")
      ->required();
  replay->add_option("--out", replay_rq.out_dir,
                     "the replay's run directory (default RUN_DIR-replay-ROLE)");
  replay->add_option("--dds", replay_rq.dds, "DDS vendor (default: the recorded run's)")
      ->check(CLI::IsMember({"fast", "cyclone", "mixed"}));

  cosim::KillCommand kill_cmd;
  auto* kill = app.add_subcommand(
      "kill",
      "signal one participant process of one run (its command line is checked for the run id "
      "first; other runs' processes are never hit)");
  kill->add_option("run", kill_cmd.run, "the run directory (its run.json) or the run id")
      ->required();
  kill->add_option("--participant", kill_cmd.participant, "the participant's name")->required();
  kill->add_option("--signal", kill_cmd.signal,
                   "TERM, KILL, STOP, CONT, INT, HUP, USR1, USR2 or a number")
      ->capture_default_str();

  cosim::PkiRequest pki_rq;
  std::vector<std::string> pki_sets;
  auto* pki = app.add_subcommand(
      "pki", "DDS-Security for secured runs: a CA, identities and signed documents");
  pki->require_subcommand(1);
  auto* pki_init = pki->add_subcommand(
      "init",
      "make (or complete) DIR for a scenario: a CA, one identity per participant and for the "
      "orchestrator and cosim swap, the governance and each identity's permissions from the "
      "wiring, all signed; existing identities are kept");
  pki_init->add_option("dir", pki_rq.dir, "the security directory")->required();
  pki_init->add_option("--scenario", pki_rq.scenario_path, "scenario file (YAML)")->required();
  pki_init->add_option("--set", pki_sets, "override KEY=VALUE (repeatable)");
  pki_init->add_option("--days", pki_rq.days, "validity of the certificates and permissions")
      ->capture_default_str();

  if (const auto stop = cosim::parse_command_line(app, argc, argv, cosim::kRunBadInput))
    return *stop;

  auto overrides = [](const std::vector<std::string>& sets) {
    std::vector<cosim::Override> out;
    for (const auto& s : sets) out.push_back(cosim::parse_override(s));
    return out;
  };
  try {
    if (*run) {
      run_rq.overrides = overrides(run_sets);
      return cosim::execute_run(run_rq);
    }
    if (*orch) {
      orch_rq.overrides = overrides(orch_sets);
      return cosim::execute_run(orch_rq);
    }
    if (*validate) {
      const auto validate_overrides = overrides(validate_sets);
      const auto sc = cosim::load_scenario_file(validate_path, validate_overrides);
      const auto graph = cosim::StepGraph::build(sc);
      cosim::check_participant_set_ups(sc, validate_overrides);
      if (!sc.security_dir.empty()) {
        // The vendors the scenario itself fixes (`dds:`); --dds decides the others at run time.
        std::vector<std::string> fixed;
        for (const auto& p : sc.participants) fixed.push_back(p.dds);
        if (const auto why = cosim::secured_mixed_vendors(sc, fixed)) {
          std::fprintf(stderr, "error: security: %s\n", why->c_str());
          return cosim::kRunBadInput;
        }
      }
      std::printf("%s: ok: %zu participants, %lld steps of %lld ns; step order:", sc.name.c_str(),
                  sc.participants.size(), static_cast<long long>(sc.steps),
                  static_cast<long long>(sc.step_ns));
      for (const auto& n : graph.order()) std::printf(" %s", n.c_str());
      std::printf("\n");
      return 0;
    }
    if (*services) {
      for (const auto& s : cosim::service_catalog()) {
        std::printf("%-18s %s\n", s.name.c_str(), s.description.c_str());
        for (const auto& i : s.inputs)
          std::printf("    in  %-12s %s%s\n", i.name.c_str(), cosim::type_name(i.type),
                      i.required ? "" : " (optional)");
        for (const auto& o : s.outputs)
          std::printf("    out %-12s %s\n", o.name.c_str(), cosim::type_name(o.type));
        for (const auto& k : s.settings)
          std::printf("    set %-14s %s\n", k.key.c_str(), k.help.c_str());
      }
      return 0;
    }
    if (*bench) {
      if (bench_rq.inproc) return cosim::run_inproc_bench(bench_rq);
      if (bench_rq.event_ports) return cosim::run_event_port_bench(bench_rq);
      if (bench_rq.security) return cosim::run_security_bench(bench_rq);
      return bench_rq.sweep_runs > 0 ? cosim::run_sweep_bench(bench_rq)
                                     : cosim::run_bench(bench_rq);
    }
    if (*pki_init) {
      pki_rq.overrides = overrides(pki_sets);
      return cosim::run_pki_init(pki_rq);
    }
    if (*swap) return cosim::run_swap_command(swap_cmd);
    if (*inspect) return cosim::run_inspect_command(inspect_cmd);
    if (*echo) return cosim::run_echo_command(echo_cmd);
    if (*plot) return cosim::run_plot_command(plot_rq);
    if (*replay) return cosim::run_replay_command(replay_rq);
    if (*kill) return cosim::run_kill_command(kill_cmd);
    if (*sweep) return cosim::run_sweep(sweep_rq);
    if (*latency) {
      latency_rq.host_a = between.at(0);
      latency_rq.host_b = between.at(1);
      return cosim::run_latency(latency_rq);
    }
    if (*study) {
      if (study_name == "table1") return cosim::cmg_table1_study(study_opts);
      if (study_name == "table2") return cosim::cmg_table2_study(study_opts);
      if (study_name == "delay") return cosim::cmg_delay_study(study_opts);
      if (study_name == "energy") return cosim::cmg_energy_study(study_opts);
      if (study_name == "polar") return cosim::cmg_polar_study(study_opts);
      if (study_name == "tendon_move") return cosim::tendon_move_study(study_opts);
      if (study_name == "channels") return cosim::channel_study(study_opts);
      if (study_name == "limit_cycle") return cosim::cmg_limit_cycle_study(study_opts);
      if (study_name == "delay_margin") return cosim::tendon_delay_margin_study(study_opts);
    }
  } catch (const cosim::ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return cosim::kRunBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

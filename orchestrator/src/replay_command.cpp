#include "cosim/orchestrator/replay_command.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cosim/core/duration.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/service_catalog.hpp"
#include "cosim/core/step_graph.hpp"
#include "cosim/orchestrator/plot_command.hpp"
#include "cosim/orchestrator/set_up_check.hpp"
#include "cosim/orchestrator/shell_command.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

// Bad input: exit 2 with the message.
class ReplayInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const std::set<std::string> kCommonKeys = {"service", "role",     "inputs",     "dds", "standby",
                                           "shadow",  "on_fault", "after_swap", "host"};

// A recorded CSV as text cells: the bytes are what is compared.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

TextTable read_text_table(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  TextTable t;
  std::string line;
  if (std::getline(in, line)) t.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(split(line));
  return t;
}

void write_text_table(const fs::path& p, const TextTable& t) {
  std::ofstream out(p);
  auto row = [&](const std::vector<std::string>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << r[i];
    out << "\n";
  };
  row(t.header);
  for (const auto& r : t.rows) row(r);
  if (!out.flush()) throw std::runtime_error("cannot write " + p.string());
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The recorded run: its resolved scenario and manifest.
struct Recording {
  fs::path dir;
  Scenario sc;
  nlohmann::json manifest;
  StepIndex steps = 0;
};

Recording load_recording(const std::string& run_dir) {
  Recording r;
  r.dir = fs::absolute(run_dir).lexically_normal();
  if (!fs::is_directory(r.dir)) throw ReplayInputError("no such run directory: " + run_dir);
  std::ifstream in(r.dir / "manifest.json");
  if (!in)
    throw ReplayInputError(run_dir +
                           " has no manifest.json: not a run directory, or its run is still going");
  try {
    r.manifest = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw ReplayInputError((r.dir / "manifest.json").string() + ": " + e.what());
  }
  if (!fs::exists(r.dir / "scenario.yaml"))
    throw ReplayInputError(run_dir + " has no scenario.yaml (the resolved scenario of the run)");
  r.sc = load_scenario_file((r.dir / "scenario.yaml").string());
  r.steps = r.manifest.value("steps", StepIndex{0});
  if (r.steps <= 0) throw ReplayInputError(run_dir + ": the recorded run completed no step");
  return r;
}

// The active instance of a role at each step: its first non-standby member, then whoever a
// swap or failover event of the manifest made active, from that event's step on.
std::string active_at(const Recording& r, const std::string& role, StepIndex k) {
  std::string active;
  for (const auto* m : r.sc.members_of(role))
    if (!m->standby) {
      active = m->name;
      break;
    }
  for (const auto& e : r.manifest.value("events", nlohmann::json::array())) {
    const std::string kind = e.value("kind", "");
    if ((kind == "swap" || kind == "failover") && e.value("role", "") == role &&
        e.value("step", StepIndex{-1}) <= k)
      active = e.value("to", active);
  }
  return active;
}

// The consumed samples of `role`'s signal PORT as one table (header without `shadow`): per step
// the row of the instance active at that step. Nothing when no instance's signal is recorded.
std::optional<TextTable> consumed_signal(const Recording& r, const std::string& role,
                                         const std::string& port) {
  const auto members = r.sc.members_of(role);
  if (members.size() == 1) {
    const fs::path p = r.dir / (members.front()->name + "." + port + ".csv");
    if (!fs::exists(p)) return std::nullopt;
    return read_text_table(p);
  }
  std::map<std::string, std::map<std::string, std::vector<std::string>>> by_instance;
  std::vector<std::string> header;
  for (const auto* m : members) {
    const fs::path p = r.dir / (m->name + "." + port + ".csv");
    if (!fs::exists(p)) continue;
    TextTable t = read_text_table(p);
    if (t.header.empty() || t.header.back() != "shadow")
      throw std::runtime_error(p.string() + ": expected a last column `shadow`");
    header.assign(t.header.begin(), t.header.end() - 1);
    for (auto& row : t.rows) {
      const std::string shadow = row.back();
      row.pop_back();
      if (shadow == "0") by_instance[m->name][row.at(0)] = row;
    }
  }
  if (header.empty()) return std::nullopt;
  TextTable out;
  out.header = header;
  for (StepIndex k = 0; k < r.steps; ++k) {
    const std::string who = active_at(r, role, k);
    const auto& rows = by_instance[who];
    const auto it = rows.find(std::to_string(k));
    if (it == rows.end())
      throw ReplayInputError("the recording has no consumed sample of role '" + role + "' (" + who +
                             "." + port + ") at step " + std::to_string(k));
    out.rows.push_back(it->second);
  }
  return out;
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << n;
  return std::string(out.c_str()) + "\n";
}

struct Plan {
  std::string role;
  std::string live;  // the participant run live
  std::string service;
  std::vector<std::string> dropped_settings;
  std::vector<std::string> sources;  // participants replayed from the recording
  std::vector<std::string> outputs;  // the live participant's signals (LIVE.PORT)
  YAML::Node scenario;
};

Plan make_plan(const Recording& r, const std::string& replace, const fs::path& out_dir) {
  Plan plan;
  const auto eq = replace.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == replace.size())
    throw ReplayInputError("--replace " + replace +
                           ": expected ROLE=SERVICE or ROLE={service: S, KEY: VALUE, ...}");
  plan.role = replace.substr(0, eq);
  const auto members = r.sc.members_of(plan.role);
  if (members.empty()) {
    std::set<std::string> roles;
    for (const auto& p : r.sc.participants)
      if (!find_service(p.service) || !find_service(p.service)->records_signals)
        roles.insert(p.role);
    std::string list;
    for (const auto& x : roles) list += (list.empty() ? "" : ", ") + x;
    throw ReplayInputError("--replace: the recorded run has no role '" + plan.role +
                           "' (roles: " + list + ")");
  }
  const ParticipantSpec* live = nullptr;
  for (const auto* m : members)
    if (!m->standby) live = m;
  if (!live) live = members.front();
  // The first non-standby instance (members_of is in scenario order).
  for (const auto* m : members)
    if (!m->standby) {
      live = m;
      break;
    }
  plan.live = live->name;
  if (find_service(live->service)->records_signals)
    throw ReplayInputError("--replace: '" + plan.role +
                           "' is a recorder; replay replaces a "
                           "participant whose outputs are recorded");

  YAML::Node value;
  try {
    value = YAML::Load(replace.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ReplayInputError("--replace " + replace + ": not YAML: " + e.msg);
  }
  YAML::Node spec = YAML::Clone(r.sc.root["participants"][live->name]);
  for (const char* k : {"standby", "shadow", "on_fault", "after_swap", "host"}) spec.remove(k);
  // A Python participant's script is relative to the recorded scenario's file (its manifest's
  // scenario_file), not to the run directory nor to replay.yaml in --out: made absolute.
  if (spec["script"] && spec["script"].IsScalar()) {
    const fs::path script = spec["script"].as<std::string>();
    const fs::path origin = r.manifest.value("scenario_file", std::string());
    if (script.is_relative() && !origin.empty()) {
      const fs::path resolved = (fs::absolute(origin).parent_path() / script).lexically_normal();
      if (fs::exists(resolved)) spec["script"] = resolved.string();
    }
  }
  if (value.IsScalar()) {
    spec["service"] = value.as<std::string>();
  } else if (value.IsMap()) {
    for (const auto& kv : value) spec[kv.first.as<std::string>()] = kv.second;
  } else {
    throw ReplayInputError("--replace " + replace +
                           ": the value is a service name or a mapping of participant keys");
  }
  plan.service = spec["service"].as<std::string>("");
  const ServiceSpec* svc = find_service(plan.service);
  if (!svc)
    throw ReplayInputError("--replace: unknown service '" + plan.service +
                           "' (known: " + known_services() + ")");
  if (svc->records_signals || plan.service == "replay_source")
    throw ReplayInputError("--replace: " + plan.service + " cannot be the replayed participant");
  if (plan.service != live->service) {
    // Keys of the recorded service that the new one does not take (unless the fragment gave
    // them): dropped, and said.
    std::set<std::string> given;
    if (value.IsMap())
      for (const auto& kv : value) given.insert(kv.first.as<std::string>());
    std::vector<std::string> keys;
    for (const auto& kv : spec) keys.push_back(kv.first.as<std::string>());
    for (const auto& k : keys) {
      if (kCommonKeys.count(k) || given.count(k)) continue;
      if (std::none_of(svc->settings.begin(), svc->settings.end(),
                       [&](const SettingSpec& s) { return s.key == k; })) {
        spec.remove(k);
        plan.dropped_settings.push_back(k);
      }
    }
  }

  YAML::Node sc;
  const std::string name = r.sc.name.substr(0, kMaxScenarioNameLength - 7) + "_replay";
  sc["name"] = name;
  sc["description"] = "replay of " + r.dir.string() + ": " + plan.role + " live as " +
                      plan.service + ", every other participant from the recording";
  sc["step"] = std::to_string(r.sc.step_ns) + "ns";
  sc["duration"] = std::to_string(r.steps * r.sc.step_ns) + "ns";
  sc["seed"] = r.sc.seed;
  if (r.sc.root["metrics"]) sc["metrics"] = YAML::Clone(r.sc.root["metrics"]);
  YAML::Node parts;
  const fs::path sources_dir = out_dir / "replay_sources";
  std::string recorder_name;
  // Which recorded signals a source publishes: LIVE's inputs must be among them.
  std::set<std::string> available;
  for (const auto& p : r.sc.participants) {
    const ServiceSpec* ps = find_service(p.service);
    if (ps->records_signals) {
      if (recorder_name.empty()) recorder_name = p.name;
      continue;
    }
    if (p.name == live->name) {
      parts[p.name] = spec;
      continue;
    }
    if (p.role == plan.role) continue;  // the replaced role's other instances
    const auto role_members = r.sc.members_of(p.role);
    if (role_members.size() > 1 && role_members.front() != &p) continue;  // one per role
    YAML::Node src;
    src["service"] = "replay_source";
    if (p.role != p.name) src["role"] = p.role;
    YAML::Node outs, files;
    for (const auto& o : outputs_of(*ps, p.settings)) {
      fs::path file = r.dir / (p.name + "." + o.name + ".csv");
      if (role_members.size() > 1) {
        const auto merged = consumed_signal(r, p.role, o.name);
        if (!merged) continue;
        fs::create_directories(sources_dir);
        file = sources_dir / (p.role + "." + o.name + ".csv");
        write_text_table(file, *merged);
      } else if (!fs::exists(file)) {
        continue;
      }
      outs[o.name] = type_name(o.type);
      files[o.name] = file.string();
      available.insert(p.name + "." + o.name);
    }
    if (outs.size() == 0) continue;
    src["outputs"] = outs;
    src["files"] = files;
    parts[p.name] = src;
    plan.sources.push_back(p.name);
  }
  for (const auto& w : live->inputs) {
    if (available.count(w.signal())) continue;
    throw ReplayInputError("the recording in " + r.dir.string() + " holds no " + w.signal() +
                           ", which '" + live->name + "' reads as its input '" + w.input +
                           "': record it (the recorder's `record:` list, or no list: "
                           "everything) and run again");
  }
  if (svc->sample_lags)
    for (const auto& i : svc->inputs) {
      Settings s(spec, "--replace", "participant '" + live->name + "'");
      if (live->find_input(i.name) && !svc->sample_lags(s, i.name, r.sc).empty())
        throw ReplayInputError("'" + live->name + "' samples its input '" + i.name +
                               "' between steps (a delay that is not a whole number of steps); "
                               "the recording holds one value per step");
    }
  YAML::Node rec;
  rec["service"] = "recorder";
  parts[recorder_name.empty() ? "recorder" : recorder_name] = rec;
  sc["participants"] = parts;
  plan.scenario = sc;
  Settings live_settings(spec, "--replace", "participant '" + live->name + "'");
  for (const auto& o : outputs_of(*svc, live_settings))
    plan.outputs.push_back(live->name + "." + o.name);
  return plan;
}

std::string fmt_t(StepIndex k, SimTimeNs step_ns) { return format_seconds(k * step_ns); }

struct FieldDiff {
  std::string field;
  StepIndex first = -1;
  std::string recorded, replayed;
  double max_abs = 0;
  StepIndex max_step = -1;
  long long differing = 0;
};

struct SignalDiff {
  std::string signal;
  bool compared = false;
  bool identical_bytes = false;
  std::string note;
  StepIndex first = -1;
  std::vector<FieldDiff> fields;
  fs::path recorded_csv;
};

SignalDiff compare_signal(const Recording& r, const Plan& plan, const std::string& signal,
                          const fs::path& out_dir) {
  SignalDiff d;
  d.signal = signal;
  const std::string port = signal.substr(signal.find('.') + 1);
  const fs::path replayed = out_dir / (signal + ".csv");
  const auto recorded = consumed_signal(r, plan.role, port);
  if (!recorded) {
    d.note = "not recorded in " + r.dir.string() + ": not compared";
    return d;
  }
  if (!fs::exists(replayed)) {
    d.note = "not recorded by the replay: not compared";
    return d;
  }
  d.compared = true;
  if (r.sc.members_of(plan.role).size() == 1) {
    d.recorded_csv = r.dir / (signal + ".csv");
    d.identical_bytes = read_file(d.recorded_csv) == read_file(replayed);
  } else {
    d.recorded_csv = out_dir / "replay_sources" / ("recorded." + signal + ".csv");
    fs::create_directories(d.recorded_csv.parent_path());
    write_text_table(d.recorded_csv, *recorded);
    d.identical_bytes = read_file(d.recorded_csv) == read_file(replayed);
  }
  const TextTable now = read_text_table(replayed);
  if (now.header != recorded->header) {
    d.note = "fields differ: recorded " + std::to_string(recorded->header.size() - 2) +
             ", replayed " + std::to_string(now.header.size() - 2);
    d.first = 0;
    return d;
  }
  for (std::size_t c = 2; c < now.header.size(); ++c) {
    FieldDiff f;
    f.field = now.header[c];
    const std::size_t n = std::min(now.rows.size(), recorded->rows.size());
    for (std::size_t k = 0; k < n; ++k) {
      const std::string& a = recorded->rows[k].at(c);
      const std::string& b = now.rows[k].at(c);
      if (a == b) continue;
      ++f.differing;
      if (f.first < 0) {
        f.first = static_cast<StepIndex>(k);
        f.recorded = a;
        f.replayed = b;
      }
      const double x = std::fabs(std::strtod(a.c_str(), nullptr) - std::strtod(b.c_str(), nullptr));
      if (!(x <= f.max_abs)) {  // NaN counts as the largest
        f.max_abs = x;
        f.max_step = static_cast<StepIndex>(k);
      }
    }
    if (f.first >= 0 && (d.first < 0 || f.first < d.first)) d.first = f.first;
    d.fields.push_back(f);
  }
  if (now.rows.size() != recorded->rows.size()) {
    d.note = "rows: recorded " + std::to_string(recorded->rows.size()) + ", replayed " +
             std::to_string(now.rows.size());
    const auto k = static_cast<StepIndex>(std::min(now.rows.size(), recorded->rows.size()));
    if (d.first < 0 || k < d.first) d.first = k;
  }
  return d;
}

}  // namespace

int run_replay_command(const ReplayRequest& rq) {
  try {
    const Recording r = load_recording(rq.run_dir);
    const std::string role = rq.replace.substr(0, rq.replace.find('='));
    const fs::path out =
        fs::absolute(rq.out_dir.empty() ? r.dir.string() + "-replay-" + role : rq.out_dir)
            .lexically_normal();
    if (out == r.dir) throw ReplayInputError("--out is the recorded run's own directory");
    fs::create_directories(out);
    const Plan plan = make_plan(r, rq.replace, out);
    const fs::path scenario_file = out / "replay.yaml";
    {
      std::ofstream f(scenario_file);
      f << "# Generated by cosim replay: " << plan.live << " live, " << plan.sources.size()
        << " participants from the recording " << r.dir.string() << "\n"
        << yaml_text(plan.scenario);
      if (!f.flush()) throw std::runtime_error("cannot write " + scenario_file.string());
    }
    try {
      // As `cosim run` would check it: wiring and types, then what the live participant's own
      // set-up refuses (a setting of --replace out of range), before anything is printed.
      const Scenario replay = load_scenario_file(scenario_file.string());
      StepGraph::build(replay);
      check_participant_set_ups(replay, {});
    } catch (const ScenarioError& e) {
      fs::remove(scenario_file);  // ours, and of no use
      throw ReplayInputError("--replace " + rq.replace +
                             ": the replay scenario is refused: " + e.what());
    }
    const std::string dds =
        !rq.dds.empty() ? rq.dds : r.manifest.value("dds", std::string("cyclone"));
    std::printf("replay of %s (%s, %lld steps of %s s)\n", r.dir.c_str(), r.sc.name.c_str(),
                static_cast<long long>(r.steps), format_seconds(r.sc.step_ns).c_str());
    std::string srcs;
    for (const auto& s : plan.sources) srcs += (srcs.empty() ? "" : ", ") + s;
    std::printf("live         %s (role %s) as %s\n", plan.live.c_str(), plan.role.c_str(),
                plan.service.c_str());
    if (!plan.dropped_settings.empty()) {
      std::string d;
      for (const auto& k : plan.dropped_settings) d += (d.empty() ? "" : ", ") + k;
      std::printf("dropped      %s (settings of the recorded service that %s does not take)\n",
                  d.c_str(), plan.service.c_str());
    }
    std::printf("recorded     %s\n", srcs.c_str());
    std::printf(
        "open loop    the recorded outputs do not react to the live participant: a departure "
        "is where it\n             first computes something else, not what the loop would "
        "have done after\n");
    std::fflush(stdout);
    const std::string cmd = shell_quoted(executable_dir() + "/cosim") + " run " +
                            shell_quoted(scenario_file.string()) + " --quiet --dds " + dds +
                            " --out " + shell_quoted(out.string());
    const ShellResult run = run_shell(cmd);
    if (run.exit_code != 0) {
      std::fprintf(stderr, "error: the replay run failed (exit %d):\n%s", run.exit_code,
                   run.output.c_str());
      return 1;
    }

    nlohmann::json report = {{"recording", r.dir.string()}, {"replay", out.string()},
                             {"live", plan.live},           {"role", plan.role},
                             {"service", plan.service},     {"steps", r.steps},
                             {"open_loop", true},           {"signals", nlohmann::json::array()}};
    std::vector<PlotPanel> panels;
    std::vector<PlotMark> marks;
    StepIndex first = -1;
    for (const auto& signal : plan.outputs) {
      const SignalDiff d = compare_signal(r, plan, signal, out);
      nlohmann::json js = {{"signal", signal}, {"compared", d.compared}};
      std::printf("\n%s: ", signal.c_str());
      if (!d.compared) {
        std::printf("%s\n", d.note.c_str());
        js["note"] = d.note;
        report["signals"].push_back(js);
        continue;
      }
      js["byte_identical"] = d.identical_bytes;
      js["first_departure_step"] = d.first < 0 ? nlohmann::json() : nlohmann::json(d.first);
      if (d.first < 0) {
        std::printf("no departure in %lld steps%s\n", static_cast<long long>(r.steps),
                    d.identical_bytes ? "; byte-identical to the recording" : "");
      } else {
        std::printf("departs at step %lld (t = %s s)%s%s\n", static_cast<long long>(d.first),
                    fmt_t(d.first, r.sc.step_ns).c_str(), d.note.empty() ? "" : "; ",
                    d.note.c_str());
        std::printf("  %-12s %10s %10s %24s %24s %12s %8s %10s\n", "field", "first step", "t (s)",
                    "recorded", "replayed", "max |diff|", "at step", "differing");
        for (const auto& f : d.fields) {
          if (f.first < 0) {
            std::printf("  %-12s %10s\n", f.field.c_str(), "same");
            continue;
          }
          std::printf("  %-12s %10lld %10s %24s %24s %12.4g %8lld %10lld\n", f.field.c_str(),
                      static_cast<long long>(f.first), fmt_t(f.first, r.sc.step_ns).c_str(),
                      f.recorded.c_str(), f.replayed.c_str(), f.max_abs,
                      static_cast<long long>(f.max_step), f.differing);
        }
        if (first < 0 || d.first < first) first = d.first;
      }
      nlohmann::json jf = nlohmann::json::array();
      for (const auto& f : d.fields) {
        jf.push_back(
            {{"field", f.field},
             {"first_departure_step", f.first < 0 ? nlohmann::json() : nlohmann::json(f.first)},
             {"recorded", f.recorded},
             {"replayed", f.replayed},
             {"max_abs_diff", f.max_abs},
             {"max_abs_diff_step", f.max_step},
             {"steps_differing", f.differing}});
        panels.push_back(
            {signal + "." + f.field,
             {{d.recorded_csv.string(), f.field, "recorded", "lines lw 3 lc rgb '#999999'"},
              {(out / (signal + ".csv")).string(), f.field, "replayed",
               "lines lw 1 lc rgb '#d62728'"}}});
      }
      js["fields"] = jf;
      report["signals"].push_back(js);
    }
    report["first_departure_step"] = first < 0 ? nlohmann::json() : nlohmann::json(first);
    if (first >= 0)
      marks.push_back(
          {to_seconds(first * r.sc.step_ns), "first departure, step " + std::to_string(first)});
    std::string plot_note;
    if (!panels.empty()) {
      const std::string png = (out / "replay.png").string();
      try {
        draw_time_plot(png,
                       "replay of " + r.sc.name + ": " + plan.live + " as " + plan.service +
                           " against the recording (open loop)",
                       panels, marks, to_seconds(r.steps * r.sc.step_ns));
        plot_note = png;
      } catch (const std::exception& e) {
        plot_note = std::string("not drawn: ") + e.what();
      }
    }
    { std::ofstream(out / "replay.json") << report.dump(2) << "\n"; }
    std::printf("\n");
    if (first < 0)
      std::printf("result       no departure: %s reproduces its recorded outputs\n",
                  plan.live.c_str());
    else
      std::printf("result       first departure at step %lld (t = %s s)\n",
                  static_cast<long long>(first), fmt_t(first, r.sc.step_ns).c_str());
    if (!plot_note.empty()) std::printf("plot         %s\n", plot_note.c_str());
    std::printf("replay run   %s (replay.json, replay.yaml)\n", out.c_str());
    return 0;
  } catch (const ReplayInputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace cosim

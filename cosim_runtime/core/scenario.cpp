#include "cosim/core/scenario.hpp"

#include <arpa/inet.h>
#include <yaml-cpp/eventhandler.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "cosim/core/duration.hpp"

namespace cosim {
namespace {

// yaml-cpp would read UTF-16 (it converts after a byte order mark), but the scenario text then
// travels to the participants as a string and stops at the first NUL byte. Only UTF-8 is taken.
void check_utf8(const std::string& text, const std::string& origin) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  if (n >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF)))
    throw ScenarioError(SourceLocation{origin, 1, 1},
                        "not UTF-8: the file starts with a UTF-16 byte order mark (convert it, "
                        "e.g. iconv -f UTF-16 -t UTF-8)");
  int line = 1, column = 1;
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    const std::size_t len = c < 0x80                 ? 1
                            : c >= 0xC2 && c <= 0xDF ? 2
                            : c >= 0xE0 && c <= 0xEF ? 3
                            : c >= 0xF0 && c <= 0xF4 ? 4
                                                     : 0;
    // The second byte's range excludes overlong forms, surrogates and code points past U+10FFFF.
    const unsigned char lo = c == 0xE0 ? 0xA0 : c == 0xF0 ? 0x90 : 0x80;
    const unsigned char hi = c == 0xED ? 0x9F : c == 0xF4 ? 0x8F : 0xBF;
    bool valid = c != 0 && len > 0;
    for (std::size_t k = 1; valid && k < len; ++k) {
      const unsigned char next = i + k < n ? b[i + k] : 0;
      valid = next >= (k == 1 ? lo : 0x80) && next <= (k == 1 ? hi : 0xBF);
    }
    if (!valid) {
      char byte[8];
      std::snprintf(byte, sizeof(byte), "0x%02X", c);
      throw ScenarioError(SourceLocation{origin, line, column},
                          c == 0 ? "not UTF-8: a NUL byte (a UTF-16 or binary file?)"
                                 : std::string("not UTF-8: byte ") + byte +
                                       " does not start a valid UTF-8 character");
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
}

// yaml-cpp's node API keeps the first of two equal keys, ignores every document after the
// first, and throws a bad conversion without a place for a key that is not a scalar. Its parser
// events show all three: one linear pass (aliases are not expanded) refuses them with the place.
class StructureCheck : public YAML::EventHandler {
 public:
  // `origin` is a file (places get line:column) or "--set KEY" (they do not).
  StructureCheck(std::string origin, bool has_lines)
      : origin_(std::move(origin)), has_lines_(has_lines) {}

  void run(const std::string& text) {
    std::stringstream in(text);
    try {
      YAML::Parser parser(in);
      while (parser.HandleNextDocument(*this)) {
      }
    } catch (const YAML::ParserException& e) {
      throw ScenarioError(at(e.mark), "YAML syntax error: " + e.msg);
    }
  }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw ScenarioError(at(mark),
                          "a second YAML document: a scenario is one document (remove the '---' "
                          "and what follows, or merge it into the first)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "null"); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "an alias"); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, nullptr, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark, "a list");
    frames_.emplace_back(false);
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark, "a mapping");
    frames_.emplace_back(true);
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    explicit Frame(bool is_map) : map(is_map) {}
    bool map;
    bool at_key = true;                         // maps: the next node is a key
    std::unordered_map<std::string, int> keys;  // key -> its line
  };

  SourceLocation at(const YAML::Mark& mark) const {
    return has_lines_ ? SourceLocation{origin_, mark.line + 1, mark.column + 1}
                      : SourceLocation{origin_, 0, 0};
  }

  // Every node starts here: `kind` names a non-scalar, `scalar` is a scalar's text.
  void node(const YAML::Mark& mark, const char* kind, const std::string* scalar = nullptr) {
    if (frames_.empty() || !frames_.back().map) return;
    Frame& f = frames_.back();
    f.at_key = !f.at_key;
    if (f.at_key) return;  // this node was a value
    if (!scalar)
      throw ScenarioError(at(mark), std::string("a mapping key must be a name, not ") + kind);
    const auto [it, fresh] = f.keys.emplace(*scalar, mark.line + 1);
    if (!fresh)
      throw ScenarioError(
          at(mark),
          "duplicate key '" + *scalar + "'" +
              (has_lines_ ? " (first at line " + std::to_string(it->second) + ")" : std::string()) +
              ": YAML would keep only one of them");
  }

  std::string origin_;
  bool has_lines_;
  int documents_ = 0;
  std::vector<Frame> frames_;
};

// Names make up run ids, topic names and roster entries, which travel in bounded IDL strings.
void check_plain_name(const SourceLocation& where, const std::string& prefix,
                      const std::string& what, const std::string& value, std::size_t max_length,
                      const std::string& why = "") {
  const auto bad =
      value.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_");
  std::string problem;
  if (value.empty())
    problem = "is empty";
  else if (bad != std::string::npos)
    problem = static_cast<unsigned char>(value[bad]) < 0x80
                  ? "contains '" + value.substr(bad, 1) + "'"
                  : "contains a non-ASCII character";
  else if (value.size() > max_length)
    problem = "has " + std::to_string(value.size()) + " characters";
  else
    return;
  throw ScenarioError(where, prefix + what + " '" + value + "' " + problem + ": a " + what +
                                 " is 1-" + std::to_string(max_length) + " letters, digits or '_'" +
                                 why);
}

const std::set<std::string> kTopLevelKeys = {"name",   "description",  "step",    "duration",
                                             "seed",   "participants", "metrics", "swaps",
                                             "faults", "hosts",        "security"};

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string p;
  while (std::getline(ss, p, '.')) parts.push_back(p);
  return parts;
}

void apply_override(YAML::Node& root, const Override& ov) {
  const SourceLocation where{"--set " + ov.key, 0, 0};
  auto parts = split_dots(ov.key);
  for (const auto& p : parts)
    if (p.empty()) throw ScenarioError(where, "empty key segment in '" + ov.key + "'");
  // Nothing after '=' (an empty shell variable, most likely) would set the key to null, which
  // reads as "not given": the default, silently.
  if (ov.value.find_first_not_of(" \t") == std::string::npos)
    throw ScenarioError(where, "no value after '=' (e.g. --set " + ov.key + "=VALUE)");
  YAML::Node value;
  try {
    value = YAML::Load(ov.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(where, "value '" + ov.value + "' is not valid YAML: " + e.msg);
  }
  StructureCheck(where.origin, false).run(ov.value);
  std::vector<std::string> path;
  if (kTopLevelKeys.count(parts[0])) {
    path = parts;
  } else if (root["participants"].IsMap() && root["participants"][parts[0]].IsDefined()) {
    path.push_back("participants");
    path.insert(path.end(), parts.begin(), parts.end());
    if (parts.size() < 2)
      throw ScenarioError(where, "give a participant setting, e.g. " + parts[0] + ".KEY=VALUE");
  } else {
    std::string known;
    if (root["participants"].IsMap())
      for (const auto& kv : root["participants"]) known += " " + kv.first.as<std::string>();
    throw ScenarioError(where, "'" + parts[0] +
                                   "' is neither a scenario key (step, duration, seed, ...) nor a "
                                   "participant (participants:" +
                                   known + ")");
  }
  // Walk with fresh handles: yaml-cpp nodes are references, so assigning through `cur = next`
  // would overwrite nodes instead of descending.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    YAML::Node next = chain.back()[path[i]];
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[path[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(chain.back()[path[i]]);
    } else if (!next.IsMap()) {
      throw ScenarioError(where, "'" + path[i] + "' is not a mapping, cannot set '" + ov.key + "'");
    }
    chain.push_back(next);
  }
  chain.back()[path.back()] = value;
  register_override_node(chain.back()[path.back()], where.origin);
}

SimTimeNs read_duration(const YAML::Node& root, const char* key, const std::string& origin,
                        bool required) {
  YAML::Node n = root[key];
  if (!n.IsDefined()) {
    if (required)
      throw ScenarioError(location_of(root, origin),
                          std::string("missing '") + key + "' (a duration such as 5ms)");
    return 0;
  }
  if (!n.IsScalar())
    throw ScenarioError(location_of(n, origin), std::string(key) + ": expected a duration");
  try {
    return parse_user_duration(n.Scalar());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(location_of(n, origin), std::string(key) + ": " + e.what());
  }
}

InputWire parse_wire(const std::string& input, const YAML::Node& n, const std::string& origin,
                     const std::string& owner) {
  const SourceLocation where = location_of(n, origin);
  if (!n.IsScalar())
    throw ScenarioError(where, owner + ": input '" + input +
                                   "' must name a signal PARTICIPANT.PORT, e.g. plant.state");
  const std::string s = n.Scalar();
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size() ||
      s.find('.', dot + 1) != std::string::npos)
    throw ScenarioError(where, owner + ": input '" + input + "' = '" + s +
                                   "' must be PARTICIPANT.PORT, e.g. plant.state");
  return InputWire{input, s.substr(0, dot), s.substr(dot + 1), where};
}

// Every role has exactly one active instance; standbys need an active one to stand by for.
void check_roles(const Scenario& sc) {
  for (const auto& p : sc.participants) {
    const auto members = sc.members_of(p.role);
    if (members.front() != &p) continue;  // each role once
    std::vector<const ParticipantSpec*> active;
    for (const auto* m : members)
      if (!m->standby) active.push_back(m);
    if (active.empty())
      throw ScenarioError(members.front()->where, "role '" + p.role +
                                                      "' has only standby instances: mark one "
                                                      "of them active (remove `standby: true`)");
    if (active.size() > 1)
      throw ScenarioError(active[1]->where,
                          "role '" + p.role + "' has two active instances, '" + active[0]->name +
                              "' and '" + active[1]->name +
                              "': give the others `standby: true` (one active per role)");
  }
}

void parse_faults(Scenario& sc, const YAML::Node& n, const std::string& origin) {
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsMap())
    throw ScenarioError(location_of(n, origin),
                        "faults: expected a mapping such as {lease: 1s, policy: failover}");
  const Settings f(n, origin, "faults");
  for (const auto& key : f.keys())
    if (key != "lease" && key != "step_deadline" && key != "policy" && key != "pause_timeout")
      f.fail(key, "is not a faults setting (known: lease, step_deadline, policy, pause_timeout)");
  sc.faults.lease_ns = f.get_duration("lease", sc.faults.lease_ns);
  sc.faults.step_deadline_ns = f.get_duration("step_deadline", sc.faults.step_deadline_ns);
  sc.faults.pause_timeout_ns = f.get_duration("pause_timeout", sc.faults.pause_timeout_ns);
  if (sc.faults.lease_ns <= 0) f.fail("lease", "must be positive");
  if (sc.faults.step_deadline_ns <= 0) f.fail("step_deadline", "must be positive");
  sc.faults.policy = f.get_string("policy", "");
  if (!sc.faults.policy.empty() && sc.faults.policy != "failover" && sc.faults.policy != "abort" &&
      sc.faults.policy != "pause")
    f.fail("policy", "must be failover, abort or pause, got '" + sc.faults.policy + "'");
}

void parse_security(Scenario& sc, const YAML::Node& n, const std::string& origin) {
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsMap())
    throw ScenarioError(location_of(n, origin),
                        "security: expected a mapping {dir: PATH} (PATH made by `cosim pki init`)");
  for (const auto& kv : n)
    if (kv.first.as<std::string>() != "dir")
      throw ScenarioError(
          location_of(kv.first, origin),
          "security: unknown key '" + kv.first.as<std::string>() + "' (known: dir)");
  const YAML::Node dir = n["dir"];
  if (!dir.IsDefined() || !dir.IsScalar() || dir.as<std::string>().empty())
    throw ScenarioError(location_of(n, origin),
                        "security: `dir` is missing: the directory `cosim pki init` made");
  sc.security_dir = dir.as<std::string>();
}

void parse_hosts(Scenario& sc, const YAML::Node& n, const std::string& origin) {
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsMap())
    throw ScenarioError(location_of(n, origin),
                        "hosts: expected a mapping NAME: {address: 10.77.0.2, launch: 'ssh "
                        "user@host'}");
  for (const auto& kv : n) {
    HostSpec h;
    h.name = kv.first.as<std::string>();
    h.where = location_of(kv.first, origin);
    const std::string owner = "host '" + h.name + "'";
    check_plain_name(h.where, owner + ": ", "name", h.name, kMaxNameLength);
    if (!kv.second.IsMap())
      throw ScenarioError(location_of(kv.second, origin),
                          owner + ": expected a mapping such as {address: 10.77.0.2}");
    const Settings s(kv.second, origin, owner);
    for (const auto& key : s.keys())
      if (key != "address" && key != "launch")
        s.fail(key, "is not a host setting (known: address, launch)");
    h.address = s.get_string("address", "");
    in_addr parsed{};
    if (h.address.empty()) throw ScenarioError(h.where, owner + ": missing 'address'");
    if (inet_pton(AF_INET, h.address.c_str(), &parsed) != 1)
      s.fail("address", "must be an IPv4 address such as 10.77.0.2, got '" + h.address + "'");
    h.launch = s.get_string("launch", "");
    for (const auto& other : sc.hosts)
      if (other.address == h.address)
        s.fail("address", "is also host '" + other.name + "''s address");
    sc.hosts.push_back(std::move(h));
  }
}

// A participant's `host:` must name one of `hosts:`.
void check_placement(const Scenario& sc) {
  for (const auto& p : sc.participants) {
    if (p.host.empty() || sc.find_host(p.host)) continue;
    std::string known;
    for (const auto& h : sc.hosts) known += (known.empty() ? "" : ", ") + h.name;
    p.settings.fail("host",
                    "'" + p.host + "' is not in hosts: (" +
                        (known.empty() ? std::string("there are none") : "known: " + known) + ")");
  }
}

void parse_swaps(Scenario& sc, const YAML::Node& n, const std::string& origin) {
  if (!n.IsDefined() || n.IsNull()) return;
  if (!n.IsSequence())
    throw ScenarioError(location_of(n, origin),
                        "swaps: expected a list such as [{at: 1s, role: controller, to: NAME}]");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap())
      throw ScenarioError(location_of(n[i], origin),
                          "swaps[" + std::to_string(i) + "]: expected {at: 1s, role: R, to: NAME}");
    const Settings s(n[i], origin, "swaps[" + std::to_string(i) + "]");
    for (const auto& key : s.keys())
      if (key != "at" && key != "at_step" && key != "role" && key != "to" && key != "strict")
        s.fail(key, "is not a swap setting (known: at, at_step, role, to, strict)");
    ScheduledSwap w;
    w.where = location_of(n[i], origin);
    if (s.has("at") == s.has("at_step"))
      throw ScenarioError(w.where, "swaps[" + std::to_string(i) +
                                       "]: give exactly one of `at` (a time) or `at_step`");
    if (s.has("at")) {
      const SimTimeNs at = s.get_duration("at", 0);
      if (at < 0) s.fail("at", "must not be negative");
      w.at_step = (at + sc.step_ns - 1) / sc.step_ns;  // first step starting at or after `at`
    } else {
      w.at_step = s.get_int("at_step", 0);
    }
    if (w.at_step <= 0 || w.at_step >= sc.steps)
      s.fail(s.has("at") ? "at" : "at_step", "must fall inside the run, after step 0 (steps 1.." +
                                                 std::to_string(sc.steps - 1) + ")");
    w.role = s.get_string("role", "");
    w.to = s.get_string("to", "");
    w.strict = s.get_bool("strict", false);
    const auto members = sc.members_of(w.role);
    if (members.size() < 2)
      s.fail("role", "role '" + w.role + "' has no standby instance to swap to");
    const ParticipantSpec* to = sc.find(w.to);
    if (!to || to->role != w.role)
      s.fail("to", "'" + w.to + "' is not an instance of role '" + w.role + "'");
    sc.swaps.push_back(w);
  }
}

}  // namespace

const InputWire* ParticipantSpec::find_input(const std::string& input) const {
  for (const auto& w : inputs)
    if (w.input == input) return &w;
  return nullptr;
}

const ParticipantSpec* Scenario::find(const std::string& n) const {
  for (const auto& p : participants)
    if (p.name == n) return &p;
  return nullptr;
}

const HostSpec* Scenario::find_host(const std::string& n) const {
  for (const auto& h : hosts)
    if (h.name == n) return &h;
  return nullptr;
}

std::vector<const ParticipantSpec*> Scenario::members_of(const std::string& role) const {
  std::vector<const ParticipantSpec*> out;
  for (const auto& p : participants)
    if (p.role == role) out.push_back(&p);
  return out;
}

bool Scenario::has_standbys() const {
  for (const auto& p : participants)
    if (p.standby) return true;
  return false;
}

std::string Scenario::topic_owner(const std::string& participant) const {
  const ParticipantSpec* p = find(participant);
  if (!p) return participant;
  return members_of(p->role).size() > 1 ? p->role : p->name;
}

std::string Scenario::fault_policy(const std::string& participant) const {
  const ParticipantSpec* p = find(participant);
  if (p && p->settings.has("on_fault")) return p->settings.get_string("on_fault", "");
  if (!faults.policy.empty()) return faults.policy;
  if (p && members_of(p->role).size() > 1) return "failover";
  return "abort";
}

std::string Scenario::to_yaml() const {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(out.c_str()) + "\n";
}

void check_participant_count(const Scenario& sc) {
  if (sc.participants.size() <= kMaxParticipants) return;
  throw ScenarioError(sc.participants[kMaxParticipants].where,
                      "participant '" + sc.participants[kMaxParticipants].name + "' is number " +
                          std::to_string(kMaxParticipants + 1) + " of " +
                          std::to_string(sc.participants.size()) + ": a run has at most " +
                          std::to_string(kMaxParticipants) + " participants (the roster's bound)");
}

Override parse_override(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError(SourceLocation{"--set " + kv, 0, 0},
                        "expected KEY=VALUE, e.g. --set sensor.delay_steps=4");
  return Override{kv.substr(0, eq), kv.substr(eq + 1)};
}

Scenario parse_scenario(const std::string& text, const std::string& origin,
                        const std::vector<Override>& overrides) {
  Scenario sc;
  sc.origin = origin;
  check_utf8(text, origin);
  StructureCheck(origin, true).run(text);
  YAML::Node root = YAML::Load(text);
  if (!root.IsMap())
    throw ScenarioError(SourceLocation{origin, 1, 1},
                        "a scenario must be a YAML mapping with step, duration and participants");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!kTopLevelKeys.count(key))
      throw ScenarioError(location_of(kv.first, origin),
                          "unknown scenario key '" + key +
                              "' (known: name, description, step, duration, seed, participants, "
                              "metrics, swaps, faults, hosts, security)");
  }
  for (const auto& ov : overrides) apply_override(root, ov);
  sc.root = root;

  if (const YAML::Node n = root["name"]; n.IsDefined()) {
    const SourceLocation where = location_of(n, origin);
    if (!n.IsScalar()) throw ScenarioError(where, "name: must be a plain name such as cmg_step");
    sc.name = n.Scalar();
    check_plain_name(where, "", "scenario name", sc.name, kMaxScenarioNameLength,
                     " (it starts the run id NAME_PID_RANDOM, which must fit in " +
                         std::to_string(kRunIdBound) + " characters)");
  } else {
    sc.name = "unnamed";
  }
  if (const YAML::Node n = root["description"]; n.IsDefined() && !n.IsNull()) {
    if (!n.IsScalar())
      throw ScenarioError(location_of(n, origin), "description: must be text (a scalar)");
    sc.description = n.Scalar();
  }
  sc.step_ns = read_duration(root, "step", origin, true);
  if (sc.step_ns <= 0)
    throw ScenarioError(location_of(root["step"], origin), "step: must be positive");
  sc.duration_ns = read_duration(root, "duration", origin, true);
  if (sc.duration_ns <= 0)
    throw ScenarioError(location_of(root["duration"], origin), "duration: must be positive");
  if (sc.duration_ns % sc.step_ns != 0)
    throw ScenarioError(location_of(root["duration"], origin),
                        "duration " + format_seconds(sc.duration_ns) +
                            " s is not a whole number of steps of " + format_seconds(sc.step_ns) +
                            " s");
  sc.steps = sc.duration_ns / sc.step_ns;
  if (root["seed"].IsDefined()) {
    try {
      sc.seed = root["seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      throw ScenarioError(location_of(root["seed"], origin),
                          "seed: must be a non-negative integer");
    }
  }
  // The run reads these once it is over: a bad one would only show up as a metrics error.
  const YAML::Node metrics = root["metrics"];
  if (metrics.IsDefined() && !metrics.IsNull() && !metrics.IsMap())
    throw ScenarioError(location_of(metrics, origin),
                        "metrics: expected a mapping such as {settle_radius: 1e-5}");
  sc.metrics = Settings(metrics, origin, "metrics");
  for (const auto& key : sc.metrics.keys()) {
    // settle_radius, after and k: the CMG's (cmg_run_metrics.hpp); settle_radius and
    // diverge_bound: the tendon arm's (tendon_run_metrics.hpp).
    if (key != "settle_radius" && key != "after" && key != "k" && key != "diverge_bound")
      sc.metrics.fail(key,
                      "is not a metrics setting (known: settle_radius, after, k, diverge_bound)");
    const double v = sc.metrics.get_double(key, 0);
    if ((key == "settle_radius" || key == "diverge_bound") && !(v > 0))
      sc.metrics.fail(key, "must be > 0 (rad), got " + sc.metrics.get_string(key, ""));
    if (key == "after" && v < 0)
      sc.metrics.fail(key, "must be >= 0 (s), got " + sc.metrics.get_string(key, ""));
  }

  YAML::Node parts = root["participants"];
  if (!parts.IsDefined() || !parts.IsMap() || parts.size() == 0)
    throw ScenarioError(location_of(parts.IsDefined() ? parts : root, origin),
                        "participants: expected a mapping NAME: {service: ..., ...}");
  for (const auto& kv : parts) {
    ParticipantSpec p;
    p.name = kv.first.as<std::string>();
    p.where = location_of(kv.first, origin);
    const std::string owner = "participant '" + p.name + "'";
    check_plain_name(p.where, owner + ": ", "name", p.name, kMaxNameLength);
    const YAML::Node body = kv.second;
    if (!body.IsMap())
      throw ScenarioError(location_of(body, origin), owner + ": expected a mapping with 'service'");
    p.settings = Settings(body, origin, owner);
    if (!body["service"].IsDefined()) throw ScenarioError(p.where, owner + ": missing 'service'");
    p.service = p.settings.get_string("service", "");
    p.role = p.settings.get_string("role", p.name);
    if (p.settings.has("role"))
      check_plain_name(p.settings.where("role"), owner + ": ", "role", p.role, kMaxNameLength);
    p.dds = p.settings.get_string("dds", "");
    // `host: null` (e.g. --set controller.host=null) puts it back on the orchestrator's host.
    if (body["host"].IsDefined() && !body["host"].IsNull())
      p.host = p.settings.get_string("host", "");
    p.standby = p.settings.get_bool("standby", false);
    p.shadow = p.settings.get_bool("shadow", true);
    const std::string after = p.settings.get_string("after_swap", "standby");
    if (after != "standby" && after != "exit")
      p.settings.fail("after_swap", "must be 'standby' or 'exit', got '" + after + "'");
    p.exit_after_swap = after == "exit";
    if (p.settings.has("on_fault")) {
      const std::string pol = p.settings.get_string("on_fault", "");
      if (pol != "failover" && pol != "abort" && pol != "pause")
        p.settings.fail("on_fault", "must be failover, abort or pause, got '" + pol + "'");
    }
    if (!p.dds.empty() && p.dds != "fast" && p.dds != "cyclone")
      p.settings.fail("dds", "must be 'fast' or 'cyclone', got '" + p.dds + "'");
    const YAML::Node inputs = body["inputs"];
    if (inputs.IsDefined() && !inputs.IsNull()) {
      if (!inputs.IsMap())
        throw ScenarioError(location_of(inputs, origin),
                            owner + ": inputs must be a mapping INPUT: PARTICIPANT.PORT");
      for (const auto& in : inputs)
        p.inputs.push_back(parse_wire(in.first.as<std::string>(), in.second, origin, owner));
    }
    sc.participants.push_back(std::move(p));
  }
  check_participant_count(sc);
  check_roles(sc);
  parse_faults(sc, root["faults"], origin);
  parse_swaps(sc, root["swaps"], origin);
  parse_hosts(sc, root["hosts"], origin);
  parse_security(sc, root["security"], origin);
  check_placement(sc);
  return sc;
}

std::string read_scenario_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(SourceLocation{path, 0, 0}, "cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scenario(read_scenario_file(path), path, overrides);
}

}  // namespace cosim

#include "cosim/core/step_graph.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace cosim {
namespace {

const std::set<std::string> kCommonKeys = {"service", "role",     "inputs",     "dds", "standby",
                                           "shadow",  "on_fault", "after_swap", "host"};

const ServiceSpec& service_of(const ParticipantSpec& p) {
  const ServiceSpec* s = find_service(p.service);
  if (!s)
    throw ScenarioError(p.settings.where("service"), "participant '" + p.name +
                                                         "': unknown service '" + p.service +
                                                         "' (known: " + known_services() + ")");
  return *s;
}

void check_setting_keys(const ParticipantSpec& p, const ServiceSpec& svc) {
  for (const auto& key : p.settings.keys()) {
    if (kCommonKeys.count(key)) continue;
    const bool known = std::any_of(svc.settings.begin(), svc.settings.end(),
                                   [&](const SettingSpec& s) { return s.key == key; });
    if (!known) {
      std::string list;
      for (const auto& s : svc.settings) list += (list.empty() ? "" : ", ") + s.key;
      p.settings.fail(key, "is not a setting of service " + svc.name +
                               " (known: " + (list.empty() ? "none" : list) + ")");
    }
  }
}

}  // namespace

std::optional<OutputSpec> find_output(const Scenario& sc, const std::string& source,
                                      const std::string& port) {
  const ParticipantSpec* p = sc.find(source);
  if (!p) return std::nullopt;
  const ServiceSpec* s = find_service(p->service);
  if (!s) return std::nullopt;
  for (const auto& o : outputs_of(*s, p->settings))
    if (o.name == port) return o;
  return std::nullopt;
}

std::vector<std::string> recorded_signals(const Scenario& sc, const ParticipantSpec& rec) {
  std::vector<std::string> out;
  if (!rec.settings.has("record")) {
    for (const auto& p : sc.participants) {
      const ServiceSpec* s = find_service(p.service);
      if (!s) continue;
      for (const auto& o : outputs_of(*s, p.settings)) out.push_back(p.name + "." + o.name);
    }
    return out;
  }
  for (const auto& sig : rec.settings.get_string_list("record")) {
    const auto dot = sig.find('.');
    if (dot == std::string::npos || !find_output(sc, sig.substr(0, dot), sig.substr(dot + 1)))
      rec.settings.fail("record",
                        "names '" + sig + "', which is no participant's output (PARTICIPANT.PORT)");
    // One file per signal: a second entry would be a second writer of the same CSV.
    if (std::find(out.begin(), out.end(), sig) != out.end())
      rec.settings.fail("record", "names '" + sig + "' twice");
    out.push_back(sig);
  }
  return out;
}

StepGraph StepGraph::build(const Scenario& sc) {
  StepGraph g;
  // The limits first: past them the lookups below (linear in the participants) add up.
  check_participant_count(sc);
  // Services first, so an unknown service is reported as such, not as a missing port.
  for (const auto& p : sc.participants) service_of(p);
  auto check_links = [&](const ParticipantSpec& p) {
    if (g.edges_.size() > kMaxLinks)
      throw ScenarioError(p.where, "participant '" + p.name + "': its links take the scenario to " +
                                       std::to_string(g.edges_.size()) +
                                       " links (wired inputs and recorded signals); a scenario "
                                       "has at most " +
                                       std::to_string(kMaxLinks));
  };
  for (const auto& p : sc.participants) {
    const ServiceSpec& svc = service_of(p);
    check_setting_keys(p, svc);
    if (svc.check_settings) svc.check_settings(p.settings, sc);
    if (svc.records_signals) {
      if (!p.inputs.empty())
        throw ScenarioError(p.inputs.front().where,
                            "participant '" + p.name + "': a recorder takes `record:`, not inputs");
      for (const auto& sig : recorded_signals(sc, p)) {
        const auto dot = sig.find('.');
        const auto out = find_output(sc, sig.substr(0, dot), sig.substr(dot + 1));
        g.edges_.push_back({sig.substr(0, dot), sig.substr(dot + 1), p.name, sig, false,
                            is_event_type(out->type)});
      }
      check_links(p);
      continue;
    }
    const std::vector<InputSpec> inputs = inputs_of(svc, p, sc);
    for (const auto& w : p.inputs) {
      auto it = std::find_if(inputs.begin(), inputs.end(),
                             [&](const InputSpec& i) { return i.name == w.input; });
      if (it == inputs.end()) {
        std::string list;
        for (const auto& i : inputs) list += (list.empty() ? "" : ", ") + i.name;
        throw ScenarioError(w.where, "participant '" + p.name + "': service " + svc.name +
                                         " has no input '" + w.input +
                                         "' (inputs: " + (list.empty() ? "none" : list) + ")");
      }
      const ParticipantSpec* src = sc.find(w.source);
      if (!src)
        throw ScenarioError(w.where, "participant '" + p.name + "': input '" + w.input +
                                         "' reads from '" + w.source +
                                         "', which is not a participant of this scenario");
      const std::optional<OutputSpec> out = find_output(sc, w.source, w.port);
      if (!out)
        throw ScenarioError(w.where, "participant '" + p.name + "': input '" + w.input +
                                         "' reads '" + w.signal() + "', but " + w.source +
                                         " (service " + src->service + ") has no output '" +
                                         w.port + "'");
      if (out->type != it->type)
        throw ScenarioError(w.where, "participant '" + p.name + "': input '" + w.input +
                                         "' expects " + type_name(it->type) + " but " + w.signal() +
                                         " is " + type_name(out->type));
      g.edges_.push_back({w.source, w.port, p.name, w.input, svc.feedthrough(p.settings, w.input),
                          is_event_type(out->type)});
    }
    check_links(p);
    for (const auto& i : inputs)
      if (i.required && !p.find_input(i.name))
        throw ScenarioError(p.where, "participant '" + p.name + "': required input '" + i.name +
                                         "' (" + type_name(i.type) +
                                         ") is not wired; add inputs: {" + i.name +
                                         ": PARTICIPANT.PORT}");
  }

  // Order over feedthrough edges; a cycle is an algebraic loop.
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < sc.participants.size(); ++i) index[sc.participants[i].name] = i;
  std::vector<std::pair<std::size_t, std::size_t>> feedthrough;
  for (const auto& e : g.edges_)
    if (e.feedthrough) feedthrough.emplace_back(index.at(e.source), index.at(e.consumer));
  const FeedthroughOrder found = feedthrough_order(sc.participants.size(), feedthrough);
  if (!found.cycle.empty()) {
    std::string cycle;
    for (const std::size_t n : found.cycle)
      cycle += (cycle.empty() ? "" : " -> ") + sc.participants[n].name;
    throw ScenarioError(sc.participants[found.cycle.front()].where,
                        "algebraic loop: " + cycle +
                            " (each passes its input to its output within the same step; "
                            "break the loop with a participant that has no direct feedthrough, "
                            "such as a plant)");
  }
  for (const std::size_t n : found.order) g.order_.push_back(sc.participants[n].name);
  return g;
}

FeedthroughOrder feedthrough_order(std::size_t nodes,
                                   const std::vector<std::pair<std::size_t, std::size_t>>& edges) {
  // The consumers of node n are next[first[n]] .. next[first[n + 1] - 1], in edge order.
  std::vector<std::size_t> first(nodes + 1, 0), next(edges.size());
  for (const auto& e : edges) ++first[e.first + 1];
  for (std::size_t n = 0; n < nodes; ++n) first[n + 1] += first[n];
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for (const auto& e : edges) next[fill[e.first]++] = e.second;

  // An explicit path instead of recursion: a chain as long as the scenario must not overflow
  // the stack. Each node is entered once and each edge followed once.
  enum : unsigned char { kNew, kOnPath, kDone };
  std::vector<unsigned char> state(nodes, kNew);
  std::vector<std::size_t> depth(nodes);  // a node's position on the path while on it
  std::vector<std::size_t> path, cursor;  // the path and, per path node, its next edge
  std::vector<std::size_t> finished;      // post-order
  FeedthroughOrder out;
  auto enter = [&](std::size_t n) {
    state[n] = kOnPath;
    depth[n] = path.size();
    path.push_back(n);
    cursor.push_back(first[n]);
  };
  for (std::size_t root = 0; root < nodes; ++root) {
    if (state[root] != kNew) continue;
    enter(root);
    while (!path.empty()) {
      const std::size_t n = path.back();
      if (cursor.back() == first[n + 1]) {
        state[n] = kDone;
        finished.push_back(n);
        path.pop_back();
        cursor.pop_back();
        continue;
      }
      const std::size_t m = next[cursor.back()++];
      if (state[m] == kOnPath) {
        out.cycle.assign(path.begin() + static_cast<std::ptrdiff_t>(depth[m]), path.end());
        out.cycle.push_back(m);
        return out;
      }
      if (state[m] == kNew) enter(m);
    }
  }
  out.order.assign(finished.rbegin(), finished.rend());
  return out;
}

int StepGraph::readers_of(const std::string& signal) const {
  int n = 0;
  for (const auto& e : edges_)
    if (e.source + "." + e.port == signal) ++n;
  return n;
}

}  // namespace cosim

namespace cosim {

std::map<std::string, StepRole> step_roles(const Scenario& sc, const StepGraph& g) {
  std::map<std::string, bool> any_feedthrough;
  for (const auto& p : sc.participants) any_feedthrough[p.name] = false;
  for (const auto& e : g.edges())
    if (e.feedthrough) any_feedthrough[e.consumer] = true;

  std::map<std::string, StepRole> roles;
  for (const auto& p : sc.participants) {
    StepRole r;
    const ServiceSpec* svc = find_service(p.service);
    r.reports_done = svc->has_update;
    r.needs_grant = true;
    for (const auto& e : g.edges()) {
      // An event port sends nothing at most steps, so its samples cannot stand for grants.
      if (e.consumer != p.name || !any_feedthrough[e.source] || e.event) continue;
      if (e.feedthrough || !any_feedthrough[p.name]) {
        r.needs_grant = false;
        r.grant_implying_inputs.push_back(e.input);
      }
    }
    roles[p.name] = r;
  }
  // Implied dones, from the participants that report outward (fixpoint over the graph).
  bool changed = true;
  std::map<std::string, bool> done_known;
  for (const auto& [name, r] : roles) done_known[name] = r.reports_done;
  while (changed) {
    changed = false;
    for (const auto& e : g.edges()) {
      // A consumer settles step k of an event port from a promise made at an earlier step:
      // its done(k) does not prove that the writer has run step k.
      if (e.event || done_known[e.source] || !done_known[e.consumer]) continue;
      done_known[e.source] = true;
      changed = true;
    }
  }
  // A participant whose done nobody can imply (no consumer) reports it itself.
  for (auto& [name, r] : roles)
    if (!done_known[name]) r.reports_done = true;
  // With standbys, which instance of a role is active changes at step boundaries: every
  // participant learns it from the roster version in its grant, so nobody's grant is implied,
  // and the instances of such a role report their own dones (which carry their state for a
  // handover, and tell a lost instance from a slow one).
  if (sc.has_standbys()) {
    for (auto& [name, r] : roles) {
      r.needs_grant = true;
      r.grant_implying_inputs.clear();
      if (sc.members_of(sc.find(name)->role).size() > 1) r.reports_done = true;
    }
  }
  return roles;
}

}  // namespace cosim

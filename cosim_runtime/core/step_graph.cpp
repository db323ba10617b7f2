#include "cosim/core/step_graph.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace cosim {
namespace {

const std::set<std::string> kCommonKeys = {"service", "role",   "inputs",   "dds",
                                           "standby", "shadow", "on_fault", "after_swap"};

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

const OutputSpec* find_output(const Scenario& sc, const std::string& source,
                              const std::string& port) {
  const ParticipantSpec* p = sc.find(source);
  if (!p) return nullptr;
  const ServiceSpec* s = find_service(p->service);
  if (!s) return nullptr;
  for (const auto& o : s->outputs)
    if (o.name == port) return &o;
  return nullptr;
}

std::vector<std::string> recorded_signals(const Scenario& sc, const ParticipantSpec& rec) {
  std::vector<std::string> out;
  if (!rec.settings.has("record")) {
    for (const auto& p : sc.participants) {
      const ServiceSpec* s = find_service(p.service);
      if (!s) continue;
      for (const auto& o : s->outputs) out.push_back(p.name + "." + o.name);
    }
    return out;
  }
  for (const auto& sig : rec.settings.get_string_list("record")) {
    const auto dot = sig.find('.');
    if (dot == std::string::npos || !find_output(sc, sig.substr(0, dot), sig.substr(dot + 1)))
      rec.settings.fail("record",
                        "names '" + sig + "', which is no participant's output (PARTICIPANT.PORT)");
    out.push_back(sig);
  }
  return out;
}

StepGraph StepGraph::build(const Scenario& sc) {
  StepGraph g;
  // Services first, so an unknown service is reported as such, not as a missing port.
  for (const auto& p : sc.participants) service_of(p);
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
        g.edges_.push_back({sig.substr(0, dot), sig.substr(dot + 1), p.name, sig, false});
      }
      continue;
    }
    for (const auto& w : p.inputs) {
      auto it = std::find_if(svc.inputs.begin(), svc.inputs.end(),
                             [&](const InputSpec& i) { return i.name == w.input; });
      if (it == svc.inputs.end()) {
        std::string list;
        for (const auto& i : svc.inputs) list += (list.empty() ? "" : ", ") + i.name;
        throw ScenarioError(w.where, "participant '" + p.name + "': service " + svc.name +
                                         " has no input '" + w.input +
                                         "' (inputs: " + (list.empty() ? "none" : list) + ")");
      }
      const ParticipantSpec* src = sc.find(w.source);
      if (!src)
        throw ScenarioError(w.where, "participant '" + p.name + "': input '" + w.input +
                                         "' reads from '" + w.source +
                                         "', which is not a participant of this scenario");
      const OutputSpec* out = find_output(sc, w.source, w.port);
      if (!out)
        throw ScenarioError(w.where, "participant '" + p.name + "': input '" + w.input +
                                         "' reads '" + w.signal() + "', but " + w.source +
                                         " (service " + src->service + ") has no output '" +
                                         w.port + "'");
      if (out->type != it->type)
        throw ScenarioError(w.where, "participant '" + p.name + "': input '" + w.input +
                                         "' expects " + type_name(it->type) + " but " + w.signal() +
                                         " is " + type_name(out->type));
      g.edges_.push_back({w.source, w.port, p.name, w.input, svc.feedthrough(p.settings, w.input)});
    }
    for (const auto& i : svc.inputs)
      if (i.required && !p.find_input(i.name))
        throw ScenarioError(p.where, "participant '" + p.name + "': required input '" + i.name +
                                         "' (" + type_name(i.type) +
                                         ") is not wired; add inputs: {" + i.name +
                                         ": PARTICIPANT.PORT}");
  }

  // Topological sort over feedthrough edges; a leftover cycle is an algebraic loop.
  std::map<std::string, std::vector<std::string>> next;
  std::map<std::string, int> state;  // 0 new, 1 on stack, 2 done
  for (const auto& e : g.edges_)
    if (e.feedthrough) next[e.source].push_back(e.consumer);
  std::vector<std::string> stack, post;
  std::function<void(const std::string&)> visit = [&](const std::string& n) {
    state[n] = 1;
    stack.push_back(n);
    for (const auto& m : next[n]) {
      if (state[m] == 1) {
        auto from = std::find(stack.begin(), stack.end(), m);
        std::string cycle;
        for (auto it = from; it != stack.end(); ++it) cycle += *it + " -> ";
        cycle += m;
        throw ScenarioError(sc.find(m)->where,
                            "algebraic loop: " + cycle +
                                " (each passes its input to its output within the same step; "
                                "break the loop with a participant that has no direct feedthrough, "
                                "such as a plant)");
      }
      if (state[m] == 0) visit(m);
    }
    stack.pop_back();
    state[n] = 2;
    post.push_back(n);
  };
  for (const auto& p : sc.participants)
    if (state[p.name] == 0) visit(p.name);
  g.order_.assign(post.rbegin(), post.rend());
  return g;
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
      if (e.consumer != p.name || !any_feedthrough[e.source]) continue;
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
      if (done_known[e.source] || !done_known[e.consumer]) continue;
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

#include "cosim/core/participant_runtime.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "cosim/core/run_config_scenario.hpp"
#include "cosim/core/sample_lags.hpp"
#include "cosim/core/security_dir.hpp"
#include "cosim/core/signal_flag.hpp"
#include "cosim/core/state_blob.hpp"

namespace cosim {
namespace {

const std::string& host_name() { return this_host_name(); }

// At most this many orchestrator liveliness events per participant go into the run's record.
constexpr int kLivelinessEventsKept = 10;

// `interruptible`: a signal to the process ends the wait (see ParticipantRuntime::signalled).
template <class Pred>
bool wait_until(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                std::chrono::milliseconds timeout, bool interruptible, Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (interruptible && signal_flag().raised()) return false;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  return true;
}

}  // namespace

ParticipantRuntime::ParticipantRuntime(ParticipantOptions options) : options_(std::move(options)) {
  TransportOptions topts;
  topts.partition = topics::partition(options_.run_id);
  topts.domain = options_.domain;
  if (!options_.security_dir.empty())
    topts.security = security_files_for(options_.security_dir, options_.name);
  transport_ = make_transport(options_.vendor, topts);

  announce_writer_ =
      make_writer<Announcement>(*transport_, topics::kAnnouncement, topics::announcement_qos());
  done_writer_ = make_writer<StepDone>(*transport_, topics::kDone, topics::done_qos());
  event_writer_ = make_writer<ParticipantEvent>(*transport_, topics::kEvent, topics::event_qos());
  admission_reader_ = make_reader<Announcement>(
      *transport_, topics::kAdmission, topics::admission_qos(), [this](const Announcement& a) {
        // The answer to this process, not to another one under the same name.
        if (a.name != options_.name || a.pid != static_cast<std::int32_t>(getpid()) ||
            a.host != host_name())
          return;
        std::lock_guard<std::mutex> lock(mu_);
        if (a.state == ParticipantState::ready) {
          admitted_ = true;
        } else {
          refused_ = true;
          refusal_ = a.detail;
        }
        cv_.notify_all();
      });
  shutdown_reader_ = make_reader<Shutdown>(*transport_, topics::kShutdown, topics::shutdown_qos(),
                                           [this](const Shutdown& s) { on_shutdown(s); });
  grant_reader_ =
      make_reader<StepGrant>(*transport_, topics::grant(options_.name), topics::grant_qos(),
                             [this](const StepGrant& g) { on_grant(g); });
  config_reader_ = make_reader<RunConfig>(*transport_, topics::kRunConfig, topics::config_qos(),
                                          [this](const RunConfig& c) {
                                            std::lock_guard<std::mutex> lock(mu_);
                                            if (have_config_ || c.run_id != options_.run_id) return;
                                            config_ = c;
                                            have_config_ = true;
                                            cv_.notify_all();
                                          });

  {
    std::unique_lock<std::mutex> lock(mu_);
    if (!wait_until(lock, cv_, options_.config_timeout, interruptible(),
                    [&] { return have_config_; }))
      throw std::runtime_error("participant '" + options_.name + "': no orchestrator for run '" +
                               options_.run_id + "' within " +
                               std::to_string(options_.config_timeout.count()) +
                               " ms (is `cosim run`/`cosim orchestrate` running with this run id "
                               "and DDS domain?)");
  }
  scenario_ = scenario_of(config_);
  set_up_from_scenario();
}

ParticipantRuntime::ParticipantRuntime(const Scenario& scenario, const std::string& name,
                                       CheckOnly) {
  options_.name = name;
  // A partition of its own: the check's ports reach no run, and no other check.
  static std::atomic<unsigned> checks{0};
  options_.run_id = "check_" + std::to_string(getpid()) + "_" + std::to_string(checks++);
  options_.vendor = Vendor::inproc;
  TransportOptions topts;
  topts.partition = topics::partition(options_.run_id);
  transport_ = make_transport(options_.vendor, topts);
  announce_writer_ =
      make_writer<Announcement>(*transport_, topics::kAnnouncement, topics::announcement_qos());
  done_writer_ = make_writer<StepDone>(*transport_, topics::kDone, topics::done_qos());
  event_writer_ = make_writer<ParticipantEvent>(*transport_, topics::kEvent, topics::event_qos());
  config_.run_id = options_.run_id;
  config_.scenario_name = scenario.name;
  config_.scenario_origin = scenario.origin;
  config_.step_ns = scenario.step_ns;
  config_.steps = scenario.steps;
  config_.seed = scenario.seed;
  scenario_ = scenario;
  set_up_from_scenario();
}

void ParticipantRuntime::set_up_from_scenario() {
  self_ = scenario_.find(options_.name);
  if (!self_)
    throw ScenarioError(SourceLocation{config_.scenario_name, 0, 0},
                        "no participant named '" + options_.name + "' in the scenario");
  service_ = find_service(self_->service);
  if (!service_) throw std::runtime_error("unknown service '" + self_->service + "'");
  role_ = step_roles(scenario_, StepGraph::build(scenario_)).at(options_.name);
  dynamic_roster_ = scenario_.has_standbys();
  multi_instance_ = scenario_.members_of(self_->role).size() > 1;
  // The ports of ours that a recorder records: their samples also go into record batches.
  for (const auto& p : scenario_.participants) {
    const ServiceSpec* svc = find_service(p.service);
    if (!svc || !svc->records_signals) continue;
    for (const auto& signal : recorded_signals(scenario_, p)) {
      const auto dot = signal.find('.');
      if (signal.substr(0, dot) == options_.name) recorded_ports_.insert(signal.substr(dot + 1));
    }
  }
  if (!recorded_ports_.empty())
    record_writer_ =
        make_writer<RecordBatch>(*transport_, topics::record(options_.name), topics::record_qos());
  {
    protocol::StepperConfig sc;
    sc.name = options_.name;
    sc.steps = config_.steps;
    sc.window = config_.window;
    sc.reports_done = role_.reports_done;
    sc.records = !recorded_ports_.empty();
    sc.dynamic_roster = dynamic_roster_;
    sc.multi_instance = multi_instance_;
    sc.initially_active = !self_->standby;
    sc.initially_shadow = self_->shadow;
    stepper_ = std::make_unique<protocol::ParticipantStepper>(sc);
  }
  if (dynamic_roster_) {
    roster_reader_ = make_reader<Roster>(*transport_, topics::kRoster, topics::roster_qos(),
                                         [this](const Roster& r) { on_roster(r); });
  }
  // The orchestrator's liveliness, with the scenario's lease. A lapse is confirmed before it is
  // believed: the orchestrator on this host is probed (its pid is in the sample), one elsewhere
  // gets a long window in which anything from it (a grant, liveliness back) clears the lapse.
  // Long, because an orchestrator wrongly given up ends the run for everyone, while one really
  // gone costs only this wait (a launched participant also dies with it by PDEATHSIG).
  {
    const auto lease = std::chrono::milliseconds(scenario_.faults.lease_ns / 1'000'000);
    LivenessJudge::Options j;
    j.lease = lease;
    j.stop_limit = j.confirm_window = std::max(std::chrono::milliseconds(10000), 10 * lease);
    orchestrator_judge_ = std::make_unique<LivenessJudge>(1, j);
  }
  orchestrator_alive_reader_ = make_reader<Announcement>(
      *transport_, topics::kOrchestratorAlive, topics::alive_qos(scenario_.faults.lease_ns),
      [this](const Announcement& a) {
        std::lock_guard<std::mutex> lock(mu_);
        orchestrator_ = a;
        orchestrator_judge_->on_sample(0, std::chrono::steady_clock::now());  // its heartbeat
        cv_.notify_all();
      },
      [this](int alive) {
        std::lock_guard<std::mutex> lock(mu_);
        const auto now = std::chrono::steady_clock::now();
        if (alive == 0 && alive_orchestrators_ > 0) orchestrator_judge_->on_lapse(0, now);
        if (alive > 0) orchestrator_judge_->on_regain(0, now);
        alive_orchestrators_ = alive;
        cv_.notify_all();
      });
}

ParticipantRuntime::~ParticipantRuntime() {
  // Readers first: no callback may run into a half-destroyed runtime.
  inputs_.clear();
  orchestrator_alive_reader_ = {};
  admission_reader_ = {};
  roster_reader_ = {};
  grant_reader_ = {};
  shutdown_reader_ = {};
  config_reader_ = {};
}

StepContext ParticipantRuntime::context(StepIndex k) const {
  return StepContext{k, step_start(k, config_.step_ns), config_.step_ns};
}

void ParticipantRuntime::announce(ParticipantState state, const std::string& detail) {
  Announcement a;
  a.run_id = options_.run_id;
  a.name = options_.name;
  a.role = self_->role;
  a.service = self_->service;
  a.pid = static_cast<std::int32_t>(getpid());
  a.host = host_name();
  a.vendor = to_string(options_.vendor);
  a.state = state;
  a.detail = detail.substr(0, 1000);
  announce_writer_.write(a);
}

std::vector<SimTimeNs> ParticipantRuntime::sample_lags(const std::string& port) const {
  return requested_sample_lags(scenario_, options_.name, port);
}

void ParticipantRuntime::report_event(StepIndex step, const std::string& kind,
                                      const std::string& detail) {
  ParticipantEvent e;
  e.step = step;
  e.name = options_.name;
  e.kind = kind.substr(0, 63);
  e.detail = detail.substr(0, 1000);
  event_writer_.write(e);
}

void ParticipantRuntime::on_state(std::function<std::vector<std::uint8_t>()> export_fn,
                                  std::function<void(const std::vector<std::uint8_t>&)> import_fn,
                                  std::uint32_t version) {
  export_fn_ = std::move(export_fn);
  import_fn_ = std::move(import_fn);
  state_version_ = version;
}

void ParticipantRuntime::declare_memoryless() { memoryless_ = true; }

std::string ParticipantRuntime::export_state_locked() const {
  if (!dynamic_roster_ || !multi_instance_ || (!export_fn_ && !memoryless_)) return "";
  StateBlob blob;
  blob.service = service_->name;
  blob.version = state_version_;
  if (export_fn_) blob.payload = export_fn_();
  return encode_state_blob(blob);
}

bool ParticipantRuntime::accepts_source(const std::string& wired, bool follow_role,
                                        const std::string& source) const {
  if (source == wired) return true;
  if (!follow_role) return false;
  const ParticipantSpec* w = scenario_.find(wired);
  const ParticipantSpec* s = scenario_.find(source);
  return w && s && s->role == w->role;
}

ParticipantRuntime::PortWiring ParticipantRuntime::wiring_of(const std::string& input) const {
  const InputWire* w = self_->find_input(input);
  if (!w) return {};
  return {w->source, w->port, service_->feedthrough(self_->settings, input)};
}

ParticipantRuntime::PortWiring ParticipantRuntime::signal_wiring(const std::string& signal) {
  const auto dot = signal.find('.');
  return {signal.substr(0, dot), signal.substr(dot + 1), false};
}

void ParticipantRuntime::wire_port(InputPortBase& port, const std::string& name,
                                   const std::string& source, bool feedthrough, bool follow_role) {
  port.name_ = name;
  port.feedthrough_ = feedthrough;
  port.wired_ = !source.empty();
  port.source_ = source;
  port.follow_role_ = follow_role;
  port.resolver_ = this;
  if (feedthrough) any_feedthrough_ = true;
}

bool ParticipantRuntime::admits_locked(const std::string& input, const std::string& wired,
                                       bool follow_role, const SampleHeader& h) {
  if (!accepts_source(wired, follow_role, h.source)) {
    // Instances of one role share its topics: another instance's sample is expected on a
    // recorder's per-instance input; anything else is a stray.
    if (!accepts_source(wired, true, h.source)) report_stray(input, h.source, h.step);
    return false;
  }
  // Without standbys a consumer takes only unmarked samples; with them the roster of the step
  // decides whose sample counts (source_for), so all are kept until then.
  return dynamic_roster_ || !follow_role || !h.shadow;
}

void ParticipantRuntime::check_declared_input(const std::string& name, TypeId type) const {
  std::string known;
  for (const auto& i : inputs_of(*service_, *self_, scenario_)) {
    if (i.name == name) {
      if (i.type != type)
        throw ScenarioError(self_->where,
                            "participant '" + options_.name + "': service " + service_->name +
                                " creates input '" + name + "' as " + type_name(type) +
                                ", but its catalog entry declares " + type_name(i.type));
      return;
    }
    known += (known.empty() ? "" : ", ") + i.name;
  }
  throw ScenarioError(self_->where, "participant '" + options_.name + "': service " +
                                        service_->name + " creates input '" + name +
                                        "', which its catalog entry does not declare (inputs: " +
                                        (known.empty() ? "none" : known) + ")");
}

void ParticipantRuntime::check_declared_output(const std::string& name, TypeId type) {
  std::string known;
  for (const auto& o : outputs_of(*service_, self_->settings)) {
    if (o.name == name) {
      if (o.type != type)
        throw ScenarioError(self_->where,
                            "participant '" + options_.name + "': service " + service_->name +
                                " creates output '" + name + "' as " + type_name(type) +
                                ", but its catalog entry declares " + type_name(o.type));
      if (!declared_outputs_.insert(name).second)
        throw ScenarioError(self_->where, "participant '" + options_.name + "': service " +
                                              service_->name + " creates output '" + name +
                                              "' twice");
      return;
    }
    known += (known.empty() ? "" : ", ") + o.name;
  }
  throw ScenarioError(self_->where, "participant '" + options_.name + "': service " +
                                        service_->name + " creates output '" + name +
                                        "', which its catalog entry does not declare (outputs: " +
                                        (known.empty() ? "none" : known) + ")");
}

void ParticipantRuntime::check_ports_complete() const {
  if (update_fn_ && !service_->has_update)
    throw ScenarioError(self_->where, "participant '" + options_.name + "': service " +
                                          service_->name +
                                          " sets an update() but its catalog entry says it has "
                                          "none: its done would be implied before its update ran");
  std::string missing;
  for (const auto& o : outputs_of(*service_, self_->settings))
    if (!declared_outputs_.count(o.name)) missing += (missing.empty() ? "" : ", ") + o.name;
  if (!missing.empty())
    throw ScenarioError(self_->where, "participant '" + options_.name + "': service " +
                                          service_->name + " never creates output(s) " + missing +
                                          " that its catalog entry declares");
  if (service_->records_signals) return;  // its inputs are the recorded signals
  for (const auto& w : self_->inputs) {
    const bool created = std::any_of(inputs_.begin(), inputs_.end(),
                                     [&](const auto& in) { return in->name() == w.input; });
    if (!created)
      throw ScenarioError(w.where, "participant '" + options_.name + "': service " +
                                       service_->name + " never reads its wired input '" + w.input +
                                       "'");
  }
}

void ParticipantRuntime::report_stray(const std::string& input, const std::string& source,
                                      StepIndex step) {
  if (!strays_reported_.insert(input + "\n" + source).second) return;
  std::fprintf(stderr, "%s: ignoring samples of '%s' on %s: not in the run's roster\n",
               options_.name.c_str(), source.c_str(), input.c_str());
  report_event(step, "stray",
               "ignored samples of '" + source + "' on input " + input + " of " + options_.name +
                   ": not an instance of the wired role");
}

const std::string* ParticipantRuntime::source_for(const std::string& wired, bool follow_role,
                                                  StepIndex k) const {
  if (!dynamic_roster_) return &wired;
  const Roster* r = stepper_->roster_for(k);
  if (!r) return &wired;  // the stepper never runs a step before its roster is here
  const ParticipantSpec* w = scenario_.find(wired);
  for (const auto& e : r->entries) {
    if (follow_role) {
      if (w && e.role == w->role && e.active) return e.present ? &e.name : nullptr;
    } else if (e.name == wired) {
      return e.present && (e.active || e.shadow) ? &e.name : nullptr;
    }
  }
  return follow_role ? nullptr : &wired;
}

void ParticipantRuntime::apply_locked(const protocol::StepperEffects& fx) {
  if (fx.drop_inputs_through)
    for (const auto& in : inputs_) in->drop_through(*fx.drop_inputs_through);
  // Promoted at a step already computed as a standby: make that step's outputs count.
  if (fx.republish) {
    for (auto& o : outputs_) o->republish(*fx.republish);
    // At once, as the data topics carry it: the recorder may be waiting on that step.
    flush_records_locked(*fx.republish);
  }
}

void ParticipantRuntime::flush_records_locked(StepIndex k) {
  if (!record_batch_.empty()) send_records_locked(k, record_batch_.take());
}

void ParticipantRuntime::send_records_locked(StepIndex last_step, std::string entries) {
  if (entries.empty()) return;
  RecordBatch b;
  b.source = options_.name;
  b.last_step = last_step;
  b.entries = std::move(entries);
  record_writer_.write(b);
}

ParticipantRuntime::RecordFeed& ParticipantRuntime::record_feed(const std::string& source) {
  auto& slot = record_feeds_[source];
  if (!slot) {
    slot = std::make_unique<RecordFeed>();
    slot->source = source;
    RecordFeed* feed = slot.get();
    feed->reader =
        make_reader<RecordBatch>(*transport_, topics::record(source), topics::record_qos(),
                                 [this, feed](const RecordBatch& b) { on_record_batch(*feed, b); });
  }
  return *slot;
}

void ParticipantRuntime::on_record_batch(RecordFeed& feed, const RecordBatch& b) {
  std::lock_guard<std::mutex> lock(mu_);
  if (failed_) return;
  try {
    // Each entry as the data sample it stands for, in the order they were written.
    for_each_record_entry(b.entries,
                          [&](const std::string& port, const std::uint8_t* data, std::size_t size) {
                            auto it = feed.ports.find(port);
                            if (it != feed.ports.end()) it->second(data, size);
                          });
  } catch (const std::invalid_argument& e) {
    stepper_->fail();
    fail_locked(stepper_->next_step(),
                options_.name + ": a record batch from '" + feed.source + "': " + e.what());
  }
}

bool ParticipantRuntime::signalled() const { return interruptible() && signal_flag().raised(); }

void ParticipantRuntime::on_shutdown(const Shutdown& s) {
  std::lock_guard<std::mutex> lock(mu_);
  if (s.status == RunStatus::draining) {
    // Not the end yet: complete the steps before the failure (ParticipantStepper::drain);
    // the final Shutdown follows.
    if (failed_) return;
    stepper_->drain(s.last_step);
    progress_locked();
    return;
  }
  shutdown_ = true;
  shutdown_msg_ = s;
  cv_.notify_all();
}

void ParticipantRuntime::on_roster(const Roster& r) {
  std::lock_guard<std::mutex> lock(mu_);
  apply_locked(stepper_->on_roster(r));
  progress_locked();
  cv_.notify_all();
}

void ParticipantRuntime::on_grant(const StepGrant& g) {
  std::lock_guard<std::mutex> lock(mu_);
  if (orchestrator_judge_) orchestrator_judge_->on_sample(0, std::chrono::steady_clock::now());
  apply_locked(stepper_->on_grant(g));
  progress_locked();
}

bool ParticipantRuntime::feedthrough_ready(StepIndex k) const {
  for (const auto& in : inputs_)
    if (in->feedthrough() && !in->has(k)) return false;
  return true;
}

bool ParticipantRuntime::all_ready(StepIndex k) const {
  for (const auto& in : inputs_)
    if (!in->has(k)) return false;
  return true;
}

void ParticipantRuntime::fail_locked(StepIndex k, const std::string& why) {
  failed_ = true;
  failure_ = why;
  // What it wrote before the failure still reaches the recorder (the steps before it, which
  // the recorder completes, show what led there); what it wrote of step k does not, so that
  // the recording ends at step k - 1 whatever the window and the timing (Shutdown, draining).
  try {
    send_records_locked(k - 1, record_batch_.take_before(k));
  } catch (...) {
  }
  StepDone d;
  d.step = k;
  d.name = options_.name;
  d.status = StepStatus::failed;
  d.detail = why.substr(0, 1000);
  try {
    done_writer_.write(d);
  } catch (...) {
  }
  cv_.notify_all();
}

void ParticipantRuntime::execute_locked(const protocol::StepAction& a) {
  using Kind = protocol::StepAction::Kind;
  switch (a.kind) {
    case Kind::import_state: {
      const StateBlob blob = decode_state_blob(a.blob);
      if (blob.service == service_->name && blob.version == state_version_ && import_fn_) {
        import_fn_(blob.payload);
        report_event(a.step, "handover",
                     "imported " + std::to_string(state_blob_bytes(a.blob)) + " bytes of state");
      }
      break;
    }
    case Kind::outputs:
    case Kind::early_outputs:
      if (outputs_fn_) handler_cpu_.run([&] { outputs_fn_(context(a.step)); });
      for (const auto& out : outputs_) out->cover(a.step);
      if (a.step == config_.steps - 1)
        for (const auto& out : outputs_)
          if (const std::string s = out->summary(); !s.empty())
            report_event(a.step, "event_port",
                         s + " in " + std::to_string(config_.steps) + " steps");
      break;
    case Kind::update:
      if (update_fn_) handler_cpu_.run([&] { update_fn_(context(a.step)); });
      for (const auto& in : inputs_) in->drop_through(a.step);
      if (a.step == config_.steps - 1 && handler_cpu_.on())
        report_event(a.step, std::string(kHandlerCpuEvent),
                     std::to_string(handler_cpu_.total_ns()) + " ns of CPU in its handlers over " +
                         std::to_string(config_.steps) + " steps");
      break;
    case Kind::flush_records:
      flush_records_locked(a.step);
      break;
    case Kind::report_done: {
      // Done before the early outputs of the next step: it is on the step's critical path
      // (done -> orchestrator -> grant), while those outputs are needed only once the grant
      // has made that trip.
      if (before_done_fn_) before_done_fn_(a.step);
      StepDone d;
      d.step = a.step;
      d.name = options_.name;
      d.state = export_state_locked();
      done_writer_.write(d);
      break;
    }
    case Kind::wait:
    case Kind::stop:
      break;
  }
}

void ParticipantRuntime::progress_locked() {
  if (!stepping_ || failed_ || shutdown_) return;
  while (true) {
    const protocol::StepAction a = stepper_->next(*this);
    if (a.kind == protocol::StepAction::Kind::wait) return;
    if (a.kind == protocol::StepAction::Kind::stop) {
      cv_.notify_all();  // swapped out: run() ends
      return;
    }
    try {
      execute_locked(a);
    } catch (const std::exception& e) {
      stepper_->fail();
      fail_locked(a.step, options_.name + " at step " + std::to_string(a.step) +
                              " (t = " + std::to_string(context(a.step).t()) + " s): " + e.what());
      return;
    }
    stepper_->done(a);
  }
}

void ParticipantRuntime::judge_orchestrator_locked() {
  if (!orchestrator_judge_ || shutdown_) return;
  const auto findings = orchestrator_judge_->tick(
      std::chrono::steady_clock::now(), [this](std::size_t) -> std::optional<ProcessProbe> {
        // Probed every tick, lapse or not: under Fast DDS 2.9 a lapse may never be reported
        // (see liveness.hpp), and a gone orchestrator on this host is then still noticed.
        if (!orchestrator_ || orchestrator_->host != host_name()) return std::nullopt;
        return probe_process(orchestrator_->pid);
      });
  const std::string who = orchestrator_
                              ? "the orchestrator (pid " + std::to_string(orchestrator_->pid) +
                                    ", host " + orchestrator_->host + ")"
                              : std::string("the orchestrator");
  for (const auto& f : findings) {
    if (f.kind == LivenessJudge::Kind::lost) {
      orchestrator_lost_ = true;
      orchestrator_lost_why_ = who + ": " + f.detail;
      continue;
    }
    if (++orchestrator_events_ > kLivelinessEventsKept) continue;
    report_event(stepper_->next_step(),
                 f.kind == LivenessJudge::Kind::lapsed ? "orchestrator_liveliness_lapsed"
                                                       : "orchestrator_liveliness_regained",
                 who + ": " + f.detail);
  }
}

int ParticipantRuntime::run() {
  check_ports_complete();
  announce(ParticipantState::joined, "");
  {
    // Ready = every reader we depend on has matched its writer(s) and the orchestrator has
    // admitted this process under its name. Data topics are transient-local, so a sample
    // written before a late match still arrives.
    std::unique_lock<std::mutex> lock(mu_);
    auto all_matched = [&] {
      if (refused_) return true;
      // The run ended before this participant was ready (another one failed at its start):
      // nothing to wait for any more (the shutdown ends run() below).
      if (shutdown_) return true;
      if (!admitted_) return false;
      if (grant_reader_.matched_writers() < 1 || done_writer_.matched_readers() < 1) return false;
      for (const auto& in : inputs_)
        if (in->wired() && in->matched_writers() < 1) return false;
      return true;
    };
    if (!wait_until(lock, cv_, options_.ready_timeout, interruptible(), all_matched) &&
        !shutdown_) {
      std::string missing;
      for (const auto& in : inputs_)
        if (in->wired() && in->matched_writers() < 1) missing += " " + in->name();
      if (!admitted_) missing += " (no admission from the orchestrator)";
      const std::string why = "not all inputs matched within the ready timeout:" +
                              (missing.empty() ? std::string(" orchestrator") : missing);
      lock.unlock();
      announce(ParticipantState::failed, why);
      std::fprintf(stderr, "%s: %s\n", options_.name.c_str(), why.c_str());
      return signalled() ? kExitInterrupted : kExitNoOrchestrator;
    }
    if (refused_) {
      // Nothing was published under the name but the announcement the orchestrator refused.
      std::fprintf(stderr, "%s: refused: %s; exiting\n", options_.name.c_str(), refusal_.c_str());
      return kExitNameTaken;
    }
  }
  // Liveliness toward the orchestrator, with the scenario's lease; only once admitted, so a
  // refused process never counts as the name's liveliness.
  alive_writer_ = make_writer<Announcement>(*transport_, topics::alive(options_.name),
                                            topics::alive_qos(scenario_.faults.lease_ns));
  Announcement alive;  // what every write on our liveliness topic says
  alive.run_id = options_.run_id;
  alive.name = options_.name;
  alive.pid = static_cast<std::int32_t>(getpid());
  alive.host = host_name();
  alive_writer_.write(alive);
  {
    std::lock_guard<std::mutex> lock(mu_);
    stepping_ = true;
    progress_locked();  // a grant may already be here
  }
  announce(ParticipantState::ready, "");

  std::unique_lock<std::mutex> lock(mu_);
  const auto heartbeat = std::chrono::milliseconds(scenario_.faults.lease_ns / 2'000'000);
  auto last_heartbeat = std::chrono::steady_clock::now();
  while (!shutdown_ && !failed_ && !orchestrator_lost_ && !stepper_->swapped_out() &&
         !signalled()) {
    cv_.wait_for(lock, std::chrono::milliseconds(100));
    judge_orchestrator_locked();
    const auto now = std::chrono::steady_clock::now();
    if (now - last_heartbeat >= heartbeat) {
      // A sample on our liveliness topic every half lease: for the orchestrator, proof of
      // life after a lapse (a participant whose dones are implied sends nothing else).
      alive_writer_.write(alive);
      last_heartbeat = now;
    }
  }
  const bool failed = failed_;
  const bool lost = orchestrator_lost_ && !shutdown_;
  const bool swapped_out = stepper_->swapped_out() && !shutdown_ && !failed;
  const bool interrupted = !shutdown_ && !failed && !lost && !swapped_out;
  const StepIndex at = stepper_->next_step();
  const std::string failure = failure_;
  stepping_ = false;
  lock.unlock();

  if (finish_fn_) {
    try {
      finish_fn_();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: while finishing: %s\n", options_.name.c_str(), e.what());
    }
  }
  if (failed) {
    announce(ParticipantState::failed, failure);
    std::fprintf(stderr, "%s: step failed: %s\n", options_.name.c_str(), failure.c_str());
    // Stay until the orchestrator acknowledges with a shutdown (or disappears), so that the
    // failed done is delivered before this process's entities go away.
    lock.lock();
    wait_until(lock, cv_, std::chrono::milliseconds(5000), interruptible(),
               [&] { return shutdown_ || orchestrator_lost_; });
    return kExitStepFailed;
  }
  if (lost) {
    std::fprintf(stderr, "%s: lost the orchestrator at step %lld: %s; exiting\n",
                 options_.name.c_str(), static_cast<long long>(at), orchestrator_lost_why_.c_str());
    return kExitOrchestratorLost;
  }
  if (swapped_out) {
    std::fprintf(stderr, "%s: swapped out at step %lld (after_swap: exit); exiting\n",
                 options_.name.c_str(), static_cast<long long>(at));
    announce(ParticipantState::finished, "swapped out");
    return kExitOk;
  }
  if (interrupted) {
    announce(ParticipantState::failed, "interrupted by a signal");
    return kExitInterrupted;
  }
  announce(ParticipantState::finished, "");
  return kExitOk;
}

}  // namespace cosim

#pragma once
// The participant side of lock-step time. A service creates its ports, says what it does in the
// two phases of a step, and calls run():
//
//   outputs(k): compute and publish the outputs of step k. Runs once grant k has arrived and
//               every *feedthrough* input of step k is there.
//   update(k):  advance internal state over [t_k, t_k + h]. Runs once every input of step k is
//               there; then the runtime reports step k done.
//
// A participant with no feedthrough input (a plant, a delayed channel, a disturbance) publishes
// its outputs of step k+1 right after update(k), before reporting done: they depend only on
// its state, so consumers have them when grant k+1 arrives and the step's critical path is one
// hop shorter. Nothing runs ahead in simulated time: update(k+1) still waits for grant k+1.
//
// Lifecycle: constructed (RunConfig received) -> ports created -> run(): joined -> ready ->
// stepping -> finished | failed. Step logic runs on DDS listener threads, serialized by one mutex;
// an exception in it fails the step: the runtime reports a failed done with the message and
// run() returns a non-zero exit code.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/core/handler_cpu.hpp"
#include "cosim/core/held_samples.hpp"
#include "cosim/core/liveness.hpp"
#include "cosim/core/protocol_topics.hpp"
#include "cosim/core/record_batch.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/service_catalog.hpp"
#include "cosim/core/step_graph.hpp"
#include "cosim/protocol/event_timeline.hpp"
#include "cosim/protocol/participant_stepper.hpp"
#include "cosim/transport/transport.hpp"

namespace cosim {

struct StepContext {
  StepIndex step = 0;
  SimTimeNs t_ns = 0;
  SimTimeNs step_ns = 0;
  double t() const { return to_seconds(t_ns); }
  double h() const { return to_seconds(step_ns); }
};

// Exit codes of every service executable.
enum ExitCode : int {
  kExitOk = 0,
  kExitStepFailed = 1,
  kExitBadConfig = 2,
  kExitNoOrchestrator = 3,
  kExitOrchestratorLost = 4,
  // Refused by the orchestrator: another live process holds this participant's name in the run.
  kExitNameTaken = 5,
  kExitInterrupted = 130,
};

class ParticipantRuntime;

static_assert(protocol::ParticipantStepper::kMaxPromotionReach == topics::kMaxWindow + 1,
              "a standby's promotion reaches back a window and a step");

// Which instance's samples an input takes at step k. Without standbys that is always the wired
// participant; with them, the roster of step k says (see ParticipantRuntime::source_for).
class SourceResolver {
 public:
  virtual ~SourceResolver() = default;
  // The instance whose sample of step k this input takes, or nullptr when none is due (a
  // recorded standby that does not publish at k, or a lost participant).
  virtual const std::string* source_for(const std::string& wired, bool follow_role,
                                        StepIndex k) const = 0;
  virtual void report_stray(const std::string& input, const std::string& source,
                            StepIndex step) = 0;
};

class InputPortBase {
 public:
  virtual ~InputPortBase() = default;
  virtual bool has(StepIndex k) const = 0;
  virtual void drop_through(StepIndex k) = 0;
  virtual int matched_writers() const = 0;
  const std::string& name() const { return name_; }
  bool feedthrough() const { return feedthrough_; }
  bool wired() const { return wired_; }
  bool implies_grant() const { return implies_grant_; }

 protected:
  friend class ParticipantRuntime;
  std::string name_;
  bool feedthrough_ = false;
  bool wired_ = false;
  bool implies_grant_ = false;  // its samples of step k prove that step k was granted
  std::string source_;          // the wired participant
  bool follow_role_ = false;    // take the sample of whichever instance of its role is active
  SourceResolver* resolver_ = nullptr;
  // A recorder's input: its samples come in the source's record batches, not from a reader of
  // the data topic (ParticipantRuntime::record_feed).
  const Reader<RecordBatch>* batch_reader_ = nullptr;
  int batch_matched_writers() const { return batch_reader_->matched_writers(); }
};

template <class T>
class Input final : public InputPortBase {
 public:
  // The sample of step k (its part 0, the value at t_k); only valid in the phase where the
  // input is guaranteed (see above).
  const T& at(StepIndex k) const { return parts_at(k).front().value; }
  const SampleHeader& header_at(StepIndex k) const { return parts_at(k).front().header; }
  // Every part of the sample of step k, part 0 first (see SampleHeader): the sub-step values a
  // writer sent with it, at t_k + header.offset_ns.
  const std::vector<Stamped<T>>& parts_at(StepIndex k) const {
    return samples_.at(k).at(*resolver_->source_for(source_, follow_role_, k)).items;
  }
  // False when no sample is due at k (see SourceResolver); then at(k) must not be called.
  bool due(StepIndex k) const {
    return !wired_ || resolver_->source_for(source_, follow_role_, k) != nullptr;
  }
  bool has(StepIndex k) const override {
    if (!wired_) return true;
    const std::string* src = resolver_->source_for(source_, follow_role_, k);
    if (!src) return true;
    auto it = samples_.find(k);
    if (it == samples_.end()) return false;
    auto part = it->second.find(*src);
    return part != it->second.end() && part->second.complete();
  }
  void drop_through(StepIndex k) override {
    samples_.erase(samples_.begin(), samples_.upper_bound(k));
  }
  int matched_writers() const override {
    if (batch_reader_) return batch_matched_writers();
    return reader_ ? reader_.matched_writers() : 0;
  }

 private:
  friend class ParticipantRuntime;
  // The parts of one writer's sample of one step, by part index, as they arrive.
  struct Parts {
    std::vector<Stamped<T>> items;
    std::vector<char> seen;  // per part: arrived at least once
    std::size_t received = 0;
    bool complete() const { return received != 0 && received == items.size(); }
    void add(const Stamped<T>& s) {
      const std::size_t n = std::max<std::size_t>(s.header.parts, 1);
      if (items.size() != n) {  // first part seen, or a writer that changed its mind
        items.assign(n, Stamped<T>{});
        seen.assign(n, 0);
        received = 0;
      }
      if (s.header.part >= n) return;  // malformed: never completes, the deadline names it
      items[s.header.part] = s;
      // A part may come twice: a standby promoted at a step it computed in shadow republishes
      // that step's sample unmarked (Output::republish). The copy replaces the first; counted
      // twice, the sample would never be complete and a recorder of that instance would stall.
      if (!seen[s.header.part]) {
        seen[s.header.part] = 1;
        ++received;
      }
    }
  };
  std::map<StepIndex, std::map<std::string, Parts>> samples_;  // step -> source -> sample
  Reader<Stamped<T>> reader_;
};

// An input of an event type (is_event_type: a plan, a target): a value only when it changes.
// At step k it is there once the writer's promises settle k (protocol::EventTimeline); then
// latest(k) is the value that holds (the last one sent at a step <= k), or nullptr before the
// first one.
template <class T>
class EventInput final : public InputPortBase {
 public:
  const T* latest(StepIndex k) const {
    const Stream* s = stream_at(k);
    if (!s) return nullptr;
    const auto at = s->timeline.value_step(k);
    return at ? &s->values.at(*at).value : nullptr;
  }
  const SampleHeader* latest_header(StepIndex k) const {
    const Stream* s = stream_at(k);
    if (!s) return nullptr;
    const auto at = s->timeline.value_step(k);
    return at ? &s->values.at(*at).header : nullptr;
  }
  // A new value was sent at step k (then latest(k) is it).
  bool changed(StepIndex k) const {
    const Stream* s = stream_at(k);
    return s && s->timeline.changed_at(k);
  }
  // The writer's promise as far as it is known: nothing new before this step.
  StepIndex promised(StepIndex k) const {
    if (!wired_) return protocol::kNoMoreEvents;
    const Stream* s = stream_at(k);
    return s ? s->timeline.promised() : 0;
  }
  bool has(StepIndex k) const override {
    if (!wired_) return true;
    const std::string* src = resolver_->source_for(source_, follow_role_, k);
    if (!src) return true;
    auto it = streams_.find(*src);
    return it != streams_.end() && it->second.timeline.known(k);
  }
  void drop_through(StepIndex k) override {
    for (auto& [source, s] : streams_) {
      s.timeline.drop_before(k + 1);
      std::erase_if(s.values, [&](const auto& v) { return !s.timeline.values().count(v.first); });
    }
  }
  int matched_writers() const override {
    if (batch_reader_) return batch_matched_writers();
    return reader_ ? reader_.matched_writers() : 0;
  }

 private:
  friend class ParticipantRuntime;
  struct Stream {
    protocol::EventTimeline timeline;
    std::map<StepIndex, Stamped<T>> values;  // the samples with a value, by step
  };
  const Stream* stream_at(StepIndex k) const {
    if (!wired_) return nullptr;
    const std::string* src = resolver_->source_for(source_, follow_role_, k);
    if (!src) return nullptr;
    auto it = streams_.find(*src);
    return it == streams_.end() ? nullptr : &it->second;
  }
  std::map<std::string, Stream> streams_;  // per writing instance
  Reader<Stamped<T>> reader_;
};

class OutputPortBase {
 public:
  virtual ~OutputPortBase() = default;
  // Writes again, unmarked, the samples of every step from `from` on that it computed as a
  // standby (in shadow, or silently): promoted at a step it had already computed (a failover,
  // inside a lookahead window possibly several steps back), those outputs must count.
  virtual void republish(StepIndex from) = 0;
  // After outputs(k): an event port whose promises do not reach past k sends a promise-only
  // sample {k, k + 1}, so that its consumers can settle step k (EventPromise). Periodic ports
  // have nothing to do.
  virtual void cover(StepIndex /*k*/) {}
  // What an event port sent in the run ("plan: 3 values, 0 promise-only samples"), reported as
  // an `event_port` event at the last step; empty for periodic ports.
  virtual std::string summary() const { return ""; }
};

template <class T>
class Output final : public OutputPortBase {
 public:
  void publish(const StepContext& ctx, const T& value) { publish(ctx, value, {}); }
  // The sample of step k with sub-step parts (offsets non-zero, increasing): at most
  // kMaxSampleParts - 1 of them; more throw std::length_error (the step fails, named).
  void publish(const StepContext& ctx, const T& value, const std::vector<OffsetValue<T>>& extra) {
    if (extra.size() + 1 > kMaxSampleParts)
      throw std::length_error("output sample of step " + std::to_string(ctx.step) + " has " +
                              std::to_string(extra.size() + 1) + " parts, more than the " +
                              std::to_string(kMaxSampleParts) + " a sample may have");
    const auto parts = static_cast<std::uint16_t>(extra.size() + 1);
    last_.resize(parts);
    last_[0] = Stamped<T>{SampleHeader{ctx.step, *name_, !*active_, 0, 0, parts}, value};
    for (std::uint16_t i = 1; i < parts; ++i)
      last_[i] =
          Stamped<T>{SampleHeader{ctx.step, *name_, !*active_, extra[i - 1].offset_ns, i, parts},
                     extra[i - 1].value};
    // A standby holds what it computed, for a promotion that reaches back (republish); computed
    // as the active instance, nothing before can be promoted any more. A standby runs at most a
    // lookahead window past the first step not done by everyone, where a failover lands. Its
    // shadow samples go only to the recorder, in its record batch: consumers take the active
    // instance's samples (the roster of the step), and a promoted standby sends what they need
    // from then on, so on the data topic a shadow sample would only cost its consumers a
    // delivery per step.
    if (*active_) {
      for (const auto& s : last_) write(s);
      held_.clear();
    } else {
      if (*shadow_ && record_)
        for (const auto& s : last_) record_->add(port_, s);
      held_.hold(ctx.step, last_);
    }
  }
  void republish(StepIndex from) override {
    held_.send_from(from, [this](const Stamped<T>& s) { write(s); });
  }

 private:
  friend class ParticipantRuntime;
  // To the port's topic, and into the participant's record batch when a recorder records it.
  void write(const Stamped<T>& s) {
    writer_.write(s);
    if (record_) record_->add(port_, s);
  }
  std::string port_;
  RecordBatchBuilder* record_ = nullptr;
  const std::string* name_ = nullptr;
  const bool* active_ = nullptr;  // this instance is its role's active one at this step
  const bool* shadow_ = nullptr;  // a standby sends its samples (marked) to the recorder
  Writer<Stamped<T>> writer_;
  std::vector<Stamped<T>> last_;  // the parts of the last sample published
  HeldSamples<T> held_;           // computed as a standby
};

// An output of an event type: publish() sends a new value (in outputs(k): consumers of step k
// take it), with the promise that the port sends nothing more before `next_step`; promise()
// extends the promise without a value. A step that no promise covers gets a promise-only
// sample {k, k + 1} from the runtime (cover), so a writer that cannot see ahead still works,
// at the cost of one small sample per step. Breaking a promise throws std::logic_error (the
// step fails, named).
template <class T>
class EventOutput final : public OutputPortBase {
 public:
  void publish(const StepContext& ctx, const T& value, StepIndex next_step) {
    send(ctx.step, next_step, false, value);
  }
  void promise(const StepContext& ctx, StepIndex next_step) {
    send(ctx.step, next_step, true, T{});
  }
  StepIndex promised() const { return promise_.promised(); }
  // A standby's samples are already on the wire when it shadows (consumers keep every
  // instance's stream, EventInput). A silent one holds what it would have sent, and sends it
  // from the step it is promoted at (a failover inside a lookahead window may land several
  // steps back); with nothing held, it tells its promise at its first active step (cover).
  void republish(StepIndex from) override {
    held_.send_from(from, [this](const Stamped<T>& s) {
      write(s);
      told_ = true;
    });
  }
  void cover(StepIndex k) override {
    if (!told_ && *active_) {
      // Promoted from a silent standby: its consumers have heard nothing from it. What it holds
      // is its promise, re-sent as it stands (a stream that starts here accepts it).
      Stamped<T> s{
          SampleHeader{k, *name_, false, 0, 0, 1, std::max(promise_.promised(), k + 1), true}, T{}};
      write(s);
      ++promises_;
      told_ = true;
    }
    if (promise_.needs_promise(k)) send(k, k + 1, true, T{});
  }
  std::string summary() const override {
    return port_ + ": " + std::to_string(values_) + (values_ == 1 ? " value, " : " values, ") +
           std::to_string(promises_) + " promise-only sample" + (promises_ == 1 ? "" : "s");
  }

 private:
  friend class ParticipantRuntime;
  void send(StepIndex step, StepIndex next_step, bool promise_only, const T& value) {
    promise_.check(step, next_step);
    Stamped<T> s{SampleHeader{step, *name_, !*active_, 0, 0, 1, next_step, promise_only}, value};
    const bool written = *active_ || *shadow_;
    if (written) write(s);  // throws WireBoundError: nothing promised
    if (written)
      held_.clear();
    else
      held_.add(step, s);
    promise_.sent(step, next_step);
    told_ = written;  // a written sample carries the promise as it now stands
    ++(promise_only ? promises_ : values_);
  }
  void write(const Stamped<T>& s) {  // as Output::write
    writer_.write(s);
    if (record_) record_->add(port_, s);
  }
  RecordBatchBuilder* record_ = nullptr;
  std::string port_;
  bool told_ = true;  // consumers hold the current promise (false: a silent standby's)
  std::int64_t values_ = 0;
  std::int64_t promises_ = 0;
  const std::string* name_ = nullptr;
  const bool* active_ = nullptr;
  const bool* shadow_ = nullptr;
  Writer<Stamped<T>> writer_;
  protocol::EventPromise promise_;
  HeldSamples<T> held_;  // a silent standby's
};

struct ParticipantOptions {
  std::string name;
  std::string run_id;
  Vendor vendor = Vendor::cyclone;
  std::uint32_t domain = 0;
  std::string security_dir;  // DDS-Security: the run's `cosim pki` directory ("" = off)
  std::chrono::milliseconds config_timeout{30000};
  std::chrono::milliseconds ready_timeout{30000};
};

class ParticipantRuntime final : private SourceResolver, private protocol::StepInputs {
 public:
  // Connects and waits for the orchestrator's RunConfig; throws std::runtime_error on timeout,
  // ScenarioError if this participant is not in the scenario.
  explicit ParticipantRuntime(ParticipantOptions options);
  // A runtime that only checks (`cosim validate`, and `cosim run` before it starts anything):
  // participant `name` of `scenario` on an in-process transport that nobody else is on. A
  // service's set-up may run on it, to see what it refuses; run() must not be called.
  struct CheckOnly {};
  ParticipantRuntime(const Scenario& scenario, const std::string& name, CheckOnly);
  ~ParticipantRuntime();
  ParticipantRuntime(const ParticipantRuntime&) = delete;
  ParticipantRuntime& operator=(const ParticipantRuntime&) = delete;

  const RunConfig& config() const { return config_; }
  const Scenario& scenario() const { return scenario_; }
  const ParticipantSpec& self() const { return *self_; }
  const Settings& settings() const { return self_->settings; }
  const ServiceSpec& service() const { return *service_; }
  const std::string& name() const { return options_.name; }
  Transport& transport() { return *transport_; }

  // An input port as wired in the scenario (unwired optional inputs always "have" their sample
  // and must not be read). Create every port before run().
  template <class T>
  Input<T>& input(const std::string& name);
  // Subscribes to an arbitrary signal "source.port" (the recorder's way in): needed for update.
  // Its samples come in the source's record batches (RecordBatch), not from the data topic.
  template <class T>
  Input<T>& signal_input(const std::string& signal);
  template <class T>
  Output<T>& output(const std::string& name);
  // The same for ports of an event type (is_event_type): EventInput / EventOutput above.
  template <class T>
  EventInput<T>& event_input(const std::string& name);
  template <class T>
  EventInput<T>& event_signal_input(const std::string& signal);
  template <class T>
  EventOutput<T>& event_output(const std::string& name);
  // The sampling lags (ns, each in (0, step)) that this participant's consumers need on output
  // `port`: for each lag f, the sample of step k should carry the value at t_k - f as a part
  // with offset -f (see SampleHeader). Empty for almost every port; delayed sensor channels ask
  // for it (ServiceSpec::sample_lags).
  std::vector<SimTimeNs> sample_lags(const std::string& port) const;

  void on_outputs(std::function<void(const StepContext&)> f) { outputs_fn_ = std::move(f); }
  void on_update(std::function<void(const StepContext&)> f) { update_fn_ = std::move(f); }
  void on_finish(std::function<void()> f) { finish_fn_ = std::move(f); }
  // Runs on the step thread right before this participant reports step k done: what must be
  // on disk before the orchestrator may count step k completed (the recorder flushes its files
  // here, once per done rather than once per step). An exception fails step k.
  void on_before_done(std::function<void(StepIndex)> f) { before_done_fn_ = std::move(f); }
  // State handover (swap, failover): `export_fn` gives the participant's internal state after a
  // step, `import_fn` takes one exported by another instance of the same service and `version`.
  // Both run on the step thread. A service with no memory says so with declare_memoryless().
  void on_state(std::function<std::vector<std::uint8_t>()> export_fn,
                std::function<void(const std::vector<std::uint8_t>&)> import_fn,
                std::uint32_t version);
  void declare_memoryless();

  // Puts an event in the run's record (manifest.json "events"), e.g. a limit that became
  // active. Callable from the step handlers. `detail` is cut to 1000 characters.
  void report_event(StepIndex step, const std::string& kind, const std::string& detail);

  // Joins, steps until shutdown, returns an ExitCode.
  int run();
  // Throws ScenarioError unless the set-up did what the catalog entry declares: every output
  // and every wired input created (a port the catalog does not know, or of another type, is
  // refused when it is created), and an update() only if the entry says it has one. run()
  // checks it first.
  void check_ports_complete() const;

 private:
  // `from_batches`: a recorder's input, fed by the source's record batches (record_feed).
  template <class T>
  Input<T>& make_input(const std::string& port_name, const std::string& source,
                       const std::string& source_port, bool feedthrough, bool follow_role,
                       bool from_batches);
  // What a sample arriving on an input does (under mu_), whether it came from the data topic
  // or in a record batch.
  template <class T>
  void take_sample_locked(Input<T>& in, const Stamped<T>& s);
  template <class T>
  void take_event_locked(EventInput<T>& in, const Stamped<T>& s);
  // The record batches of participant `source`, read once for all the inputs that record it:
  // each entry goes to the port it names. A recorded port's samples reach the recorder only
  // this way (the recorder has no reader of the data topics).
  struct RecordFeed {
    std::string source;
    Reader<RecordBatch> reader;
    std::map<std::string, std::function<void(const std::uint8_t*, std::size_t)>> ports;
  };
  RecordFeed& record_feed(const std::string& source);
  // A wired input's way in: the source's record batches (from_batches) or the data topic.
  // `take` is what one of its samples does (called under mu_).
  template <class T, class Port, class Take>
  void subscribe_port(Port& port, const std::string& source, const std::string& source_port,
                      bool from_batches, Take take);
  void on_record_batch(RecordFeed& feed, const RecordBatch& b);
  void on_shutdown(const Shutdown& s);
  // Whether a signal to the process (Ctrl-C) ends this participant's waits and its run: a
  // process of its own, yes; a thread of an in-process run, no: its orchestrator, in the same
  // process, handles the signal and ends the run with a Shutdown, so the run's failure is the
  // interruption, not a participant that gave up.
  bool interruptible() const { return options_.vendor != Vendor::inproc; }
  bool signalled() const;
  // Sends the recorded samples written since the last batch (flush_records).
  void flush_records_locked(StepIndex k);
  // Sends `entries` (RecordBatchBuilder's) as this participant's batch through `last_step`.
  void send_records_locked(StepIndex last_step, std::string entries);
  // Where an input reads from (the scenario's wire, or a recorder's "source.port" signal).
  struct PortWiring {
    std::string source, port;
    bool feedthrough = false;
  };
  PortWiring wiring_of(const std::string& input) const;
  // What the constructors share once the scenario is known.
  void set_up_from_scenario();
  // A port the set-up creates must be the catalog's, with the catalog's type (ServiceSpec).
  void check_declared_input(const std::string& name, TypeId type) const;
  void check_declared_output(const std::string& name, TypeId type);
  static PortWiring signal_wiring(const std::string& signal);
  template <class T, class Port>
  void attach_output(Port& out, const std::string& name);
  // The fields every input port has, from its wiring.
  void wire_port(InputPortBase& port, const std::string& name, const std::string& source,
                 bool feedthrough, bool follow_role);
  // Whether a data sample that arrived on `input` counts: from the wired source (or another
  // instance of its role, on a recorder's per-instance input; anything else is a stray,
  // reported) and, without standbys, not a standby's shadow sample. Called under mu_.
  bool admits_locked(const std::string& input, const std::string& wired, bool follow_role,
                     const SampleHeader& h);
  template <class T>
  EventInput<T>& make_event_input(const std::string& port_name, const std::string& source,
                                  const std::string& source_port, bool feedthrough,
                                  bool follow_role, bool from_batches);
  void announce(ParticipantState state, const std::string& detail);
  void on_grant(const StepGrant& g);
  // Asks the stepper what to do next and does it, until it says wait (or a step fails).
  void progress_locked();
  // Carries out one action of the stepper (throws what the service's handlers throw).
  void execute_locked(const protocol::StepAction& a);
  void apply_locked(const protocol::StepperEffects& fx);
  StepContext context(StepIndex k) const;
  void fail_locked(StepIndex k, const std::string& why);
  // Confirms a lapse of the orchestrator's liveliness before believing it (see run()).
  void judge_orchestrator_locked();
  // SourceResolver
  const std::string* source_for(const std::string& wired, bool follow_role,
                                StepIndex k) const override;
  void report_stray(const std::string& input, const std::string& source, StepIndex step) override;
  bool accepts_source(const std::string& wired, bool follow_role, const std::string& source) const;
  void on_roster(const Roster& r);
  std::string export_state_locked() const;
  // StepInputs
  bool feedthrough_ready(StepIndex k) const override;
  bool all_ready(StepIndex k) const override;
  bool any_feedthrough() const override { return any_feedthrough_; }

  ParticipantOptions options_;
  std::unique_ptr<Transport> transport_;
  RunConfig config_;
  Scenario scenario_;
  const ParticipantSpec* self_ = nullptr;
  const ServiceSpec* service_ = nullptr;
  StepRole role_;

  Writer<Announcement> announce_writer_;
  Writer<StepDone> done_writer_;
  Writer<ParticipantEvent> event_writer_;
  Reader<RunConfig> config_reader_;
  Reader<StepGrant> grant_reader_;
  Reader<Shutdown> shutdown_reader_;
  Reader<Roster> roster_reader_;
  Writer<Announcement> alive_writer_;  // liveliness toward the orchestrator (scenario's lease)
  Reader<Announcement> orchestrator_alive_reader_;  // its liveliness, pid and host
  Reader<Announcement> admission_reader_;

  std::vector<std::unique_ptr<InputPortBase>> inputs_;
  std::vector<std::shared_ptr<OutputPortBase>> outputs_;
  std::set<std::string> declared_outputs_;  // created by the set-up (checked)
  // Record batches: this participant's ports that a recorder records, what they wrote since the
  // last batch, and where batches go; the feeds a recorder reads them from.
  std::set<std::string> recorded_ports_;
  RecordBatchBuilder record_batch_;
  Writer<RecordBatch> record_writer_;
  std::map<std::string, std::unique_ptr<RecordFeed>> record_feeds_;

  std::function<void(const StepContext&)> outputs_fn_;
  std::function<void(const StepContext&)> update_fn_;
  std::function<void()> finish_fn_;
  std::function<void(StepIndex)> before_done_fn_;
  HandlerCpu handler_cpu_;  // $COSIM_MEASURE_HANDLERS: the CPU its outputs()/update() take
  std::function<std::vector<std::uint8_t>()> export_fn_;
  std::function<void(const std::vector<std::uint8_t>&)> import_fn_;
  std::uint32_t state_version_ = 0;
  bool memoryless_ = false;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool have_config_ = false;
  bool stepping_ = false;
  bool any_feedthrough_ = false;
  // The participant's side of the protocol (grants, rosters, which phase of which step runs
  // next): a pure state machine, created once the scenario is known.
  std::unique_ptr<protocol::ParticipantStepper> stepper_;
  bool failed_ = false;
  std::string failure_;
  bool shutdown_ = false;
  Shutdown shutdown_msg_;
  int alive_orchestrators_ = 0;
  bool orchestrator_lost_ = false;
  std::string orchestrator_lost_why_;
  std::optional<Announcement> orchestrator_;  // its pid and host, from kOrchestratorAlive
  std::unique_ptr<LivenessJudge> orchestrator_judge_;
  int orchestrator_events_ = 0;  // liveliness events reported (bounded)
  bool admitted_ = false;
  bool refused_ = false;
  std::string refusal_;

  // Roster (only with standbys: dynamic_roster_): see ParticipantStepper.
  bool dynamic_roster_ = false;
  bool multi_instance_ = false;  // this participant's role has several instances
  std::set<std::string> strays_reported_;
};

// ---- templates ----

template <class T>
void ParticipantRuntime::take_sample_locked(Input<T>& in, const Stamped<T>& s) {
  if (!admits_locked(in.name_, in.source_, in.follow_role_, s.header)) return;
  if (!stepper_->wants_step(s.header.step)) return;
  in.samples_[s.header.step][s.header.source].add(s);
  if (in.implies_grant_ && !s.header.shadow) stepper_->on_implied_grant(s.header.step);
  progress_locked();
}

template <class T>
void ParticipantRuntime::take_event_locked(EventInput<T>& in, const Stamped<T>& s) {
  if (!admits_locked(in.name_, in.source_, in.follow_role_, s.header)) return;
  auto& stream = in.streams_[s.header.source];
  const auto added = stream.timeline.add(s.header.step, s.header.next_step, !s.header.promise_only);
  if (added != protocol::EventTimeline::Added::accepted) {
    report_event(s.header.step, "event_refused",
                 "input '" + in.name_ + "': sample of step " + std::to_string(s.header.step) +
                     " from '" + s.header.source +
                     (added == protocol::EventTimeline::Added::broke_promise
                          ? "' breaks its promise of nothing before step " +
                                std::to_string(stream.timeline.promised())
                          : "' promises nothing after itself"));
    return;
  }
  if (!s.header.promise_only) stream.values[s.header.step] = s;
  progress_locked();
}

template <class T, class Port, class Take>
void ParticipantRuntime::subscribe_port(Port& port, const std::string& source,
                                        const std::string& source_port, bool from_batches,
                                        Take take) {
  if (from_batches) {
    RecordFeed& feed = record_feed(source);
    port.batch_reader_ = &feed.reader;
    std::lock_guard<std::mutex> lock(mu_);
    feed.ports[source_port] = [take](const std::uint8_t* data, std::size_t size) {
      take(cdr::decode<T>(data, size));
    };
    return;
  }
  port.reader_ =
      make_reader<Stamped<T>>(*transport_, topics::data(scenario_.topic_owner(source), source_port),
                              topics::data_qos(), [this, take](const Stamped<T>& s) {
                                std::lock_guard<std::mutex> lock(mu_);
                                take(s);
                              });
}

template <class T>
Input<T>& ParticipantRuntime::make_input(const std::string& port_name, const std::string& source,
                                         const std::string& source_port, bool feedthrough,
                                         bool follow_role, bool from_batches) {
  auto port = std::make_unique<Input<T>>();
  Input<T>* raw = port.get();
  wire_port(*raw, port_name, source, feedthrough, follow_role);
  for (const auto& n : role_.grant_implying_inputs)
    if (n == port_name) raw->implies_grant_ = true;
  if (raw->wired_)
    subscribe_port<T>(*raw, source, source_port, from_batches,
                      [this, raw](const Stamped<T>& s) { take_sample_locked(*raw, s); });
  inputs_.push_back(std::move(port));
  return *raw;
}

template <class T>
EventInput<T>& ParticipantRuntime::make_event_input(const std::string& port_name,
                                                    const std::string& source,
                                                    const std::string& source_port,
                                                    bool feedthrough, bool follow_role,
                                                    bool from_batches) {
  auto port = std::make_unique<EventInput<T>>();
  EventInput<T>* raw = port.get();
  wire_port(*raw, port_name, source, feedthrough, follow_role);
  if (raw->wired_)
    subscribe_port<T>(*raw, source, source_port, from_batches,
                      [this, raw](const Stamped<T>& s) { take_event_locked(*raw, s); });
  inputs_.push_back(std::move(port));
  return *raw;
}

template <class T>
EventInput<T>& ParticipantRuntime::event_input(const std::string& name) {
  check_declared_input(name, TypeIdOf<Stamped<T>>::value);
  const PortWiring w = wiring_of(name);
  return make_event_input<T>(name, w.source, w.port, w.feedthrough, true, false);
}

template <class T>
EventInput<T>& ParticipantRuntime::event_signal_input(const std::string& signal) {
  const PortWiring w = signal_wiring(signal);
  return make_event_input<T>(signal, w.source, w.port, false, false, true);
}

template <class T>
EventOutput<T>& ParticipantRuntime::event_output(const std::string& name) {
  check_declared_output(name, TypeIdOf<Stamped<T>>::value);
  auto out = std::make_shared<EventOutput<T>>();
  attach_output<T>(*out, name);
  outputs_.push_back(out);
  return *out;
}

template <class T>
Input<T>& ParticipantRuntime::input(const std::string& name) {
  check_declared_input(name, TypeIdOf<Stamped<T>>::value);
  const PortWiring w = wiring_of(name);
  return make_input<T>(name, w.source, w.port, w.feedthrough, true, false);
}

template <class T>
Input<T>& ParticipantRuntime::signal_input(const std::string& signal) {
  const PortWiring w = signal_wiring(signal);
  return make_input<T>(signal, w.source, w.port, false, false, true);
}

template <class T>
Output<T>& ParticipantRuntime::output(const std::string& name) {
  check_declared_output(name, TypeIdOf<Stamped<T>>::value);
  auto out = std::make_shared<Output<T>>();
  attach_output<T>(*out, name);
  outputs_.push_back(out);
  return *out;
}

template <class T, class Port>
void ParticipantRuntime::attach_output(Port& out, const std::string& name) {
  out.name_ = &options_.name;  // the runtime outlives its ports
  out.active_ = stepper_->active_flag();
  out.shadow_ = stepper_->shadow_flag();
  out.port_ = name;
  if (recorded_ports_.count(name)) out.record_ = &record_batch_;
  out.writer_ = make_writer<Stamped<T>>(
      *transport_, topics::data(scenario_.topic_owner(options_.name), name), topics::data_qos());
}

}  // namespace cosim

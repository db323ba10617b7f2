// The orchestrator's protocol core (cosim/protocol/step_coordinator.hpp), rule by rule: events
// in, actions out, time passed in by the test. No DDS, no threads, no processes.
#include "cosim/protocol/step_coordinator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace cosim::protocol {
namespace {

using namespace std::chrono_literals;

constexpr SimTimeNs kStep = 5'000'000;

ExpectedParticipant participant(const std::string& name, const std::string& role = "") {
  ExpectedParticipant e;
  e.name = name;
  e.role = role.empty() ? name : role;
  e.service = name + "_service";
  return e;
}

// plant <- controller <- sensor <- plant, and a recorder: the CMG loop's shape. The controller
// has no update (its done is implied), the sensor's grant is implied by the plant's samples.
std::vector<ExpectedParticipant> loop() {
  auto plant = participant("plant");
  plant.sources = {"controller"};
  auto sensor = participant("sensor");
  sensor.sources = {"plant"};
  sensor.needs_grant = false;
  auto controller = participant("controller");
  controller.sources = {"sensor"};
  controller.reports_done = false;
  controller.needs_grant = false;
  auto recorder = participant("recorder");
  recorder.sources = {"plant", "sensor", "controller"};
  return {plant, sensor, controller, recorder};
}

// The loop with a standby controller `controller_b` (same role) and the given policy.
std::vector<ExpectedParticipant> loop_with_standby(const std::string& policy,
                                                   bool same_service = true) {
  auto v = loop();
  v[2].fault_policy = policy;
  auto b = v[2];
  b.name = "controller_b";
  b.standby = true;
  if (!same_service) b.service = "other_law";
  v.push_back(b);
  return v;
}

CoordinatorRules rules(StepIndex steps = 10) {
  CoordinatorRules r;
  r.run_id = "t";
  r.step_ns = kStep;
  r.steps = steps;
  r.this_host = "here";
  return r;
}

Announcement announce(const std::string& name, int pid,
                      ParticipantState s = ParticipantState::ready,
                      const std::string& host = "here") {
  Announcement a;
  a.run_id = "t";
  a.name = name;
  a.pid = pid;
  a.host = host;
  a.state = s;
  return a;
}

StepDone done(const std::string& name, StepIndex k, const std::string& state = "") {
  StepDone d;
  d.name = name;
  d.step = k;
  d.state = state;
  return d;
}

std::vector<std::string> granted_to(const StepCoordinator& c, const CoordinatorActions& a,
                                    StepIndex k) {
  std::vector<std::string> names;
  for (const auto& g : a.grants)
    if (g.grant.step == k) names.push_back(c.expected()[g.to].name);
  return names;
}

const StepGrant* grant_for(const StepCoordinator& c, const CoordinatorActions& a,
                           const std::string& name) {
  for (const auto& g : a.grants)
    if (c.expected()[g.to].name == name) return &g.grant;
  return nullptr;
}

const nlohmann::json* event_of(const StepCoordinator& c, const std::string& kind) {
  for (const auto& e : c.run_events())
    if (e["kind"] == kind) return &e;
  return nullptr;
}

// A request to make controller_b the active controller at `at_step` (-1: the first step it can
// land on).
SwapRequest swap_to_b(const std::string& id, StepIndex at_step) {
  SwapRequest r;
  r.request_id = id;
  r.role = "controller";
  r.to = "controller_b";
  r.at_step = at_step;
  return r;
}

// Drives steps [from, to) to completion: every reporter reports, in order.
void complete_steps(StepCoordinator& c, StepIndex from, StepIndex to) {
  for (StepIndex k = from; k < to; ++k) {
    ASSERT_EQ(c.current(), k);
    for (std::size_t i = 0; i < c.expected().size(); ++i) {
      if (!c.expected()[i].reports_done || !c.present(i)) continue;
      CoordinatorActions out;
      c.on_done(done(c.expected()[i].name, k, "00"), out);
    }
  }
}

const Time t0{};

TEST(StepCoordinatorLockStep, GrantsStepZeroToEveryoneThenOnlyWhoNeedsIt) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  c.start(t0, out);
  EXPECT_EQ(granted_to(c, out, 0),
            (std::vector<std::string>{"plant", "sensor", "controller", "recorder"}));
  out.clear();
  c.on_done(done("plant", 0), out);
  EXPECT_TRUE(out.grants.empty()) << "step 1 must wait for every reporter";
  c.on_done(done("sensor", 0), out);
  EXPECT_TRUE(out.grants.empty());
  c.on_done(done("recorder", 0), out);
  ASSERT_TRUE(out.completed_step.has_value());
  EXPECT_EQ(*out.completed_step, 0);
  // Sensor and controller learn of step 1 from the samples they read (implied grants).
  EXPECT_EQ(granted_to(c, out, 1), (std::vector<std::string>{"plant", "recorder"}));
  EXPECT_EQ(c.current(), 1);
  EXPECT_EQ(c.completed(), 1);
}

TEST(StepCoordinatorLockStep, IgnoresDuplicateStaleAndImpliedDones) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  c.start(t0, out);
  out.clear();
  c.on_done(done("plant", 0), out);
  c.on_done(done("plant", 0), out);       // duplicate
  c.on_done(done("controller", 0), out);  // implied: not counted
  c.on_done(done("sensor", 0), out);
  EXPECT_FALSE(out.completed_step) << "the recorder has not reported";
  c.on_done(done("recorder", 5), out);  // not the current step
  EXPECT_FALSE(out.completed_step);
  c.on_done(done("stranger", 0), out);  // not in the roster
  EXPECT_FALSE(out.completed_step);
  c.on_done(done("recorder", 0), out);
  EXPECT_TRUE(out.completed_step);
}

TEST(StepCoordinatorLockStep, FinishesAfterTheLastStepWithoutGrantingPastIt) {
  StepCoordinator c(loop(), rules(3));
  CoordinatorActions out;
  c.start(t0, out);
  complete_steps(c, 0, 2);
  out.clear();
  for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, 2), out);
  EXPECT_TRUE(c.finished());
  EXPECT_EQ(c.completed(), 3);
  EXPECT_TRUE(out.grants.empty());
  // A failure reported while the participants flush is still kept (not a clean run).
  StepDone f = done("recorder", 2);
  f.status = StepStatus::failed;
  f.detail = "disk full";
  c.on_done(f, out);
  EXPECT_NE(c.failure().find("disk full"), std::string::npos);
}

TEST(StepCoordinatorLockStep, AFailedDoneFailsTheRunAtThatStep) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  c.start(t0, out);
  StepDone f = done("plant", 0);
  f.status = StepStatus::failed;
  f.detail = "NaN command";
  out.clear();
  c.on_done(f, out);
  EXPECT_EQ(c.failure(), "participant 'plant' failed at step 0: NaN command");
  EXPECT_EQ(c.failed_participant(), "plant");
  c.on_done(done("sensor", 0), out);
  c.on_done(done("recorder", 0), out);
  EXPECT_FALSE(out.completed_step) << "no step completes past a failure";
}

TEST(StepCoordinatorLockStep, ResendsTheGrantAfterSilenceAndTheFirstCauseWins) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  c.start(t0, out);
  out.clear();
  c.tick(t0 + 100ms, {}, out);
  EXPECT_TRUE(out.grants.empty());
  c.tick(t0 + 600ms, {}, out);
  EXPECT_EQ(granted_to(c, out, 0).size(), 4u) << "a re-send goes to everyone present";
  c.fail("child exited", "plant");
  c.fail("second cause", "sensor");
  EXPECT_EQ(c.failure(), "child exited");
}

TEST(StepCoordinatorPacing, HoldsACompletedStepUntilReleased) {
  auto r = rules();
  r.paced = true;
  StepCoordinator c(loop(), r);
  CoordinatorActions out;
  c.start(t0, out);
  out.clear();
  for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, 0), out);
  EXPECT_TRUE(out.completed_step);
  EXPECT_TRUE(out.grants.empty());
  EXPECT_TRUE(c.grant_pending());
  out.clear();
  c.release_next(out);
  EXPECT_EQ(granted_to(c, out, 1), (std::vector<std::string>{"plant", "recorder"}));
  EXPECT_FALSE(c.grant_pending());
}

TEST(StepCoordinatorSwap, AScheduledSwapLandsOnItsBoundaryWithTheStateHandedOver) {
  auto r = rules();
  r.swaps = {ScheduledSwapRequest{3, "controller", "controller_b", false}};
  StepCoordinator c(loop_with_standby("abort"), r);
  CoordinatorActions out;
  c.start(t0, out);
  EXPECT_EQ(c.roster().version, 1u);
  // The controller reports its state in dones only as a member of a role with standbys; here
  // it is implied, so give it the state the way a reporting instance would.
  out.clear();
  complete_steps(c, 0, 2);
  EXPECT_EQ(c.roster().version, 1u) << "nothing changes before step 3";
  out.clear();
  c.on_done(done("controller", 2, "abcd"), out);  // the state after step 2
  for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, 2), out);
  ASSERT_EQ(out.rosters.size(), 1u);
  EXPECT_EQ(out.rosters[0].version, 2u);
  EXPECT_EQ(out.rosters[0].effective_step, 3);
  EXPECT_FALSE(out.rosters[0].entries[2].active);
  EXPECT_TRUE(out.rosters[0].entries[4].active);
  // The roster changed: step 3 goes to everyone, under version 2, with the handover.
  EXPECT_EQ(granted_to(c, out, 3).size(), 5u);
  const StepGrant* g = grant_for(c, out, "controller_b");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->roster_version, 2u);
  EXPECT_EQ(g->handover_from, "controller");
  EXPECT_EQ(g->handover, "abcd");
  EXPECT_TRUE(grant_for(c, out, "controller")->handover.empty());
  const auto* e = event_of(c, "swap");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ((*e)["step"], 3);
  EXPECT_EQ((*e)["from"], "controller");
}

TEST(StepCoordinatorSwap, ARequestedSwapIsRepliedAndLandsAtTheFirstStepStartingAtItsTime) {
  StepCoordinator c(loop_with_standby("abort"), rules());
  CoordinatorActions out;
  c.start(t0, out);
  SwapRequest r;
  r.request_id = "q1";
  r.role = "controller";
  r.to = "controller_b";
  r.at_time_ns = 2 * kStep + 1;  // inside step 2: the first step starting at or after it is 3
  out.clear();
  c.on_swap_request(r, out);
  // Step 3 is past the next boundary (step 1): answered at once, "scheduled", not when it lands
  // (which may be minutes of wall time away: the asker timed out before).
  ASSERT_EQ(out.swap_replies.size(), 1u);
  EXPECT_TRUE(out.swap_replies[0].accepted);
  EXPECT_EQ(out.swap_replies[0].step, 3);
  EXPECT_EQ(out.swap_replies[0].detail, kSwapScheduled);
  EXPECT_EQ(out.swap_replies[0].request_id, "q1");
  complete_steps(c, 0, 2);
  out.clear();
  for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, 2), out);
  EXPECT_TRUE(out.swap_replies.empty()) << "answered once";
  ASSERT_EQ(out.rosters.size(), 1u);
  EXPECT_EQ(out.rosters[0].effective_step, 3);
}

TEST(StepCoordinatorSwap, ARequestForTheNextBoundaryIsAnsweredWhenItLands) {
  StepCoordinator c(loop_with_standby("abort"), rules());
  CoordinatorActions out;
  c.start(t0, out);
  out.clear();
  c.on_swap_request(swap_to_b("q2", -1), out);
  EXPECT_TRUE(out.swap_replies.empty()) << "the next step: answered when it lands";
  for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, 0), out);
  ASSERT_EQ(out.swap_replies.size(), 1u);
  EXPECT_TRUE(out.swap_replies[0].accepted);
  EXPECT_EQ(out.swap_replies[0].step, 1);
  EXPECT_EQ(out.swap_replies[0].detail, "applied at step 1");
}

TEST(StepCoordinatorSwap, RefusesWhatCannotBeDoneWithTheReason) {
  StepCoordinator c(loop_with_standby("abort", /*same_service=*/false), rules(10));
  CoordinatorActions out;
  c.start(t0, out);
  complete_steps(c, 0, 4);
  auto ask = [&](SwapRequest r) {
    out.clear();
    r.request_id = "q";
    if (r.role.empty()) r.role = "controller";
    c.on_swap_request(r, out);
    return out.swap_replies.empty() ? std::string("(pending)") : out.swap_replies[0].detail;
  };
  SwapRequest r;
  r.to = "nobody";
  EXPECT_EQ(ask(r), "'nobody' is not a participant of this run");
  r.to = "plant";
  EXPECT_EQ(ask(r), "'plant' is not an instance of role 'controller'");
  r.role = "nosuchrole";
  r.to = "controller_b";
  EXPECT_EQ(ask(r),
            "no role 'nosuchrole' in this run (roles: plant, sensor, controller, recorder)");
  r.role = "";
  r.to = "controller";
  EXPECT_EQ(ask(r), "'controller' is already the active instance of role 'controller'");
  r.to = "controller_b";
  r.at_step = 2;
  EXPECT_EQ(ask(r), "step 2 has already started (the run is at step 4)");
  r.at_step = 10;
  EXPECT_EQ(ask(r), "step 10 is past the end of the run (10 steps)");
  r.at_step = -1;
  r.strict = true;
  EXPECT_EQ(ask(r),
            "strict: 'controller' (service controller_service) cannot hand its state to "
            "'controller_b' (service other_law)");
  EXPECT_NE(event_of(c, "swap_refused"), nullptr);
}

TEST(StepCoordinatorSwap, APendingRequestIsRefusedWhenTheRunEndsFirst) {
  StepCoordinator c(loop_with_standby("abort"), rules(10));
  CoordinatorActions out;
  c.start(t0, out);
  c.on_swap_request(swap_to_b("next", -1), out);  // answered when it lands
  c.on_swap_request(swap_to_b("late", 8), out);   // answered "scheduled" at once
  c.fail("interrupted");
  out.clear();
  c.end(out);
  ASSERT_EQ(out.swap_replies.size(), 1u);
  EXPECT_EQ(out.swap_replies[0].request_id, "next");
  EXPECT_FALSE(out.swap_replies[0].accepted);
  EXPECT_EQ(out.swap_replies[0].detail, "the run ended before step 1");
  // The scheduled one's asker is gone: the run's record tells.
  const auto* e = event_of(c, "swap_refused");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ((*e)["detail"], "the run ended before step 8");
}

TEST(StepCoordinatorFaults, FailoverPromotesTheStandbyAndGrantsTheUnfinishedStepAgain) {
  StepCoordinator c(loop_with_standby("failover"), rules());
  CoordinatorActions out;
  c.start(t0, out);
  complete_steps(c, 0, 3);
  c.on_done(done("controller", 2, "beef"), out);  // its last done, the state after step 2
  out.clear();
  c.on_done(done("plant", 3), out);
  const std::string abort = c.on_lost(2, "process exited (code 137)", t0, out);
  EXPECT_EQ(abort, "");
  EXPECT_TRUE(c.failure().empty());
  ASSERT_EQ(out.rosters.size(), 1u);
  EXPECT_FALSE(out.rosters[0].entries[2].present);
  EXPECT_TRUE(out.rosters[0].entries[4].active);
  // Step 3 again, to everyone present (the plant's done of step 3 is kept), and the promoted
  // standby gets the lost instance's state after step 2.
  EXPECT_EQ(granted_to(c, out, 3),
            (std::vector<std::string>{"plant", "sensor", "recorder", "controller_b"}));
  EXPECT_EQ(grant_for(c, out, "controller_b")->handover, "beef");
  EXPECT_EQ(out.verdicts, (std::vector<std::size_t>{2}));
  const auto* e = event_of(c, "failover");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ((*e)["to"], "controller_b");
  EXPECT_EQ((*e)["step"], 3);
  // A second verdict on the same participant changes nothing.
  out.clear();
  EXPECT_EQ(c.on_lost(2, "again", t0, out), "");
  EXPECT_TRUE(out.empty());
  // The step completes with the new instance in place.
  for (const char* n : {"sensor", "recorder"}) c.on_done(done(n, 3), out);
  EXPECT_TRUE(out.completed_step);
}

TEST(StepCoordinatorFaults, FailoverWithoutAStandbyAbortsNamingTheParticipant) {
  auto v = loop();
  v[2].fault_policy = "failover";
  StepCoordinator c(v, rules());
  CoordinatorActions out;
  c.start(t0, out);
  const std::string abort = c.on_lost(2, "liveliness lapsed", t0, out);
  EXPECT_EQ(abort, "participant 'controller' lost at step 0: liveliness lapsed");
  EXPECT_EQ(c.failure(), abort);
  EXPECT_EQ(c.failed_participant(), "controller");
  EXPECT_TRUE(c.present(2)) << "the roster stays as it was when the run ends";
}

TEST(StepCoordinatorFaults, AStandbyLostIsAnEventAndTheRunGoesOn) {
  StepCoordinator c(loop_with_standby("failover"), rules());
  CoordinatorActions out;
  c.start(t0, out);
  out.clear();
  EXPECT_EQ(c.on_lost(4, "exited", t0, out), "");
  ASSERT_EQ(out.rosters.size(), 1u);
  EXPECT_FALSE(out.rosters[0].entries[4].present);
  EXPECT_NE(event_of(c, "standby_lost"), nullptr);
  EXPECT_TRUE(c.failure().empty());
}

TEST(StepCoordinatorFaults, PauseWaitsForAReplacementAndGrantsTheStepAgain) {
  auto v = loop();
  v[0].fault_policy = "pause";
  StepCoordinator c(v, rules());
  CoordinatorActions out;
  c.on_announcement(announce("plant", 100), out);
  c.start(t0, out);
  c.on_done(done("plant", 0, "cafe"), out);
  out.clear();
  EXPECT_EQ(c.on_lost(0, "exited (code 9)", t0, out), "");
  EXPECT_EQ(c.paused_for(), "plant");
  // Paused: the other dones do not complete the step, and the deadline does not run.
  for (const char* n : {"sensor", "recorder"}) c.on_done(done(n, 0), out);
  EXPECT_FALSE(out.completed_step);
  c.tick(t0 + 30s, {}, out);
  EXPECT_TRUE(c.failure().empty());
  // The replacement (another pid) takes the name over and gets step 0 again with the state.
  out.clear();
  EXPECT_TRUE(c.on_announcement(announce("plant", 200), out));
  ASSERT_EQ(out.admissions.size(), 1u);
  EXPECT_EQ(out.admissions[0].state, ParticipantState::ready);
  EXPECT_EQ(c.paused_for(), "");
  const StepGrant* g = grant_for(c, out, "plant");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->step, 0);
  EXPECT_EQ(g->handover, "cafe");
  EXPECT_NE(event_of(c, "resumed"), nullptr);
  c.on_done(done("plant", 0), out);
  EXPECT_TRUE(out.completed_step);
}

TEST(StepCoordinatorFaults, PauseTimesOutNamingWhoNeverCame) {
  auto v = loop();
  v[0].fault_policy = "pause";
  auto r = rules();
  r.pause_timeout = 2s;
  StepCoordinator c(v, r);
  CoordinatorActions out;
  c.start(t0, out);
  c.on_lost(0, "exited", t0, out);
  c.tick(t0 + 1s, {}, out);
  EXPECT_TRUE(c.failure().empty());
  c.tick(t0 + 3s, {}, out);
  EXPECT_EQ(c.failure(), "no replacement for 'plant' joined within 2 s (policy pause)");
  EXPECT_EQ(c.failed_participant(), "plant");
}

TEST(StepCoordinatorDeadline, BlamesTheRootOfTheStallNotWhoWaitsOnIt) {
  auto r = rules();
  r.step_deadline = 10s;
  StepCoordinator c(loop(), r);
  CoordinatorActions out;
  c.start(t0, out);
  // Only the recorder reported: the plant waits on the controller (implied, not awaited), the
  // sensor on the plant. The root is the plant: none of its sources is awaited.
  c.on_done(done("recorder", 0), out);
  c.tick(t0 + 5s, {}, out);
  EXPECT_TRUE(c.failure().empty());
  c.tick(t0 + 11s, {}, out);
  EXPECT_EQ(c.failed_participant(), "plant");
  EXPECT_NE(c.failure().find("missed the step deadline; step 0 not done within 10000 ms: 'plant' "
                             "has not reported it (it waits on the outputs of controller); "
                             "'sensor' has not reported it (it waits on the outputs of plant)"),
            std::string::npos)
      << c.failure();
}

TEST(StepCoordinatorDeadline, AStoppedProcessOutranksTheReasoning) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  c.start(t0, out);
  const ProcessCheck stopped = [](std::size_t i) -> std::optional<std::string> {
    if (i == 2) return std::string("stopped (state T)");
    return std::nullopt;
  };
  c.tick(t0 + 11s, stopped, out);
  EXPECT_EQ(c.failed_participant(), "controller");
  EXPECT_NE(c.failure().find("'controller' is stopped (state T)"), std::string::npos)
      << c.failure();
}

TEST(StepCoordinatorDeadline, ProgressKeepsTheDeadlineAway) {
  StepCoordinator c(loop(), rules(100));
  CoordinatorActions out;
  c.start(t0, out);
  for (int s = 1; s <= 30; ++s) {
    complete_steps(c, s - 1, s);
    c.tick(t0 + std::chrono::seconds(s), {}, out);  // one step a second: slow, but moving
  }
  EXPECT_TRUE(c.failure().empty()) << c.failure();
}

TEST(StepCoordinatorAdmission, TheFirstProcessHoldsTheNameAndAnIntruderIsRefused) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  EXPECT_TRUE(c.on_announcement(announce("plant", 100, ParticipantState::joined), out));
  EXPECT_TRUE(c.on_announcement(announce("plant", 100), out));
  ASSERT_EQ(out.admissions.size(), 1u) << "one answer per process";
  out.clear();
  EXPECT_FALSE(c.on_announcement(announce("plant", 666, ParticipantState::ready, "evil"), out));
  ASSERT_EQ(out.admissions.size(), 1u);
  EXPECT_EQ(out.admissions[0].state, ParticipantState::failed);
  EXPECT_EQ(out.admissions[0].detail,
            "the name 'plant' in run 't' is held by pid 100 on host here");
  EXPECT_EQ(c.announcement_of(0)->pid, 100);
  EXPECT_NE(event_of(c, "name_taken"), nullptr);
}

TEST(StepCoordinatorAdmission, ALaunchedProcessHoldsItsNameEvenIfAnotherComesFirst) {
  StepCoordinator c(loop(), rules());
  c.set_launched(1, 42);
  CoordinatorActions out;
  EXPECT_FALSE(c.on_announcement(announce("sensor", 7), out));
  EXPECT_EQ(out.admissions.at(0).detail,
            "the name 'sensor' in run 't' is held by pid 42 on host here (launched by this "
            "orchestrator)");
  out.clear();
  EXPECT_TRUE(c.on_announcement(announce("sensor", 42), out));
  EXPECT_EQ(out.admissions.at(0).state, ParticipantState::ready);
}

TEST(StepCoordinatorAdmission, StraysAreListedAndReadinessIsReported) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  EXPECT_FALSE(c.on_announcement(announce("ghost", 1), out));
  EXPECT_EQ(c.strays(), (std::vector<std::string>{"ghost"}));
  c.on_announcement(announce("plant", 1), out);
  c.on_announcement(announce("sensor", 2, ParticipantState::joined), out);
  EXPECT_EQ(c.not_ready(),
            (std::vector<std::string>{"sensor (joined, not ready)", "controller (never joined)",
                                      "recorder (never joined)"}));
  // An announcement of failure fails the run (before it starts, too).
  c.on_announcement(announce("sensor", 2, ParticipantState::failed), out);
  EXPECT_EQ(c.failed_participant(), "sensor");
}

TEST(StepCoordinatorRoster, VersionsOnlyGrowAndEveryGrantNamesTheCurrentOne) {
  auto r = rules(20);
  r.swaps = {ScheduledSwapRequest{2, "controller", "controller_b", false},
             ScheduledSwapRequest{5, "controller", "controller", false}};
  StepCoordinator c(loop_with_standby("failover"), r);
  CoordinatorActions out;
  c.start(t0, out);
  std::uint32_t last = 1;
  for (StepIndex k = 0; k < 8; ++k) {
    out.clear();
    for (std::size_t i = 0; i < c.expected().size(); ++i)
      if (c.expected()[i].reports_done && c.present(i))
        c.on_done(done(c.expected()[i].name, k), out);
    for (const auto& ro : out.rosters) {
      EXPECT_GT(ro.version, last);
      last = ro.version;
    }
    for (const auto& g : out.grants) EXPECT_EQ(g.grant.roster_version, c.roster().version);
  }
  EXPECT_EQ(c.roster().version, 3u) << "two swaps, two bumps";
  EXPECT_TRUE(c.roster().entries[2].active);
}

TEST(StepCoordinatorWindow, OpensOnlyAfterStepZeroThenSlidesAheadOfTheDones) {
  auto r = rules(20);
  r.window = 4;
  StepCoordinator c(loop(), r);
  CoordinatorActions out;
  c.start(t0, out);
  EXPECT_EQ(granted_to(c, out, 0).size(), 4u);
  EXPECT_EQ(out.grants.size(), 4u) << "step 0 alone: a participant starts at its first grant";
  out.clear();
  for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, 0), out);
  // Step 1 is the first not done; the window of 4 would end at 4, and is cut back to 3, the
  // step where participants report a done (every 4 / 2 steps): one message each.
  EXPECT_EQ(granted_to(c, out, 3), (std::vector<std::string>{"plant", "recorder"}));
  EXPECT_EQ(out.grants.size(), 2u);
  // Dones run ahead inside the window: the plant and sensor finish 1..3 before the recorder.
  out.clear();
  for (StepIndex k = 1; k <= 3; ++k)
    for (const char* n : {"plant", "sensor"}) c.on_done(done(n, k), out);
  EXPECT_FALSE(out.completed_step) << "the recorder has not reported step 1";
  EXPECT_EQ(c.completed(), 1);
  // A done past the window is not real: ignored.
  c.on_done(done("plant", 9), out);
  // The recorder catches up: each of its dones completes a step, and the window slides only
  // to done steps: 1 done -> through 5; 2 done -> still 5 (no grant); 3 done -> through 7.
  for (StepIndex k = 1; k <= 3; ++k) c.on_done(done("recorder", k), out);
  ASSERT_TRUE(out.completed_step);
  EXPECT_EQ(*out.completed_step, 3);
  EXPECT_EQ(c.completed(), 4);
  EXPECT_EQ(c.current(), 4);
  EXPECT_EQ(granted_to(c, out, 5), (std::vector<std::string>{"plant", "recorder"}));
  EXPECT_EQ(granted_to(c, out, 7), (std::vector<std::string>{"plant", "recorder"}));
  EXPECT_EQ(out.grants.size(), 4u);
  // Dones that arrive together complete several steps in one event, with one grant each.
  out.clear();
  for (StepIndex k = 4; k <= 6; ++k)
    for (const char* n : {"plant", "recorder"}) c.on_done(done(n, k), out);
  EXPECT_FALSE(out.completed_step);
  c.on_done(done("sensor", 6), out);
  EXPECT_EQ(*out.completed_step, 6);
  EXPECT_EQ(granted_to(c, out, 9), (std::vector<std::string>{"plant", "recorder"}));
  EXPECT_EQ(out.grants.size(), 2u);
}

TEST(StepCoordinatorWindow, EveryWindowEndsOnADoneStepSoDonesAndGrantsComeEveryHalfWindow) {
  auto r = rules(40);
  r.window = 8;
  StepCoordinator c(loop(), r);
  CoordinatorActions out;
  c.start(t0, out);
  std::vector<StepIndex> ends;
  // Participants report a done only on done steps (k + 1) % 4 == 0, and at step 0, its grant's
  // end: every grant the coordinator sends in return ends on such a step too.
  auto report = [&](StepIndex k) {
    out.clear();
    for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, k), out);
    for (const auto& g : out.grants)
      if (ends.empty() || ends.back() != g.grant.step) ends.push_back(g.grant.step);
  };
  report(0);
  for (StepIndex k = 3; k < 39; k += 4) report(k);
  report(39);
  EXPECT_EQ(ends, (std::vector<StepIndex>{7, 11, 15, 19, 23, 27, 31, 35, 39}))
      << "one grant per 4 steps, never past the last step";
  EXPECT_TRUE(c.finished());
}

TEST(StepCoordinatorWindow, NeverGrantsPastTheLastStepAndFinishesExactlyThere) {
  auto r = rules(6);
  r.window = 4;
  StepCoordinator c(loop(), r);
  CoordinatorActions out;
  c.start(t0, out);
  StepIndex last_granted = 0;
  for (StepIndex k = 0; k < 6; ++k) {
    out.clear();
    for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, k), out);
    for (const auto& g : out.grants) last_granted = std::max(last_granted, g.grant.step);
  }
  EXPECT_EQ(last_granted, 5);
  EXPECT_TRUE(c.finished());
  EXPECT_EQ(c.completed(), 6);
}

// Draining: a participant fails at step f inside a window; the others' dones lag behind it.

// A failed done of step k.
StepDone failed_done(const std::string& name, StepIndex k, const std::string& detail = "") {
  StepDone d = done(name, k);
  d.status = StepStatus::failed;
  d.detail = detail;
  return d;
}

// The loop of 40 steps with a window of 16, step 0 completed: the window is open.
std::unique_ptr<StepCoordinator> open_window_of_16() {
  auto r = rules(40);
  r.window = 16;
  auto c = std::make_unique<StepCoordinator>(loop(), r);
  CoordinatorActions out;
  c->start(t0, out);
  for (const char* n : {"plant", "sensor", "recorder"}) c->on_done(done(n, 0), out);
  return c;
}

TEST(StepCoordinatorWindow, AFailureInsideAWindowDrainsToTheStepBeforeItThenCountsIt) {
  auto c = open_window_of_16();
  CoordinatorActions out;
  for (const char* n : {"plant", "sensor", "recorder"}) c->on_done(done(n, 7), out);
  ASSERT_EQ(c->completed(), 8);
  EXPECT_FALSE(c->drain_to()) << "no failure, nothing to drain";
  out.clear();
  c->on_done(failed_done("plant", 11, "CVODE gave up"), out);
  ASSERT_TRUE(c->drain_to());
  EXPECT_EQ(*c->drain_to(), 10) << "steps 8..10 were computed by the plant, not yet reported";
  EXPECT_FALSE(c->drained());
  c->on_done(done("sensor", 10), out);
  EXPECT_FALSE(c->drained()) << "the recorder too";
  c->on_done(done("recorder", 10), out);
  EXPECT_TRUE(c->drained()) << "the failed plant's own done is not awaited";
  EXPECT_FALSE(out.completed_step) << "no grant, no completion past a failure";
  c->end_drain();
  EXPECT_EQ(c->completed(), 11) << "the manifest's steps: 0..10, as in strict lock step";
  EXPECT_FALSE(c->drain_to());
  EXPECT_EQ(c->failure(), "participant 'plant' failed at step 11: CVODE gave up");
}

TEST(StepCoordinatorWindow, ADrainThatTimesOutCountsOnlyWhatTheDonesSay) {
  auto c = open_window_of_16();
  CoordinatorActions out;
  c->on_done(failed_done("sensor", 6), out);
  ASSERT_EQ(c->drain_to(), 5);
  c->on_done(done("plant", 5), out);
  c->on_done(done("recorder", 3), out);  // then nothing more (stalled)
  EXPECT_FALSE(c->drained());
  c->end_drain();
  EXPECT_EQ(c->completed(), 4);
}

TEST(StepCoordinatorWindow, AParticipantFailingWhileTheRunDrainsEndsTheDrainAtItsStep) {
  auto c = open_window_of_16();
  CoordinatorActions out;
  c->on_done(failed_done("plant", 12), out);
  ASSERT_EQ(c->drain_to(), 11);
  c->on_done(done("recorder", 11), out);
  c->on_done(failed_done("sensor", 9), out);  // fails too, before the drain's last step
  EXPECT_TRUE(c->drained()) << "nobody left to wait for: no timeout";
  c->end_drain();
  EXPECT_EQ(c->completed(), 9) << "the sensor got through step 8";
  EXPECT_EQ(c->failure().rfind("participant 'plant' failed at step 12", 0), 0u)
      << "the first cause wins";
}

TEST(StepCoordinatorLockStep, InStrictLockStepAFailureHasNothingToDrain) {
  StepCoordinator c(loop(), rules());
  CoordinatorActions out;
  c.start(t0, out);
  complete_steps(c, 0, 3);
  c.on_done(failed_done("plant", 3), out);
  EXPECT_FALSE(c.drain_to()) << "every step before it is completed already";
  EXPECT_TRUE(c.drained());
  c.end_drain();
  EXPECT_EQ(c.completed(), 3);
}

TEST(StepCoordinatorWindow, ResendsStartWithTheStepToDoThenTheWindowEnd) {
  auto r = rules(20);
  r.window = 4;
  StepCoordinator c(loop(), r);
  CoordinatorActions out;
  c.start(t0, out);
  for (const char* n : {"plant", "sensor", "recorder"}) c.on_done(done(n, 0), out);
  c.tick(t0 + 1s, {}, out);  // sees step 0 completed
  out.clear();
  c.tick(t0 + 2s, {}, out);
  ASSERT_EQ(out.grants.size(), 8u);
  EXPECT_EQ(out.grants.front().grant.step, 1);
  EXPECT_EQ(out.grants.back().grant.step, 3) << "the window's end, cut back to a done step";
}

TEST(StepCoordinatorWindow, APausedParticipantsReplacementRestartsAtTheStepNotDone) {
  auto v = loop();
  v[0].fault_policy = "pause";
  auto r = rules(20);
  r.window = 4;
  StepCoordinator c(v, r);
  CoordinatorActions out;
  c.on_announcement(announce("plant", 100), out);
  c.start(t0, out);
  complete_steps(c, 0, 2);  // granted through 5
  out.clear();
  c.on_done(done("plant", 2), out);
  c.on_lost(0, "exited", t0, out);
  out.clear();
  c.on_announcement(announce("plant", 200), out);
  // The replacement is granted the step not done by everyone (2, the sensor's and the
  // recorder's are missing), nothing past it: its first grant is where it starts.
  const StepGrant* g = grant_for(c, out, "plant");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->step, 2);
  for (const auto& m : out.grants) EXPECT_EQ(m.grant.step, 2);
}

// ---- windows with standbys ----

// The loop with a standby controller as a scenario with standbys runs it (step_roles): every
// participant gets explicit grants, and the role's instances report their own dones.
std::vector<ExpectedParticipant> standby_loop(const std::string& policy) {
  auto v = loop_with_standby(policy);
  for (auto& e : v) {
    e.needs_grant = true;
    if (e.role == "controller") e.reports_done = true;
  }
  return v;
}

// Every present reporter reports step k (the controller instances with `state`).
void report_all(StepCoordinator& c, StepIndex k, CoordinatorActions& out,
                const std::string& state = "00") {
  for (std::size_t i = 0; i < c.expected().size(); ++i)
    if (c.expected()[i].reports_done && c.present(i))
      c.on_done(done(c.expected()[i].name, k, state), out);
}

TEST(StepCoordinatorWindowStandby, ASwapCutsTheWindowAndLandsOnceEveryStepBeforeItIsDone) {
  auto r = rules(40);
  r.window = 8;
  r.swaps = {ScheduledSwapRequest{6, "controller", "controller_b", false}};
  StepCoordinator c(standby_loop("failover"), r);
  CoordinatorActions out;
  c.start(t0, out);
  out.clear();
  report_all(c, 0, out);
  // The window from step 1 would end at 7; the swap at 6 cuts it at 5, to everyone (every
  // participant's grant is explicit with standbys: they report a done at its end).
  ASSERT_FALSE(out.grants.empty());
  for (const auto& g : out.grants) EXPECT_EQ(g.grant.step, 5);
  EXPECT_EQ(granted_to(c, out, 5).size(), 5u);
  out.clear();
  report_all(c, 3, out);
  EXPECT_EQ(c.current(), 4);
  EXPECT_TRUE(out.grants.empty()) << "nothing past the swap before steps 4 and 5 are done";
  EXPECT_TRUE(out.rosters.empty());
  out.clear();
  report_all(c, 5, out, "ab05");  // the outgoing instance's state after step 5
  ASSERT_EQ(out.rosters.size(), 1u);
  EXPECT_EQ(out.rosters[0].effective_step, 6);
  EXPECT_TRUE(out.rosters[0].entries[4].active);
  // The next window, from 6 to 11, under the new version: step 6 first, with the state after
  // step 5 for the incoming instance, then the window's end.
  EXPECT_EQ(granted_to(c, out, 6).size(), 5u);
  EXPECT_EQ(granted_to(c, out, 11).size(), 5u);
  for (const auto& m : out.grants) EXPECT_EQ(m.grant.roster_version, 2u);
  const StepGrant* g = grant_for(c, out, "controller_b");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->step, 6);
  EXPECT_EQ(g->handover, "ab05");
  EXPECT_EQ((*event_of(c, "swap"))["step"], 6);
}

TEST(StepCoordinatorWindowStandby, ARequestedSwapLandsAfterTheGrantedWindow) {
  auto r = rules(40);
  r.window = 8;
  StepCoordinator c(standby_loop("failover"), r);
  CoordinatorActions out;
  c.start(t0, out);
  report_all(c, 0, out);  // granted through 7
  out.clear();
  c.on_swap_request(swap_to_b("r1", 5), out);
  ASSERT_EQ(out.swap_replies.size(), 1u);
  EXPECT_EQ(out.swap_replies[0].detail,
            "step 5 is already granted (the run is at step 1, granted through step 7)");
  out.clear();
  c.on_swap_request(swap_to_b("r2", -1), out);
  EXPECT_TRUE(out.swap_replies.empty());
  report_all(c, 3, out);
  EXPECT_TRUE(out.grants.empty()) << "the run waits at the window's end for the swap";
  report_all(c, 7, out);
  ASSERT_EQ(out.swap_replies.size(), 1u);
  EXPECT_TRUE(out.swap_replies[0].accepted);
  EXPECT_EQ(out.swap_replies[0].step, 8);
  EXPECT_EQ(granted_to(c, out, 15).size(), 5u);
}

TEST(StepCoordinatorWindowStandby, AFailoverGrantsTheStepNotDoneAndTheWindowEndUnderTheNewRoster) {
  for (const bool last_done_is_the_step_before : {true, false}) {
    auto r = rules(40);
    r.window = 8;
    StepCoordinator c(standby_loop("failover"), r);
    CoordinatorActions out;
    c.start(t0, out);
    report_all(c, 0, out);
    report_all(c, 3, out, "s3");  // granted through 11
    // The controller got further than the others before it was lost, or not.
    if (!last_done_is_the_step_before) c.on_done(done("controller", 7, "s7"), out);
    out.clear();
    EXPECT_EQ(c.on_lost(2, "process exited (code 137)", t0, out), "");
    ASSERT_EQ(out.rosters.size(), 1u);
    EXPECT_EQ(out.rosters[0].effective_step, 4) << "the first step not done by everyone";
    EXPECT_EQ(granted_to(c, out, 4).size(), 4u);
    EXPECT_EQ(granted_to(c, out, 11).size(), 4u) << "the window's end, under the new version";
    for (const auto& g : out.grants) EXPECT_EQ(g.grant.roster_version, 2u);
    // Only a state of step 3 can be handed to a standby that starts at step 4.
    const StepGrant* g = nullptr;
    for (const auto& m : out.grants)
      if (c.expected()[m.to].name == "controller_b" && m.grant.step == 4) g = &m.grant;
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->handover, last_done_is_the_step_before ? "s3" : "");
    EXPECT_EQ((*event_of(c, "failover"))["step"], 4);
  }
}

}  // namespace
}  // namespace cosim::protocol

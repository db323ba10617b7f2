// A participant's protocol state machine (cosim/protocol/participant_stepper.hpp), rule by rule:
// grants, rosters and input readiness in, one action at a time out. No DDS, no threads.
#include "cosim/protocol/participant_stepper.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace cosim::protocol {
namespace {

using Kind = StepAction::Kind;

// Input readiness as plain data: which steps the feedthrough inputs and all inputs hold.
struct Inputs final : StepInputs {
  std::set<StepIndex> feedthrough, all;
  bool has_feedthrough = false;
  bool feedthrough_ready(StepIndex k) const override {
    return !has_feedthrough || feedthrough.count(k) > 0;
  }
  bool all_ready(StepIndex k) const override { return all.count(k) > 0; }
  bool any_feedthrough() const override { return has_feedthrough; }
  void have(StepIndex k) {
    feedthrough.insert(k);
    all.insert(k);
  }
};

StepGrant grant(StepIndex k, std::uint32_t version = 1, const std::string& handover = "") {
  StepGrant g;
  g.step = k;
  g.roster_version = version;
  g.handover = handover;
  return g;
}

StepperConfig config(StepIndex steps = 10) {
  StepperConfig c;
  c.name = "me";
  c.steps = steps;
  return c;
}

// Runs every action the stepper asks for until it waits; returns them as "kind step" strings.
std::vector<std::string> drain(ParticipantStepper& s, const StepInputs& in) {
  std::vector<std::string> out;
  for (int guard = 0; guard < 1000; ++guard) {
    const StepAction a = s.next(in);
    if (a.kind == Kind::wait) return out;
    static const char* names[] = {"wait",   "import", "outputs", "update",
                                  "record", "done",   "early",   "stop"};
    out.push_back(std::string(names[static_cast<int>(a.kind)]) + " " + std::to_string(a.step));
    if (a.kind == Kind::stop) return out;
    s.done(a);
  }
  ADD_FAILURE() << "the stepper never waits";
  return out;
}

using Steps = std::vector<std::string>;

TEST(ParticipantStepper, NothingRunsBeforeTheFirstGrant) {
  ParticipantStepper s(config());
  Inputs in;
  in.have(0);
  EXPECT_TRUE(drain(s, in).empty());
  EXPECT_FALSE(s.started());
}

TEST(ParticipantStepper, AFeedthroughParticipantRunsOutputsOnlyOnceItsInputIsThere) {
  ParticipantStepper s(config());
  Inputs in;
  in.has_feedthrough = true;
  s.on_grant(grant(0));
  EXPECT_TRUE(drain(s, in).empty()) << "the measurement of step 0 is missing";
  in.have(0);
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0", "done 0"}));
  EXPECT_EQ(s.next_step(), 1);
  // Step 1 needs its grant (explicit or implied) before anything.
  in.have(1);
  EXPECT_TRUE(drain(s, in).empty());
  s.on_implied_grant(1);
  EXPECT_EQ(drain(s, in), (Steps{"outputs 1", "update 1", "done 1"}));
}

TEST(ParticipantStepper, AParticipantWithoutFeedthroughPublishesTheNextStepEarly) {
  ParticipantStepper s(config(3));
  Inputs in;
  s.on_grant(grant(0));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0"})) << "a plant's state needs no input";
  in.have(0);
  EXPECT_EQ(drain(s, in), (Steps{"update 0", "done 0", "early 1"}));
  s.on_grant(grant(1));
  in.have(1);
  EXPECT_EQ(drain(s, in), (Steps{"update 1", "done 1", "early 2"})) << "outputs 1 already out";
  s.on_grant(grant(2));
  in.have(2);
  EXPECT_EQ(drain(s, in), (Steps{"update 2", "done 2"})) << "no step 3 to publish";
}

TEST(ParticipantStepper, AReplacementStartsAtItsFirstGrantAndDropsOlderSamples) {
  ParticipantStepper s(config());
  EXPECT_TRUE(s.wants_step(2));
  const StepperEffects fx = s.on_grant(grant(5));
  ASSERT_TRUE(fx.drop_inputs_through);
  EXPECT_EQ(*fx.drop_inputs_through, 4);
  EXPECT_EQ(s.next_step(), 5);
  EXPECT_FALSE(s.wants_step(4));
  EXPECT_TRUE(s.wants_step(5));
}

TEST(ParticipantStepper, WithAWindowDonesComeEveryHalfWindowAndAtTheGrantsEnd) {
  auto c = config(20);
  c.window = 8;
  ParticipantStepper s(c);
  Inputs in;
  in.has_feedthrough = true;
  for (StepIndex k = 0; k < 20; ++k) in.have(k);
  s.on_grant(grant(0));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0", "done 0"})) << "end of its grant";
  s.on_grant(grant(8));
  std::vector<StepIndex> dones;
  for (const auto& a : drain(s, in))
    if (a.rfind("done ", 0) == 0) dones.push_back(std::stoll(a.substr(5)));
  EXPECT_EQ(dones, (std::vector<StepIndex>{3, 7, 8})) << "every 4 steps, and 8: the grant's end";
  s.on_grant(grant(19));
  dones.clear();
  for (const auto& a : drain(s, in))
    if (a.rfind("done ", 0) == 0) dones.push_back(std::stoll(a.substr(5)));
  EXPECT_EQ(dones, (std::vector<StepIndex>{11, 15, 19})) << "and the last step";
}

TEST(ParticipantStepper, WithAWindowTheEndOfAnImpliedGrantIsNoReasonForADone) {
  // A plant gets its steps granted by the controller's commands (implied grants): it is always
  // at the end of what it was granted, and a done there would be a done per step.
  auto c = config(20);
  c.window = 8;
  ParticipantStepper s(c);
  Inputs in;
  s.on_grant(grant(0));
  std::vector<StepIndex> dones;
  for (StepIndex k = 0; k < 12; ++k) {
    if (k > 0) s.on_implied_grant(k);
    in.have(k);
    for (const auto& a : drain(s, in))
      if (a.rfind("done ", 0) == 0) dones.push_back(std::stoll(a.substr(5)));
  }
  EXPECT_EQ(dones, (std::vector<StepIndex>{0, 3, 7, 11}))
      << "step 0 (its explicit grant's end), then every 4 steps";
}

TEST(ParticipantStepper, AParticipantWhoseDoneIsImpliedNeverReportsOne) {
  auto c = config(3);
  c.reports_done = false;
  ParticipantStepper s(c);
  Inputs in;
  in.has_feedthrough = true;
  in.have(0);
  s.on_grant(grant(0));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0"}));
}

// Recorded outputs go to the recorder in one batch per done interval, whether the participant
// reports dones or not (a sensor, a controller: their dones are implied), and before the done:
// the recorder can complete step k once every batch through k is there.
TEST(ParticipantStepper, RecordedSamplesAreSentWhereADoneIsDueBeforeIt) {
  auto c = config(10);
  c.window = 8;
  c.records = true;
  ParticipantStepper s(c);
  Inputs in;
  for (StepIndex k = 0; k < 10; ++k) in.have(k);
  s.on_grant(grant(0));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0", "record 0", "done 0", "early 1"}));
  s.on_grant(grant(9));
  std::vector<std::string> flushes;
  for (const auto& a : drain(s, in))
    if (a.rfind("record ", 0) == 0 || a.rfind("done ", 0) == 0) flushes.push_back(a);
  EXPECT_EQ(flushes, (Steps{"record 3", "done 3", "record 7", "done 7", "record 9", "done 9"}));
}

TEST(ParticipantStepper, AParticipantWhoseDoneIsImpliedStillSendsItsRecordedSamples) {
  auto c = config(6);
  c.window = 4;
  c.reports_done = false;
  c.records = true;
  ParticipantStepper s(c);
  Inputs in;
  in.has_feedthrough = true;
  for (StepIndex k = 0; k < 6; ++k) in.have(k);
  s.on_grant(grant(0));
  for (StepIndex k = 1; k < 6; ++k) s.on_implied_grant(k);
  EXPECT_EQ(drain(s, in),
            (Steps{"outputs 0", "update 0", "record 0", "outputs 1", "update 1", "record 1",
                   "outputs 2", "update 2", "outputs 3", "update 3", "record 3", "outputs 4",
                   "update 4", "outputs 5", "update 5", "record 5"}))
      << "at its explicit grant (0), every 2 steps, and the last step; never a done";
}

TEST(ParticipantStepper, WithoutRecordedOutputsNothingIsSentToTheRecorder) {
  auto c = config(3);
  ParticipantStepper s(c);
  Inputs in;
  for (StepIndex k = 0; k < 3; ++k) in.have(k);
  s.on_grant(grant(0));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0", "done 0", "early 1"}));
}

// Draining (a participant failed at step f; RunStatus::draining, last step f - 1): every
// window ends an aborted run where strict lock step does.

// 40 steps, a window of 16, recorded outputs.
StepperConfig recorded_window_of_16() {
  auto c = config(40);
  c.window = 16;
  c.records = true;
  return c;
}
TEST(ParticipantStepper, DrainingItComputesUpToTheLastStepWithABatchAndADoneThereAndStops) {
  ParticipantStepper s(recorded_window_of_16());
  Inputs in;
  in.has_feedthrough = true;
  s.on_grant(grant(0));
  s.on_grant(grant(16));
  for (StepIndex k = 0; k <= 9; ++k) in.have(k);
  drain(s, in);  // steps 0..9; its last done was at step 7
  s.drain(10);   // someone failed at step 11
  for (StepIndex k = 10; k <= 16; ++k) in.have(k);
  EXPECT_EQ(drain(s, in), (Steps{"outputs 10", "update 10", "record 10", "done 10"}))
      << "not past step 10, though 16 is granted and its inputs are there";
  s.drain(12);  // a later drain never reaches further
  EXPECT_EQ(drain(s, in), Steps{});
}

TEST(ParticipantStepper, DrainingWhenAlreadyPastItsLastStepItSendsWhatItCompleted) {
  // Inside a window a producer may be steps ahead of the failed one when the drain comes: its
  // batch and its done since its last done_due step go out at once.
  ParticipantStepper s(recorded_window_of_16());
  Inputs in;
  s.on_grant(grant(0));
  s.on_grant(grant(16));
  for (StepIndex k = 0; k <= 13; ++k) in.have(k);
  const Steps before = drain(s, in);
  EXPECT_EQ(before.back(), "early 14") << "no feedthrough: 14's outputs went out early";
  s.drain(9);
  EXPECT_EQ(drain(s, in), (Steps{"record 13", "done 13"}));
  EXPECT_EQ(drain(s, in), Steps{}) << "once";
}

TEST(ParticipantStepper, DrainingAParticipantWhoseDoneIsImpliedSendsOnlyItsBatch) {
  auto c = recorded_window_of_16();
  c.reports_done = false;
  ParticipantStepper s(c);
  Inputs in;
  in.has_feedthrough = true;
  s.on_grant(grant(0));
  for (StepIndex k = 1; k <= 16; ++k) s.on_implied_grant(k);
  for (StepIndex k = 0; k <= 5; ++k) in.have(k);
  drain(s, in);
  s.drain(5);
  EXPECT_EQ(drain(s, in), (Steps{"record 5"}));
}

TEST(ParticipantStepper, AFailedStepStopsEverything) {
  ParticipantStepper s(config());
  Inputs in;
  in.has_feedthrough = true;
  in.have(0);
  s.on_grant(grant(3));
  s.fail();
  EXPECT_TRUE(drain(s, in).empty());
  EXPECT_TRUE(s.failed());
}

// ---- roles with standbys ----

Roster roster(std::uint32_t version, bool me_active, bool me_present = true) {
  Roster r;
  r.version = version;
  r.entries = {RosterEntry{"me", "controller", me_active, !me_active, me_present},
               RosterEntry{"other", "controller", !me_active, me_active, true}};
  return r;
}

StepperConfig standby_config(bool standby) {
  auto c = config(10);
  c.dynamic_roster = true;
  c.multi_instance = true;
  c.initially_active = !standby;
  c.initially_shadow = true;
  return c;
}

TEST(ParticipantStepperRoster, AStepWaitsForTheRosterItsGrantNames) {
  ParticipantStepper s(standby_config(false));
  Inputs in;
  in.have(0);
  s.on_grant(grant(0, 2));
  EXPECT_TRUE(drain(s, in).empty()) << "roster version 2 is not here yet";
  s.on_roster(roster(2, true));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0", "done 0"}))
      << "no early outputs: whether it is active at step 1 comes with grant 1";
  EXPECT_TRUE(*s.active_flag());
}

TEST(ParticipantStepperRoster, TheIncomingInstanceImportsTheHandoverBeforeItsOutputs) {
  ParticipantStepper s(standby_config(true));
  Inputs in;
  in.have(0);
  in.have(1);
  s.on_roster(roster(1, false));
  s.on_grant(grant(0, 1));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0", "done 0"}));
  EXPECT_FALSE(*s.active_flag());
  s.on_roster(roster(2, true));
  s.on_grant(grant(1, 2, "beef"));
  const StepAction a = s.next(in);
  ASSERT_EQ(a.kind, Kind::import_state);
  EXPECT_EQ(a.blob, "beef");
  s.done(a);
  EXPECT_EQ(drain(s, in), (Steps{"outputs 1", "update 1", "done 1"})) << "imported once";
  EXPECT_TRUE(*s.active_flag());
}

TEST(ParticipantStepperRoster, PromotedAtAStepItComputedAsAStandbyItRepublishesIt) {
  ParticipantStepper s(standby_config(true));
  Inputs in;
  in.have(0);
  s.on_roster(roster(1, false));
  s.on_grant(grant(0, 1));
  drain(s, in);
  EXPECT_EQ(s.next_step(), 1);
  // Failover at step 0: the roster makes it active, and step 0 is granted again.
  const StepperEffects fx = s.on_roster(roster(2, true));
  EXPECT_FALSE(fx.republish) << "step 0 still runs under version 1";
  const StepperEffects again = s.on_grant(grant(0, 2));
  ASSERT_TRUE(again.republish);
  EXPECT_EQ(*again.republish, 0);
}

TEST(ParticipantStepperRoster, SwappedOutItStops) {
  ParticipantStepper s(standby_config(false));
  Inputs in;
  in.have(0);
  in.have(1);
  s.on_roster(roster(1, true));
  s.on_grant(grant(0, 1));
  drain(s, in);
  s.on_roster(roster(2, false, /*me_present=*/false));
  s.on_grant(grant(1, 2));
  EXPECT_EQ(drain(s, in), (Steps{"stop 1"}));
  EXPECT_TRUE(s.swapped_out());
}

// ---- roles with standbys, with a lookahead window ----

Roster roster_from(std::uint32_t version, StepIndex effective, bool me_active) {
  Roster r = roster(version, me_active);
  r.effective_step = effective;
  return r;
}

StepperConfig windowed_standby_config(bool standby) {
  auto c = standby_config(standby);
  c.steps = 20;
  c.window = 8;
  return c;
}

TEST(ParticipantStepperRosterWindow, ARosterTakesEffectAtItsStepAndDonesComeEveryHalfWindow) {
  ParticipantStepper s(windowed_standby_config(false));
  Inputs in;
  for (StepIndex k = 0; k < 20; ++k) in.have(k);
  s.on_roster(roster(1, true));
  s.on_grant(grant(0, 1));
  EXPECT_EQ(drain(s, in), (Steps{"outputs 0", "update 0", "done 0"}));
  // A swap at step 6: the window was cut at 5; the next grants (6, then 11) name version 2,
  // in effect from 6, which makes this instance a standby there.
  s.on_grant(grant(5, 1));
  EXPECT_EQ(drain(s, in),
            (Steps{"outputs 1", "update 1", "outputs 2", "update 2", "outputs 3", "update 3",
                   "done 3", "outputs 4", "update 4", "outputs 5", "update 5", "done 5"}));
  s.on_grant(grant(6, 2));
  s.on_grant(grant(11, 2));
  EXPECT_TRUE(drain(s, in).empty()) << "version 2 is not here yet";
  s.on_roster(roster_from(2, 6, false));
  const auto steps = drain(s, in);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front(), "outputs 6");
  EXPECT_EQ(steps.back(), "done 11");
  EXPECT_FALSE(*s.active_flag()) << "a standby from step 6";
  ASSERT_NE(s.roster_for(5), nullptr);
  EXPECT_EQ(s.roster_for(5)->version, 1u) << "steps before 6 ran under version 1";
  EXPECT_EQ(s.roster_for(6)->version, 2u);
}

TEST(ParticipantStepperRosterWindow, PromotedBehindWhereItIsItRepublishesEveryStepFromThere) {
  for (const bool roster_first : {true, false}) {
    ParticipantStepper s(windowed_standby_config(true));
    Inputs in;
    for (StepIndex k = 0; k < 20; ++k) in.have(k);
    s.on_roster(roster(1, false));
    s.on_grant(grant(0, 1));
    s.on_grant(grant(7, 1));
    drain(s, in);
    EXPECT_EQ(s.next_step(), 8) << "a standby computes the whole window";
    // A failover at step 4, the first step not done by everyone: steps 4 to 7 were computed as
    // a standby, and count now. The roster and the re-sent grant come in either order.
    StepperEffects first, second;
    if (roster_first) {
      first = s.on_roster(roster_from(2, 4, true));
      second = s.on_grant(grant(7, 2));
    } else {
      first = s.on_grant(grant(7, 2));
      second = s.on_roster(roster_from(2, 4, true));
    }
    EXPECT_FALSE(first.republish) << "only once both are here";
    ASSERT_TRUE(second.republish);
    EXPECT_EQ(*second.republish, 4);
    EXPECT_FALSE(s.on_grant(grant(4, 2)).republish) << "once";
    s.on_grant(grant(11, 2));
    EXPECT_EQ(drain(s, in).front(), "outputs 8");
    EXPECT_TRUE(*s.active_flag());
  }
}

}  // namespace
}  // namespace cosim::protocol

// The in-process transport (`cosim run --inproc`) against the semantics the runtime relies on
// from the DDS backends: delivery of every wire type unchanged, FIFO per writer and reader,
// KEEP_LAST, transient-local late joiners, partitions and domains isolated, matched counts,
// alive writers, bounds, one type per topic, callbacks never on the writer's thread, and no
// callback after a reader's destructor returned.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <semaphore>
#include <thread>

#include "cosim/transport/transport.hpp"
#include "inbox.hpp"
#include "wire_samples.hpp"

namespace cosim {
namespace {

using test::Inbox;

// Each test its own partition, so tests never share a bus (a bus is per process).
std::string partition_of_test() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string("inproc-") + info->test_suite_name() + "." + info->name();
}

std::unique_ptr<Transport> inproc(const std::string& partition, std::uint32_t domain = 0) {
  return make_transport(Vendor::inproc, {partition, domain, "", {}});
}

template <class T>
void expect_delivered(Transport& from, Transport& to, const std::string& topic) {
  SCOPED_TRACE(topic);
  const T value = test::sample<T>();
  Inbox<T> inbox;
  auto reader = make_reader<T>(to, topic, TopicQos{}, inbox.callback());
  auto writer = make_writer<T>(from, topic, TopicQos{});
  writer.write(value);
  ASSERT_TRUE(inbox.wait_for(1));
  ASSERT_EQ(inbox.items().size(), 1u);
  EXPECT_TRUE(test::same(value, inbox.items().front()));
}

TEST(InprocTransport, ReportsItsVendorAndParsesBack) {
  auto t = inproc(partition_of_test());
  EXPECT_EQ(t->vendor(), Vendor::inproc);
  EXPECT_STREQ(to_string(Vendor::inproc), "inproc");
  EXPECT_EQ(parse_vendor("inproc"), Vendor::inproc);
}

TEST(InprocTransport, EveryWireTypeArrivesUnchangedAcrossTransports) {
  auto a = inproc(partition_of_test());
  auto b = inproc(partition_of_test());
  expect_delivered<RunConfig>(*a, *b, "cosim/run_config");
  expect_delivered<Announcement>(*a, *b, "cosim/announcement");
  expect_delivered<StepGrant>(*a, *b, "cosim/grant/x");
  expect_delivered<StepDone>(*a, *b, "cosim/done");
  expect_delivered<ParticipantEvent>(*a, *b, "cosim/event");
  expect_delivered<Roster>(*a, *b, "cosim/roster");
  expect_delivered<Shutdown>(*a, *b, "cosim/shutdown");
  expect_delivered<SwapRequest>(*a, *b, "cosim/swap_request");
  expect_delivered<SwapReply>(*a, *b, "cosim/swap_reply");
  expect_delivered<Ping>(*a, *b, "cosim/ping");
  expect_delivered<Stamped<CmgState>>(*a, *b, "cosim/d/plant/state");
  expect_delivered<Stamped<CmgMeasurement>>(*a, *b, "cosim/d/sensor/measurement");
  expect_delivered<Stamped<CmgCommand>>(*a, *b, "cosim/d/controller/command");
  expect_delivered<Stamped<CmgDisturbance>>(*a, *b, "cosim/d/disturbance/torque");
  expect_delivered<Stamped<CmgSaturationFlags>>(*a, *b, "cosim/d/plant/saturation");
  expect_delivered<Stamped<TendonArmState>>(*a, *b, "cosim/d/arm/state");
  expect_delivered<Stamped<TendonArmCommand>>(*a, *b, "cosim/d/arm/command");
  expect_delivered<Stamped<TendonArmOutputs>>(*a, *b, "cosim/d/arm/outputs");
  expect_delivered<Stamped<ChannelDraw>>(*a, *b, "cosim/d/sensor/draws");
  // A reader and a writer of one Transport match too, as on one DDS participant.
  expect_delivered<StepGrant>(*a, *a, "cosim/grant/self");
}

TEST(InprocTransport, SamplesOfOneWriterArriveInWriteOrder) {
  auto a = inproc(partition_of_test());
  auto b = inproc(partition_of_test());
  constexpr int kSamples = 5000;
  TopicQos qos;
  qos.depth = kSamples;  // nothing may be dropped: order alone is tested
  Inbox<StepGrant> inbox;
  auto reader = make_reader<StepGrant>(*b, "cosim/order", qos, inbox.callback());
  auto writer = make_writer<StepGrant>(*a, "cosim/order", qos);
  for (int k = 0; k < kSamples; ++k) writer.write(StepGrant{k, 0, 1, "", ""});
  ASSERT_TRUE(inbox.wait_for(kSamples));
  const auto got = inbox.items();
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kSamples));
  for (int k = 0; k < kSamples; ++k) ASSERT_EQ(got[k].step, k);
}

TEST(InprocTransport, AReaderThatFallsBehindKeepsTheLastDepthSamplesOfAWriter) {
  auto a = inproc(partition_of_test());
  auto b = inproc(partition_of_test());
  TopicQos qos;
  qos.depth = 3;
  std::binary_semaphore entered{0}, release{0};
  Inbox<StepGrant> inbox;
  auto collect = inbox.callback();
  auto reader = make_reader<StepGrant>(*b, "cosim/keep_last", qos, [&](const StepGrant& g) {
    if (g.step == 0) {  // hold the delivery thread inside the first callback
      entered.release();
      release.acquire();
    }
    collect(g);
  });
  auto writer = make_writer<StepGrant>(*a, "cosim/keep_last", qos);
  writer.write(StepGrant{0, 0, 1, "", ""});
  ASSERT_TRUE(entered.try_acquire_for(test::kDdsTimeout));
  for (int k = 1; k <= 10; ++k) writer.write(StepGrant{k, 0, 1, "", ""});
  release.release();
  ASSERT_TRUE(inbox.wait_for(4));
  // A probe written afterwards arrives after whatever else was going to arrive.
  writer.write(StepGrant{99, 0, 1, "", ""});
  ASSERT_TRUE(inbox.wait_for(5));
  std::vector<StepIndex> steps;
  for (const auto& g : inbox.items()) steps.push_back(g.step);
  EXPECT_EQ(steps, (std::vector<StepIndex>{0, 8, 9, 10, 99}));
}

TEST(InprocTransport, TransientLocalLateJoinerGetsTheLastDepthSamplesOfEachWriter) {
  auto a = inproc(partition_of_test());
  TopicQos qos;
  qos.transient_local = true;
  qos.depth = 3;
  auto w1 = make_writer<StepGrant>(*a, "cosim/late", qos);
  auto w2 = make_writer<StepGrant>(*a, "cosim/late", qos);
  for (StepIndex k = 1; k <= 5; ++k) w1.write(StepGrant{k, 0, 1, "", ""});
  w2.write(StepGrant{100, 0, 1, "", ""});
  auto late = inproc(partition_of_test());
  Inbox<StepGrant> inbox;
  auto reader = make_reader<StepGrant>(*late, "cosim/late", qos, inbox.callback());
  ASSERT_TRUE(inbox.wait_for(4));
  w1.write(StepGrant{6, 0, 1, "", ""});  // after the history
  ASSERT_TRUE(inbox.wait_for(5));
  std::vector<StepIndex> steps;
  for (const auto& g : inbox.items()) steps.push_back(g.step);
  EXPECT_EQ(steps, (std::vector<StepIndex>{3, 4, 5, 100, 6}));

  // A volatile reader gets no history, only what is written after it.
  Inbox<StepGrant> volatile_inbox;
  TopicQos volatile_qos = qos;
  volatile_qos.transient_local = false;
  auto volatile_reader =
      make_reader<StepGrant>(*late, "cosim/late", volatile_qos, volatile_inbox.callback());
  w1.write(StepGrant{7, 0, 1, "", ""});
  ASSERT_TRUE(volatile_inbox.wait_for(1));
  ASSERT_TRUE(inbox.wait_for(6));
  ASSERT_EQ(volatile_inbox.items().size(), 1u);
  EXPECT_EQ(volatile_inbox.items().front().step, 7);

  // A writer that is gone takes its history with it (TRANSIENT_LOCAL, not TRANSIENT).
  w1 = Writer<StepGrant>();
  Inbox<StepGrant> after;
  auto after_reader = make_reader<StepGrant>(*late, "cosim/late", qos, after.callback());
  ASSERT_TRUE(after.wait_for(1));
  w2.write(StepGrant{101, 0, 1, "", ""});
  ASSERT_TRUE(after.wait_for(2));
  std::vector<StepIndex> left;
  for (const auto& g : after.items()) left.push_back(g.step);
  EXPECT_EQ(left, (std::vector<StepIndex>{100, 101}));
}

TEST(InprocTransport, PartitionsAndDomainsNeverSeeEachOther) {
  const std::string p = partition_of_test();
  auto ours = inproc(p);
  auto other_partition = inproc(p + "-other");
  auto other_domain = inproc(p, 7);
  TopicQos qos;
  qos.transient_local = true;
  Inbox<StepGrant> heard, strangers_p, strangers_d;
  auto w_other_p = make_writer<StepGrant>(*other_partition, "cosim/grant", qos);
  auto w_other_d = make_writer<StepGrant>(*other_domain, "cosim/grant", qos);
  w_other_p.write(StepGrant{666, 0, 1, "", ""});
  w_other_d.write(StepGrant{667, 0, 1, "", ""});
  auto r = make_reader<StepGrant>(*ours, "cosim/grant", qos, heard.callback());
  auto w = make_writer<StepGrant>(*ours, "cosim/grant", qos);
  // Readers in the other partition and domain, created before our write.
  auto r_other_p =
      make_reader<StepGrant>(*other_partition, "cosim/mine", qos, strangers_p.callback());
  auto r_other_d = make_reader<StepGrant>(*other_domain, "cosim/mine", qos, strangers_d.callback());
  auto w_mine = make_writer<StepGrant>(*ours, "cosim/mine", qos);
  w_mine.write(StepGrant{1, 0, 1, "", ""});
  w.write(StepGrant{2, 0, 1, "", ""});
  ASSERT_TRUE(heard.wait_for(1));
  ASSERT_EQ(heard.items().size(), 1u);
  EXPECT_EQ(heard.items().front().step, 2);
  EXPECT_EQ(r.matched_writers(), 1);
  EXPECT_EQ(w_mine.matched_readers(), 0);
  EXPECT_EQ(w_other_p.matched_readers(), 0);
  EXPECT_EQ(w_other_d.matched_readers(), 0);
  // Delivery is queued in write order per Transport: a later probe on the strangers' own
  // buses arriving proves ours would have arrived before it.
  auto probe_p = make_writer<StepGrant>(*other_partition, "cosim/mine", qos);
  auto probe_d = make_writer<StepGrant>(*other_domain, "cosim/mine", qos);
  probe_p.write(StepGrant{3, 0, 1, "", ""});
  probe_d.write(StepGrant{3, 0, 1, "", ""});
  ASSERT_TRUE(strangers_p.wait_for(1));
  ASSERT_TRUE(strangers_d.wait_for(1));
  EXPECT_EQ(strangers_p.items().size(), 1u);
  EXPECT_EQ(strangers_p.items().front().step, 3);
  EXPECT_EQ(strangers_d.items().size(), 1u);
  EXPECT_EQ(strangers_d.items().front().step, 3);
}

TEST(InprocTransport, MatchedCountsFollowEndpointsAndDurability) {
  auto a = inproc(partition_of_test());
  auto b = inproc(partition_of_test());
  TopicQos tl;
  tl.transient_local = true;
  auto w = make_writer<StepGrant>(*a, "cosim/m", tl);
  EXPECT_EQ(w.matched_readers(), 0);
  auto r1 = make_reader<StepGrant>(*b, "cosim/m", tl, [](const StepGrant&) {});
  EXPECT_EQ(w.matched_readers(), 1);
  EXPECT_EQ(r1.matched_writers(), 1);
  {
    auto r2 = make_reader<StepGrant>(*a, "cosim/m", TopicQos{}, [](const StepGrant&) {});
    EXPECT_EQ(w.matched_readers(), 2);
    auto w2 = make_writer<StepGrant>(*b, "cosim/m", tl);
    EXPECT_EQ(r1.matched_writers(), 2);
    EXPECT_EQ(r2.matched_writers(), 2);
  }
  EXPECT_EQ(w.matched_readers(), 1);
  EXPECT_EQ(r1.matched_writers(), 1);
  // DDS's request/offered rule: a transient-local reader does not match a volatile writer.
  auto volatile_writer = make_writer<StepGrant>(*a, "cosim/m", TopicQos{});
  EXPECT_EQ(volatile_writer.matched_readers(), 0);
  EXPECT_EQ(r1.matched_writers(), 1);
}

TEST(InprocTransport, AliveWritersAreReportedFromCreationUntilDestruction) {
  auto a = inproc(partition_of_test());
  auto b = inproc(partition_of_test());
  std::mutex mu;
  std::condition_variable cv;
  std::vector<int> seen;
  auto on_alive = [&](int n) {
    std::lock_guard lock(mu);
    seen.push_back(n);
    cv.notify_all();
  };
  auto wait_seen = [&](std::size_t n) {
    std::unique_lock lock(mu);
    return cv.wait_for(lock, test::kDdsTimeout, [&] { return seen.size() >= n; });
  };
  TopicQos qos;
  qos.lease = std::chrono::milliseconds(50);  // no lapse in-process, however short
  auto w1 = make_writer<StepGrant>(*a, "cosim/alive/x", qos);
  auto reader = make_reader<StepGrant>(
      *b, "cosim/alive/x", qos, [](const StepGrant&) {}, on_alive);
  ASSERT_TRUE(wait_seen(1));  // a writer already there is reported to a new reader
  auto w2 = make_writer<StepGrant>(*b, "cosim/alive/x", qos);
  ASSERT_TRUE(wait_seen(2));
  w1 = Writer<StepGrant>();
  ASSERT_TRUE(wait_seen(3));
  w2 = Writer<StepGrant>();
  ASSERT_TRUE(wait_seen(4));
  std::lock_guard lock(mu);
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 1, 0}));
}

TEST(InprocTransport, WritesOverAnIdlBoundThrowWireBoundError) {
  auto a = inproc(partition_of_test());
  auto announce = make_writer<Announcement>(*a, "cosim/announcement", TopicQos{});
  Announcement ann = test::sample<Announcement>();  // name at its bound of 64: fine
  EXPECT_NO_THROW(announce.write(ann));
  ann.name += "x";
  EXPECT_THROW(announce.write(ann), WireBoundError);
  auto state = make_writer<Stamped<CmgState>>(*a, "cosim/d/plant/state", TopicQos{});
  Stamped<CmgState> s = test::sample<Stamped<CmgState>>();
  s.header.source = std::string(65, 's');
  try {
    state.write(s);
    ADD_FAILURE() << "no WireBoundError";
  } catch (const WireBoundError& e) {
    EXPECT_NE(std::string(e.what()).find("CmgState.hdr.source"), std::string::npos) << e.what();
  }
  auto roster = make_writer<Roster>(*a, "cosim/roster", TopicQos{});
  Roster r;
  r.entries.resize(257);
  EXPECT_THROW(roster.write(r), WireBoundError);
}

TEST(InprocTransport, ATopicHasOneType) {
  auto a = inproc(partition_of_test());
  auto b = inproc(partition_of_test());
  auto w = make_writer<StepGrant>(*a, "cosim/x", TopicQos{});
  EXPECT_THROW(make_writer<Shutdown>(*b, "cosim/x", TopicQos{}), std::invalid_argument);
  EXPECT_THROW(make_reader<Shutdown>(*a, "cosim/x", TopicQos{}, [](const Shutdown&) {}),
               std::invalid_argument);
}

// Two participants, each writing to the other from its callback while holding its own lock, as
// the runtime does (a done written under the participant's mutex reaches the orchestrator's
// callback, which takes the orchestrator's and writes the next grant). Delivered on the
// writer's thread, the first write would re-enter its writer's own lock. The locks are
// semaphores tried with a timeout, so a wrong transport fails the test instead of hanging it.
TEST(InprocTransport, CallbacksNeverRunOnTheWritersThread) {
  auto p1 = inproc(partition_of_test());
  auto p2 = inproc(partition_of_test());
  constexpr int kRounds = 200;
  std::binary_semaphore lock1{1}, lock2{1};
  std::atomic<int> rounds{0};
  std::atomic<bool> reentered{false};
  std::atomic<bool> on_writer_thread{false};
  std::thread::id writer_thread;
  Writer<StepGrant> to_p2, to_p1;
  Inbox<StepGrant> finished;
  auto finish = finished.callback();
  auto r1 = make_reader<StepGrant>(*p1, "cosim/to_p1", TopicQos{}, [&](const StepGrant& g) {
    if (std::this_thread::get_id() == writer_thread) on_writer_thread = true;
    if (!lock1.try_acquire_for(std::chrono::seconds(2))) {
      reentered = true;
      return;
    }
    if (++rounds < kRounds)
      to_p2.write(StepGrant{g.step + 1, 0, 1, "", ""});
    else
      finish(g);
    lock1.release();
  });
  auto r2 = make_reader<StepGrant>(*p2, "cosim/to_p2", TopicQos{}, [&](const StepGrant& g) {
    if (!lock2.try_acquire_for(std::chrono::seconds(2))) {
      reentered = true;
      return;
    }
    to_p1.write(StepGrant{g.step + 1, 0, 1, "", ""});
    lock2.release();
  });
  to_p2 = make_writer<StepGrant>(*p1, "cosim/to_p2", TopicQos{});
  to_p1 = make_writer<StepGrant>(*p2, "cosim/to_p1", TopicQos{});
  writer_thread = std::this_thread::get_id();
  ASSERT_TRUE(lock1.try_acquire_for(std::chrono::seconds(1)));
  to_p2.write(StepGrant{0, 0, 1, "", ""});  // under p1's lock, as the runtime writes
  lock1.release();
  ASSERT_TRUE(finished.wait_for(1)) << "rounds: " << rounds.load();
  EXPECT_FALSE(reentered);
  EXPECT_FALSE(on_writer_thread);
  EXPECT_EQ(finished.items().front().step, 2 * kRounds - 1);
}

// Readers destroyed while a writer keeps writing: after the destructor returns no callback of
// theirs runs (the state they use goes right after), while a surviving reader keeps receiving.
TEST(InprocTransport, NoCallbackAfterAReaderIsDestroyedMidStream) {
  auto writer_side = inproc(partition_of_test());
  auto reader_side = inproc(partition_of_test());
  TopicQos qos;
  qos.depth = 64;
  auto writer = make_writer<StepGrant>(*writer_side, "cosim/stream", qos);
  std::atomic<bool> stop{false};
  std::thread stream([&] {
    for (StepIndex k = 0; !stop; ++k) writer.write(StepGrant{k, 0, 1, "", ""});
  });
  Inbox<StepGrant> survivor;
  auto keep = make_reader<StepGrant>(*reader_side, "cosim/stream", qos, survivor.callback());
  std::atomic<int> after_destruction{0};
  for (int round = 0; round < 50; ++round) {
    auto destroyed = std::make_shared<std::atomic<bool>>(false);
    auto calls = std::make_shared<std::atomic<int>>(0);
    auto doomed = make_reader<StepGrant>(*reader_side, "cosim/stream", qos,
                                         [&, destroyed, calls](const StepGrant&) {
                                           if (*destroyed) ++after_destruction;
                                           ++*calls;
                                         });
    while (calls->load() < 5) std::this_thread::yield();  // mid-stream
    doomed = Reader<StepGrant>();
    *destroyed = true;
  }
  const std::size_t before = survivor.items().size();
  EXPECT_TRUE(survivor.wait_for(before + 100));
  stop = true;
  stream.join();
  EXPECT_EQ(after_destruction.load(), 0);
}

}  // namespace
}  // namespace cosim

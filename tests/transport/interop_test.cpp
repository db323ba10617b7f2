// Both backends in one process on one unique partition: samples cross in all four directions
// (fast->cyclone, cyclone->fast, cyclone->cyclone, fast->fast) unchanged, transient-local late
// joiners get the last `depth` samples, another partition is not heard, liveliness is reported.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <ostream>
#include <random>
#include <string>

#include "cosim/transport/transport.hpp"
#include "inbox.hpp"
#include "wire_samples.hpp"

namespace cosim {
namespace {

using test::Inbox;

std::string unique_partition(const std::string& what) {
  std::random_device rd;
  return "transport-test-" + what + "-" + std::to_string(getpid()) + "-" + std::to_string(rd());
}

struct Direction {
  Vendor from;
  Vendor to;
};

// Readable test names in ctest instead of "8-byte object <...>".
void PrintTo(const Direction& d, std::ostream* os) {
  *os << to_string(d.from) << "->" << to_string(d.to);
}

std::string direction_name(const ::testing::TestParamInfo<Direction>& info) {
  return std::string(to_string(info.param.from)) + "_to_" + to_string(info.param.to);
}

class TransportInterop : public ::testing::TestWithParam<Direction> {
 protected:
  void SetUp() override {
    partition_ = unique_partition("interop");
    writer_side_ = make_transport(GetParam().from, {partition_, 0, "", {}});
    reader_side_ = make_transport(GetParam().to, {partition_, 0, "", {}});
  }

  // A reader on `reader_side_`, a writer on `writer_side_`, and `value` must arrive unchanged.
  template <class T>
  void expect_delivered(const std::string& topic, const T& value) {
    SCOPED_TRACE(topic);
    Inbox<T> inbox;
    auto reader = make_reader<T>(*reader_side_, topic, TopicQos{}, inbox.callback());
    auto writer = make_writer<T>(*writer_side_, topic, TopicQos{});
    ASSERT_TRUE(test::write_until_received(writer, value, inbox));
    for (const T& got : inbox.items()) EXPECT_TRUE(test::same(value, got));
  }

  std::string partition_;
  std::unique_ptr<Transport> writer_side_;
  std::unique_ptr<Transport> reader_side_;
};

TEST_P(TransportInterop, SamplesArriveUnchanged) {
  expect_delivered("cosim/grant", test::sample<StepGrant>());
  expect_delivered("cosim/roster", test::sample<Roster>());
  expect_delivered("cosim/done", test::sample<StepDone>());
  expect_delivered("cosim/swap_request", test::sample<SwapRequest>());
  expect_delivered("cosim/swap_reply", test::sample<SwapReply>());
  expect_delivered("cosim/announce", test::sample<Announcement>());
  expect_delivered("cosim/run_config", test::sample<RunConfig>());
  expect_delivered("cosim/plant/state", test::sample<Stamped<CmgState>>());
  expect_delivered("cosim/plant/command", test::sample<Stamped<CmgCommand>>());
}

TEST_P(TransportInterop, TransientLocalLateJoinerGetsTheLastDepthSamples) {
  TopicQos qos;
  qos.transient_local = true;
  qos.depth = 3;
  auto writer = make_writer<StepGrant>(*writer_side_, "cosim/late", qos);
  for (StepIndex k = 1; k <= 5; ++k) writer.write(StepGrant{k, k * 10, 1, "", ""});

  // A participant created after the writes: a true late joiner.
  auto late_side = make_transport(GetParam().to, {partition_, 0, "", {}});
  Inbox<StepGrant> inbox;
  auto reader = make_reader<StepGrant>(*late_side, "cosim/late", qos, inbox.callback());
  ASSERT_TRUE(inbox.wait_for(3));
  const auto got = inbox.items();
  ASSERT_GE(got.size(), 3u);
  EXPECT_EQ(got[0].step, 3);
  EXPECT_EQ(got[1].step, 4);
  EXPECT_EQ(got[2].step, 5);
  EXPECT_EQ(got.size(), 3u);
}

TEST_P(TransportInterop, AnotherPartitionIsNotHeard) {
  auto other_side = make_transport(GetParam().from, {unique_partition("other"), 0, "", {}});
  Inbox<StepGrant> inbox;
  auto reader = make_reader<StepGrant>(*reader_side_, "cosim/grant", TopicQos{}, inbox.callback());
  auto stranger = make_writer<StepGrant>(*other_side, "cosim/grant", TopicQos{});
  auto writer = make_writer<StepGrant>(*writer_side_, "cosim/grant", TopicQos{});
  const StepGrant ours{1, 10, 1, "", ""};
  const StepGrant theirs{666, 6660, 9, "", ""};
  // Interleave the stranger's samples with ours until ours arrive: by then the stranger's
  // would have had every chance to get through too.
  const auto deadline = std::chrono::steady_clock::now() + test::kDdsTimeout;
  bool received = false;
  while (!received && std::chrono::steady_clock::now() < deadline) {
    stranger.write(theirs);
    writer.write(ours);
    received = inbox.wait_for(1, std::chrono::milliseconds(100));
  }
  stranger.write(theirs);
  writer.write(ours);
  ASSERT_TRUE(received);
  ASSERT_TRUE(inbox.wait_for(2));
  for (const StepGrant& g : inbox.items()) EXPECT_EQ(g, ours);
  EXPECT_EQ(stranger.matched_readers(), 0);
  EXPECT_GE(writer.matched_readers(), 1);
  EXPECT_GE(reader.matched_writers(), 1);
}

// Alive goes up when the writer appears and back to 0 once it is gone. Loss is detected by
// the lease, not by the writer's removal: a Fast DDS 2.9 reader does not notice a deleted
// Cyclone writer (it stays matched), but its liveliness lapses after one lease.
TEST_P(TransportInterop, AliveWritersAreReported) {
  TopicQos qos;
  qos.lease = std::chrono::milliseconds(1000);
  std::mutex mutex;
  std::condition_variable cv;
  int alive = -1;
  bool was_alive = false;  // latched: under load a lapse may follow at once
  auto reader = make_reader<StepGrant>(
      *reader_side_, "cosim/alive", qos, [](const StepGrant&) {},
      [&](int n) {
        std::lock_guard lock(mutex);
        alive = n;
        was_alive = was_alive || n >= 1;
        cv.notify_all();
      });
  auto writer = make_writer<StepGrant>(*writer_side_, "cosim/alive", qos);
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(cv.wait_for(lock, test::kDdsTimeout, [&] { return was_alive; }));
  }
  writer = Writer<StepGrant>();  // the writer goes away: its reader is told
  // Told, but not promptly across vendors: a Fast DDS reader has taken 13 to more than 30 s to
  // see a deleted Cyclone writer go (its participant stays; seen on this 2-core machine under
  // load), so the wait is three DDS timeouts. The runtime does not depend on it: a lapse is a
  // hint that the launcher's process check confirms (docs/swap_and_faults.md).
  std::unique_lock lock(mutex);
  EXPECT_TRUE(cv.wait_for(lock, 3 * test::kDdsTimeout, [&] { return alive == 0; }));
}

INSTANTIATE_TEST_SUITE_P(AllDirections, TransportInterop,
                         ::testing::Values(Direction{Vendor::fast, Vendor::cyclone},
                                           Direction{Vendor::cyclone, Vendor::fast},
                                           Direction{Vendor::cyclone, Vendor::cyclone},
                                           Direction{Vendor::fast, Vendor::fast}),
                         direction_name);

TEST(TransportMisc, CallbackExceptionsAreContained) {
  const std::string partition = unique_partition("throw");
  auto t = make_transport(Vendor::cyclone, {partition, 0, "", {}});
  auto f = make_transport(Vendor::fast, {partition, 0, "", {}});
  Inbox<StepGrant> inbox;
  auto thrower = make_reader<StepGrant>(*t, "cosim/grant", TopicQos{},
                                        [](const StepGrant&) { throw std::runtime_error("boom"); });
  auto thrower_fast = make_reader<StepGrant>(
      *f, "cosim/grant", TopicQos{}, [](const StepGrant&) { throw std::runtime_error("boom"); });
  auto reader = make_reader<StepGrant>(*t, "cosim/grant", TopicQos{}, inbox.callback());
  auto writer = make_writer<StepGrant>(*f, "cosim/grant", TopicQos{});
  EXPECT_TRUE(test::write_until_received(writer, StepGrant{1, 2, 3, "", ""}, inbox));
}

TEST(TransportMisc, TopicNameReuseWithAnotherTypeIsRefused) {
  for (Vendor v : {Vendor::fast, Vendor::cyclone}) {
    auto t = make_transport(v, {unique_partition("clash"), 0, "", {}});
    auto w = make_writer<StepGrant>(*t, "cosim/x", TopicQos{});
    auto w2 = make_writer<StepGrant>(*t, "cosim/x", TopicQos{});  // same type: reused
    EXPECT_THROW(make_writer<Shutdown>(*t, "cosim/x", TopicQos{}), std::invalid_argument);
  }
}

}  // namespace
}  // namespace cosim

namespace cosim {
namespace {

// Readers destroyed while samples keep arriving: the destructor returns only once no callback
// of theirs runs, and none runs afterwards (a surviving reader proves samples kept flowing).
TEST(TransportMisc, NoCallbackAfterReaderIsDestroyed) {
  for (Vendor v : {Vendor::fast, Vendor::cyclone}) {
    SCOPED_TRACE(to_string(v));
    const std::string partition = unique_partition("destroy");
    auto reader_side = make_transport(v, {partition, 0, "", {}});
    auto writer_side = make_transport(v, {partition, 0, "", {}});
    std::atomic<int> calls{0};
    std::atomic<bool> destroyed{false};
    std::atomic<bool> called_after_destruction{false};
    auto doomed =
        make_reader<StepGrant>(*reader_side, "cosim/grant", TopicQos{}, [&](const StepGrant&) {
          if (destroyed) called_after_destruction = true;
          ++calls;
        });
    Inbox<StepGrant> survivor;
    auto witness =
        make_reader<StepGrant>(*reader_side, "cosim/grant", TopicQos{}, survivor.callback());
    auto writer = make_writer<StepGrant>(*writer_side, "cosim/grant", TopicQos{});
    ASSERT_TRUE(test::write_until_received(writer, StepGrant{0, 0, 0, "", ""}, survivor));
    for (StepIndex k = 1; k <= 20; ++k) writer.write(StepGrant{k, k, 0, "", ""});
    doomed = Reader<StepGrant>();
    destroyed = true;
    const std::size_t seen = survivor.items().size();
    for (StepIndex k = 21; k <= 40; ++k) writer.write(StepGrant{k, k, 0, "", ""});
    EXPECT_TRUE(survivor.wait_for(seen + 1));
    EXPECT_FALSE(called_after_destruction);
    EXPECT_GT(calls.load(), 0);
  }
}

}  // namespace
}  // namespace cosim

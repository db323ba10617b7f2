// Plain -> wire -> plain gives back the same value for every type on both backends, and
// values over an IDL bound are refused on write with the type and field named.
#include <gtest/gtest.h>

#include <string>

#include "cyclone/cyclone_convert.hpp"
#include "cyclone/cyclone_types.hpp"
#include "fastdds/fastdds_convert.hpp"
#include "fastdds/fastdds_types.hpp"
#include "wire_samples.hpp"

namespace cosim {
namespace {

template <class T>
T fast_round_trip(const T& in) {
  typename fastdds_wire::FastTypes<T>::Wire wire;
  fastdds_wire::to_wire(in, wire);
  T out;
  fastdds_wire::from_wire(wire, out);
  return out;
}

template <class T>
T cyclone_round_trip(const T& in) {
  typename cyclone_wire::CycloneTypes<T>::Wire wire{};
  cyclone_wire::Scratch scratch;
  cyclone_wire::to_wire(in, wire, scratch);
  T out;
  cyclone_wire::from_wire(wire, out);
  return out;
}

template <class T>
class TransportWireRoundTrip : public ::testing::Test {};

using AllTypes =
    ::testing::Types<RunConfig, Announcement, StepGrant, StepDone, ParticipantEvent, Roster,
                     Shutdown, SwapRequest, SwapReply, Ping, Stamped<CmgState>,
                     Stamped<CmgMeasurement>, Stamped<CmgCommand>, Stamped<CmgDisturbance>,
                     Stamped<CmgSaturationFlags>, Stamped<TendonArmState>,
                     Stamped<TendonArmCommand>, Stamped<TendonArmOutputs>, Stamped<ChannelDraw>>;
TYPED_TEST_SUITE(TransportWireRoundTrip, AllTypes);

TYPED_TEST(TransportWireRoundTrip, FastDdsGivesBackTheSameValue) {
  const TypeParam in = test::sample<TypeParam>();
  EXPECT_TRUE(test::same(in, fast_round_trip(in)));
  const TypeParam defaults{};
  EXPECT_TRUE(test::same(defaults, fast_round_trip(defaults)));
}

TYPED_TEST(TransportWireRoundTrip, CycloneGivesBackTheSameValue) {
  const TypeParam in = test::sample<TypeParam>();
  EXPECT_TRUE(test::same(in, cyclone_round_trip(in)));
  const TypeParam defaults{};
  EXPECT_TRUE(test::same(defaults, cyclone_round_trip(defaults)));
}

// Runs `convert` on both backends and expects a WireBoundError naming `field`.
template <class T>
void expect_bound_error(const T& value, const std::string& field) {
  for (const char* backend : {"fast", "cyclone"}) {
    SCOPED_TRACE(backend);
    try {
      if (std::string(backend) == "fast") {
        fast_round_trip(value);
      } else {
        cyclone_round_trip(value);
      }
      ADD_FAILURE() << "no WireBoundError for " << field;
    } catch (const WireBoundError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

TEST(TransportWireBounds, NameOverSixtyFourCharacters) {
  Announcement a = test::sample<Announcement>();
  a.name = std::string(65, 'n');
  expect_bound_error(a, "Announcement.name");
}

TEST(TransportWireBounds, DetailOverTheFreeTextBound) {
  StepDone d = test::sample<StepDone>();
  d.detail = std::string(1025, 'd');
  expect_bound_error(d, "StepDone.detail");
  Shutdown s = test::sample<Shutdown>();
  s.reason = std::string(2000, 'r');
  expect_bound_error(s, "Shutdown.reason");
}

TEST(TransportWireBounds, HeaderSourceIsNamedUnderTheDataType) {
  Stamped<CmgCommand> c = test::sample<Stamped<CmgCommand>>();
  c.header.source = std::string(65, 's');
  expect_bound_error(c, "CmgCommand.hdr.source");
}

TEST(TransportWireBounds, RosterEntriesAndTheirNames) {
  Roster r = test::sample<Roster>();
  r.entries.resize(257);
  expect_bound_error(r, "Roster.entries");
  Roster n = test::sample<Roster>();
  n.entries[1].role = std::string(65, 'r');
  expect_bound_error(n, "RosterEntry.role");
}

TEST(TransportWireBounds, ValuesAtTheBoundPass) {
  Announcement a = test::sample<Announcement>();  // name 64, detail 1024 characters
  EXPECT_TRUE(test::same(a, fast_round_trip(a)));
  EXPECT_TRUE(test::same(a, cyclone_round_trip(a)));
}

TEST(TransportWireBounds, UnboundedStringsHaveNoLimit) {
  RunConfig c = test::sample<RunConfig>();
  c.scenario_yaml = std::string(200000, 'y');
  c.out_dir = std::string(5000, 'o');
  EXPECT_TRUE(test::same(c, fast_round_trip(c)));
  EXPECT_TRUE(test::same(c, cyclone_round_trip(c)));
}

TEST(TransportVendor, NamesRoundTrip) {
  EXPECT_EQ(parse_vendor(to_string(Vendor::fast)), Vendor::fast);
  EXPECT_EQ(parse_vendor(to_string(Vendor::cyclone)), Vendor::cyclone);
  EXPECT_THROW(parse_vendor("opendds"), std::invalid_argument);
}

}  // namespace
}  // namespace cosim

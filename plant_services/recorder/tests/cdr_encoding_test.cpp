// The bytes the recorder stores for a sample (cosim/core/xcdr1.hpp) are the bytes DDS carries:
// for every data type, equal to Fast DDS's generated serializer's payload and to the
// serialized sample Cyclone DDS hands a reader (written and taken through a real Cyclone
// writer and reader in this process: the serdata a local reader gets is the writer's own).
// Each with several header values (source lengths that move the alignment, shadow, parts).
#include "cosim/core/xcdr1.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "cyclone_loop.hpp"
#include "fastdds/fastdds_convert.hpp"
#include "fastdds/fastdds_types.hpp"
#include "wire_samples.hpp"

namespace cosim {
namespace {

template <class T>
std::vector<std::uint8_t> fast_bytes(const T& plain) {
  typename fastdds_wire::FastTypes<T>::Wire wire;
  fastdds_wire::to_wire(plain, wire);
  typename fastdds_wire::FastTypes<T>::PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&wire)());
  EXPECT_TRUE(type.serialize(&wire, &payload));
  return {payload.data, payload.data + payload.length};
}

template <class T>
std::vector<Stamped<T>> variants() {
  std::vector<Stamped<T>> v;
  v.push_back(test::sample<Stamped<T>>());
  v.push_back(Stamped<T>{});
  for (const std::string& src :
       std::vector<std::string>{"p", "plant", "sensor_a", "controller_b", std::string(63, 'x')}) {
    Stamped<T> s = test::sample<Stamped<T>>();
    s.header.source = src;
    s.header.shadow = src.size() % 2 == 1;
    s.header.offset_ns = -1'250'000;
    s.header.part = 1;
    s.header.parts = 3;
    v.push_back(s);
  }
  return v;
}

template <class T>
class CdrEncoding : public ::testing::Test {};

using DataTypes =
    ::testing::Types<CmgState, CmgMeasurement, CmgCommand, CmgDisturbance, CmgSaturationFlags,
                     TendonArmState, TendonArmCommand, TendonArmOutputs, ChannelDraw>;
TYPED_TEST_SUITE(CdrEncoding, DataTypes);

TYPED_TEST(CdrEncoding, EqualsFastDdsSerializedPayload) {
  for (const auto& s : variants<TypeParam>()) {
    const auto ours = cdr::encode(s);
    EXPECT_EQ(ours, fast_bytes(s)) << "source '" << s.header.source << "'";
    ASSERT_GE(ours.size(), 4u);
    EXPECT_EQ(ours[0], 0x00);  // CDR_LE, options 0
    EXPECT_EQ(ours[1], 0x01);
    EXPECT_EQ(ours[2], 0x00);
    EXPECT_EQ(ours[3], 0x00);
  }
}

TYPED_TEST(CdrEncoding, EqualsWhatACycloneReaderReceives) {
  test::CycloneLoop loop;
  ASSERT_TRUE(loop.ok()) << "cannot create a Cyclone participant";
  int i = 0;
  for (const auto& s : variants<TypeParam>()) {
    const std::string topic =
        "cdr_encoding_" + std::to_string(::getpid()) + "_" +
        ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
        std::to_string(i++);
    EXPECT_EQ(cdr::encode(s), loop.bytes(s, topic)) << "source '" << s.header.source << "'";
  }
}

}  // namespace
}  // namespace cosim

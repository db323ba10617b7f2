// The bytes the recorder stores for a sample (cdr_encoding.hpp) are the bytes DDS carries:
// for every data type, equal to Fast DDS's generated serializer's payload and to the
// serialized sample Cyclone DDS hands a reader (written and taken through a real Cyclone
// writer and reader in this process: the serdata a local reader gets is the writer's own).
// Each with several header values (source lengths that move the alignment, shadow, parts).
#include "cdr_encoding.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "cyclone/cyclone_convert.hpp"
#include "cyclone/cyclone_types.hpp"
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

class CycloneLoop {
 public:
  CycloneLoop() { participant_ = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr); }
  ~CycloneLoop() {
    if (participant_ > 0) dds_delete(participant_);
  }
  bool ok() const { return participant_ > 0; }

  template <class T>
  std::vector<std::uint8_t> bytes(const T& plain, const std::string& topic_name) {
    using C = cyclone_wire::CycloneTypes<T>;
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    const dds_entity_t topic =
        dds_create_topic(participant_, C::descriptor(), topic_name.c_str(), qos, nullptr);
    const dds_entity_t reader = dds_create_reader(participant_, topic, qos, nullptr);
    const dds_entity_t writer = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    std::vector<std::uint8_t> out;
    if (topic < 0 || reader < 0 || writer < 0) {
      ADD_FAILURE() << "cannot create Cyclone entities for " << topic_name;
      return out;
    }
    typename C::Wire wire{};
    cyclone_wire::Scratch scratch;
    cyclone_wire::to_wire(plain, wire, scratch);
    EXPECT_EQ(dds_write(writer, &wire), DDS_RETCODE_OK);
    struct ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    for (int i = 0; i < 200 && !sd; ++i) {  // local delivery is synchronous; allow for it not
      if (dds_takecdr(reader, &sd, 1, &info, DDS_ANY_STATE) == 1) break;
      sd = nullptr;
      dds_sleepfor(DDS_MSECS(10));
    }
    if (!sd) {
      ADD_FAILURE() << "Cyclone reader got no sample on " << topic_name;
    } else {
      out.resize(ddsi_serdata_size(sd));
      ddsi_serdata_to_ser(sd, 0, out.size(), out.data());
      ddsi_serdata_unref(sd);
    }
    dds_delete(writer);
    dds_delete(reader);
    dds_delete(topic);
    return out;
  }

 private:
  dds_entity_t participant_ = -1;
};

template <class T>
std::vector<Stamped<T>> variants() {
  std::vector<Stamped<T>> v;
  v.push_back(test::sample<Stamped<T>>());
  v.push_back(Stamped<T>{});
  for (const std::string src : {"p", "plant", "sensor_a", "controller_b", std::string(63, 'x')}) {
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
  CycloneLoop loop;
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

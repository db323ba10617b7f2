#include "cyclone_loop.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include "cyclone/cyclone_convert.hpp"
#include "cyclone/cyclone_types.hpp"

namespace cosim::test {

CycloneLoop::CycloneLoop() {
  participant_ = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr);
}

CycloneLoop::~CycloneLoop() {
  if (participant_ > 0) dds_delete(participant_);
}

template <class T>
std::vector<std::uint8_t> CycloneLoop::bytes(const T& plain, const std::string& topic_name) {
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

template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<CmgState>&, const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<CmgMeasurement>&,
                                                      const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<CmgCommand>&,
                                                      const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<CmgDisturbance>&,
                                                      const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<CmgSaturationFlags>&,
                                                      const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<TendonArmState>&,
                                                      const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<TendonArmCommand>&,
                                                      const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<TendonArmOutputs>&,
                                                      const std::string&);
template std::vector<std::uint8_t> CycloneLoop::bytes(const Stamped<ChannelDraw>&,
                                                      const std::string&);

}  // namespace cosim::test

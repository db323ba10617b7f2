#include "cyclone/cyclone_transport.hpp"

#include <stdexcept>

#include "cyclone/cyclone_participant.hpp"
#include "cyclone/cyclone_qos.hpp"
#include "cyclone/cyclone_reader.hpp"
#include "cyclone/cyclone_writer.hpp"
#include "type_dispatch.hpp"

namespace cosim::detail {

CycloneTransport::CycloneTransport(const TransportOptions& options)
    : participant_(std::make_shared<CycloneParticipant>(options)) {}

CycloneTransport::~CycloneTransport() = default;

std::unique_ptr<RawWriter> CycloneTransport::create_writer(TypeId type, const std::string& topic,
                                                           const TopicQos& qos) {
  return visit_type(
      type, [&]<class Plain>(std::type_identity<Plain>) -> std::unique_ptr<RawWriter> {
        const dds_entity_t t =
            participant_->topic(topic, cyclone_wire::CycloneTypes<Plain>::descriptor());
        const CycloneQos wqos = make_cyclone_qos(qos);
        const dds_entity_t w =
            cyclone_check(dds_create_writer(participant_->publisher(), t, wqos.get(), nullptr),
                          "create_writer on topic '" + topic + "'");
        return std::make_unique<CycloneWriter<Plain>>(participant_, topic, w);
      });
}

std::unique_ptr<RawReader> CycloneTransport::create_reader(TypeId type, const std::string& topic,
                                                           const TopicQos& qos,
                                                           ReaderCallbacks cbs) {
  if (!cbs.on_sample) throw std::invalid_argument("reader on '" + topic + "' without on_sample");
  return visit_type(
      type, [&]<class Plain>(std::type_identity<Plain>) -> std::unique_ptr<RawReader> {
        const dds_entity_t t =
            participant_->topic(topic, cyclone_wire::CycloneTypes<Plain>::descriptor());
        const CycloneQos rqos = make_cyclone_qos(qos);
        return std::make_unique<CycloneReader<Plain>>(participant_, topic, t, rqos.get(),
                                                      std::move(cbs));
      });
}

}  // namespace cosim::detail

#include "fastdds/fastdds_transport.hpp"

#include <stdexcept>

#include "fastdds/fastdds_participant.hpp"
#include "fastdds/fastdds_qos.hpp"
#include "fastdds/fastdds_reader.hpp"
#include "fastdds/fastdds_writer.hpp"
#include "type_dispatch.hpp"

namespace cosim::detail {

namespace dds = eprosima::fastdds::dds;

FastDdsTransport::FastDdsTransport(const TransportOptions& options)
    : participant_(std::make_shared<FastDdsParticipant>(options)) {}

FastDdsTransport::~FastDdsTransport() = default;

std::unique_ptr<RawWriter> FastDdsTransport::create_writer(TypeId type, const std::string& topic,
                                                           const TopicQos& qos) {
  return visit_type(
      type, [&]<class Plain>(std::type_identity<Plain>) -> std::unique_ptr<RawWriter> {
        using PubSub = typename fastdds_wire::FastTypes<Plain>::PubSub;
        dds::Topic* t = participant_->topic(topic, new PubSub());
        dds::DataWriterQos wqos = participant_->publisher()->get_default_datawriter_qos();
        apply(qos, wqos);
        dds::DataWriter* w = participant_->publisher()->create_datawriter(t, wqos);
        if (w == nullptr) throw std::runtime_error("create_datawriter on '" + topic + "' failed");
        return std::make_unique<FastDdsWriter<Plain>>(participant_, topic, w);
      });
}

std::unique_ptr<RawReader> FastDdsTransport::create_reader(TypeId type, const std::string& topic,
                                                           const TopicQos& qos,
                                                           ReaderCallbacks cbs) {
  if (!cbs.on_sample) throw std::invalid_argument("reader on '" + topic + "' without on_sample");
  return visit_type(
      type, [&]<class Plain>(std::type_identity<Plain>) -> std::unique_ptr<RawReader> {
        using PubSub = typename fastdds_wire::FastTypes<Plain>::PubSub;
        dds::Topic* t = participant_->topic(topic, new PubSub());
        dds::DataReaderQos rqos = participant_->subscriber()->get_default_datareader_qos();
        apply(qos, rqos);
        return std::make_unique<FastDdsReader<Plain>>(participant_, topic, t, rqos, std::move(cbs));
      });
}

}  // namespace cosim::detail

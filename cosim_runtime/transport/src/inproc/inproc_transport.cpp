#include "inproc/inproc_transport.hpp"

#include <stdexcept>

#include "inproc/inproc_bus.hpp"
#include "inproc/inproc_delivery.hpp"
#include "inproc/inproc_reader.hpp"
#include "inproc/inproc_writer.hpp"
#include "type_dispatch.hpp"

namespace cosim::detail {

InprocTransport::InprocTransport(const TransportOptions& options)
    : bus_(InprocBus::attach(options.domain, options.partition)),
      delivery_(std::make_shared<InprocDelivery>()) {}

InprocTransport::~InprocTransport() = default;

std::unique_ptr<RawWriter> InprocTransport::create_writer(TypeId type, const std::string& topic,
                                                          const TopicQos& qos) {
  InprocTopic& t = bus_->topic(topic, type);
  return visit_type(type,
                    [&]<class Plain>(std::type_identity<Plain>) -> std::unique_ptr<RawWriter> {
                      return std::make_unique<InprocWriter<Plain>>(bus_, t, qos);
                    });
}

std::unique_ptr<RawReader> InprocTransport::create_reader(TypeId type, const std::string& topic,
                                                          const TopicQos& qos,
                                                          ReaderCallbacks cbs) {
  if (!cbs.on_sample) throw std::invalid_argument("reader on '" + topic + "' without on_sample");
  InprocTopic& t = bus_->topic(topic, type);
  return std::make_unique<InprocReader>(bus_, t, qos, std::move(cbs), delivery_);
}

}  // namespace cosim::detail

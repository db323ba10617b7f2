#pragma once
// The in-process backend of cosim::Transport (`cosim run --inproc`): every participant of a run
// is a thread of one process. Transports created with the same (domain, partition) share a bus
// (inproc_bus.hpp); each Transport has its own delivery thread (inproc_delivery.hpp), as a DDS
// participant has its listener thread. Semantics kept from the DDS backends: RELIABLE,
// KEEP_LAST depth, TRANSIENT_LOCAL late joiners, matched counts, alive writers, WireBoundError,
// one type per topic, callbacks never on the writer's thread. TransportOptions::config_file
// has no meaning here and is ignored.
#include <memory>

#include "cosim/transport/transport.hpp"

namespace cosim::detail {

class InprocBus;
class InprocDelivery;

class InprocTransport final : public Transport {
 public:
  explicit InprocTransport(const TransportOptions& options);
  ~InprocTransport() override;

  Vendor vendor() const override { return Vendor::inproc; }
  std::unique_ptr<RawWriter> create_writer(TypeId type, const std::string& topic,
                                           const TopicQos& qos) override;
  std::unique_ptr<RawReader> create_reader(TypeId type, const std::string& topic,
                                           const TopicQos& qos, ReaderCallbacks cbs) override;

 private:
  std::shared_ptr<InprocBus> bus_;
  std::shared_ptr<InprocDelivery> delivery_;
};

}  // namespace cosim::detail

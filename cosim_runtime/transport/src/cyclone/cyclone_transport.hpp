#pragma once
// The Cyclone DDS (C API) backend of cosim::Transport.
#include <memory>

#include "cosim/transport/transport.hpp"

namespace cosim::detail {

class CycloneParticipant;

class CycloneTransport final : public Transport {
 public:
  explicit CycloneTransport(const TransportOptions& options);
  ~CycloneTransport() override;

  Vendor vendor() const override { return Vendor::cyclone; }
  std::unique_ptr<RawWriter> create_writer(TypeId type, const std::string& topic,
                                           const TopicQos& qos) override;
  std::unique_ptr<RawReader> create_reader(TypeId type, const std::string& topic,
                                           const TopicQos& qos, ReaderCallbacks cbs) override;

 private:
  std::shared_ptr<CycloneParticipant> participant_;
};

}  // namespace cosim::detail

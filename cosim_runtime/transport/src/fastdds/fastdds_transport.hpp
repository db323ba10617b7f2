#pragma once
// The Fast DDS backend of cosim::Transport.
#include <memory>

#include "cosim/transport/transport.hpp"

namespace cosim::detail {

class FastDdsParticipant;

class FastDdsTransport final : public Transport {
 public:
  explicit FastDdsTransport(const TransportOptions& options);
  ~FastDdsTransport() override;

  Vendor vendor() const override { return Vendor::fast; }
  std::unique_ptr<RawWriter> create_writer(TypeId type, const std::string& topic,
                                           const TopicQos& qos) override;
  std::unique_ptr<RawReader> create_reader(TypeId type, const std::string& topic,
                                           const TopicQos& qos, ReaderCallbacks cbs) override;

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
};

}  // namespace cosim::detail

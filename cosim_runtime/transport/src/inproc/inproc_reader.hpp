#pragma once
// Reader in-process: registered on its topic with an endpoint that its Transport's delivery
// thread calls back. After the destructor returns, no callback runs: the topic forgets the
// reader first (nothing new is queued), then the endpoint's guard waits for a callback in
// flight and turns what is still queued into no-ops.
#include <memory>

#include "inproc/inproc_bus.hpp"
#include "inproc/inproc_endpoint.hpp"

namespace cosim::detail {

class InprocReader final : public RawReader {
 public:
  InprocReader(std::shared_ptr<InprocBus> bus, InprocTopic& topic, const TopicQos& qos,
               ReaderCallbacks cbs, std::shared_ptr<InprocDelivery> delivery)
      : bus_(std::move(bus)),
        topic_(topic),
        endpoint_(std::make_shared<InprocEndpoint>(topic.name(), std::move(cbs))),
        delivery_(delivery),
        id_(topic_.add_reader(qos, endpoint_, std::move(delivery))) {}
  ~InprocReader() override {
    topic_.remove_reader(id_);
    endpoint_->close();
  }
  int matched_writers() const override { return topic_.matched_writers(id_); }

 private:
  std::shared_ptr<InprocBus> bus_;  // owns topic_
  InprocTopic& topic_;
  std::shared_ptr<InprocEndpoint> endpoint_;
  std::shared_ptr<InprocDelivery> delivery_;  // outlives the reader's last callback
  std::uint64_t id_;
};

}  // namespace cosim::detail

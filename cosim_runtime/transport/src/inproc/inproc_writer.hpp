#pragma once
// Writer of one plain type in-process: bounds checked as on DDS, then one copy of the value is
// queued for every matched reader. No serialization: a plain struct copied is the value a DDS
// reader gets back after CDR, which carries doubles (IEEE 754, 8 bytes), integers and strings
// unchanged; so recordings made in-process are byte for byte those made over DDS.
#include <memory>

#include "inproc/inproc_bounds.hpp"
#include "inproc/inproc_bus.hpp"

namespace cosim::detail {

template <class Plain>
class InprocWriter final : public RawWriter {
 public:
  InprocWriter(std::shared_ptr<InprocBus> bus, InprocTopic& topic, const TopicQos& qos)
      : bus_(std::move(bus)), topic_(topic), id_(topic_.add_writer(qos)) {}
  ~InprocWriter() override { topic_.remove_writer(id_); }

  void write(const void* plain) override {
    const Plain& v = *static_cast<const Plain*>(plain);
    inproc_bounds::check(v);
    topic_.publish(id_, std::make_shared<const Plain>(v));
  }
  int matched_readers() const override { return topic_.matched_readers(id_); }

 private:
  std::shared_ptr<InprocBus> bus_;  // owns topic_
  InprocTopic& topic_;
  std::uint64_t id_;
};

}  // namespace cosim::detail

#pragma once
// Writer of one plain type over Fast DDS: convert (bounds checked), then write.
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <memory>
#include <stdexcept>
#include <string>

#include "fastdds/fastdds_convert.hpp"
#include "fastdds/fastdds_participant.hpp"
#include "fastdds/fastdds_types.hpp"

namespace cosim::detail {

template <class Plain>
class FastDdsWriter final : public RawWriter {
 public:
  using Wire = typename fastdds_wire::FastTypes<Plain>::Wire;

  FastDdsWriter(std::shared_ptr<FastDdsParticipant> participant, std::string topic,
                eprosima::fastdds::dds::DataWriter* writer)
      : participant_(std::move(participant)), topic_(std::move(topic)), writer_(writer) {}

  ~FastDdsWriter() override { participant_->publisher()->delete_datawriter(writer_); }

  void write(const void* plain) override {
    Wire wire;
    fastdds_wire::to_wire(*static_cast<const Plain*>(plain), wire);
    if (!writer_->write(&wire)) {
      throw std::runtime_error("Fast DDS write on topic '" + topic_ + "' failed");
    }
  }

  int matched_readers() const override {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
  std::string topic_;
  eprosima::fastdds::dds::DataWriter* writer_;
};

}  // namespace cosim::detail

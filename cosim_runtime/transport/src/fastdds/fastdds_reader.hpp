#pragma once
// Reader of one plain type over Fast DDS. Listener-driven (measured about twice as fast as a
// waitset here): on_data_available takes everything, converts, and calls back.
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <memory>
#include <string>

#include "callback_errors.hpp"
#include "callback_guard.hpp"
#include "fastdds/fastdds_convert.hpp"
#include "fastdds/fastdds_participant.hpp"
#include "fastdds/fastdds_types.hpp"

namespace cosim::detail {

template <class Plain>
class FastDdsReader final : public RawReader, private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Wire = typename fastdds_wire::FastTypes<Plain>::Wire;

  // Creates the DataReader with this object as its listener, so no sample precedes it.
  FastDdsReader(std::shared_ptr<FastDdsParticipant> participant, std::string topic,
                eprosima::fastdds::dds::Topic* dds_topic,
                const eprosima::fastdds::dds::DataReaderQos& qos, ReaderCallbacks cbs)
      : participant_(std::move(participant)), topic_(std::move(topic)), cbs_(std::move(cbs)) {
    using eprosima::fastdds::dds::StatusMask;
    reader_ = participant_->subscriber()->create_datareader(
        dds_topic, qos, this, StatusMask::data_available() << StatusMask::liveliness_changed());
    if (reader_ == nullptr) {
      throw std::runtime_error("Fast DDS create_datareader on topic '" + topic_ + "' failed");
    }
  }

  ~FastDdsReader() override {
    guard_.close();
    reader_->set_listener(nullptr);
    participant_->subscriber()->delete_datareader(reader_);
  }

  int matched_writers() const override {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    guard_.run([&] {
      Wire wire;
      eprosima::fastdds::dds::SampleInfo info;
      while (reader->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        invoke_logged("fast", topic_, [&] {
          Plain plain;
          fastdds_wire::from_wire(wire, plain);
          cbs_.on_sample(&plain);
        });
      }
    });
  }

  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    if (!cbs_.on_alive_writers_changed) return;
    guard_.run([&] {
      invoke_logged("fast", topic_, [&] { cbs_.on_alive_writers_changed(s.alive_count); });
    });
  }

  std::shared_ptr<FastDdsParticipant> participant_;
  std::string topic_;
  ReaderCallbacks cbs_;
  CallbackGuard guard_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace cosim::detail

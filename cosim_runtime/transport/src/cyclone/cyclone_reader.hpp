#pragma once
// Reader of one plain type over Cyclone. Listener-driven (measured about twice as fast as a
// waitset here): on data available, take everything (loaned), convert, and call back.
#include <memory>
#include <stdexcept>
#include <string>

#include "callback_errors.hpp"
#include "callback_guard.hpp"
#include "cyclone/cyclone_convert.hpp"
#include "cyclone/cyclone_participant.hpp"
#include "cyclone/cyclone_types.hpp"

namespace cosim::detail {

template <class Plain>
class CycloneReader final : public RawReader {
 public:
  using Wire = typename cyclone_wire::CycloneTypes<Plain>::Wire;

  // Creates the reader with its listener attached, so no sample precedes it.
  CycloneReader(std::shared_ptr<CycloneParticipant> participant, std::string topic,
                dds_entity_t dds_topic, const dds_qos_t* qos, ReaderCallbacks cbs)
      : participant_(std::move(participant)), topic_(std::move(topic)), cbs_(std::move(cbs)) {
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneReader::on_data_available);
    dds_lset_liveliness_changed(listener, &CycloneReader::on_liveliness_changed);
    reader_ = dds_create_reader(participant_->subscriber(), dds_topic, qos, listener);
    dds_delete_listener(listener);
    cyclone_check(reader_, "create_reader on topic '" + topic_ + "'");
  }

  // dds_delete waits for a listener in progress; the guard makes it explicit and also covers
  // the liveliness callback.
  ~CycloneReader() override {
    guard_.close();
    dds_delete(reader_);
  }

  int matched_writers() const override {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(reader_, &status) < 0) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  static constexpr std::uint32_t kBatch = 16;

  static void on_data_available(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CycloneReader*>(arg);
    self->guard_.run([&] { self->take_all(reader); });
  }

  static void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status,
                                    void* arg) {
    auto* self = static_cast<CycloneReader*>(arg);
    if (!self->cbs_.on_alive_writers_changed) return;
    self->guard_.run([&] {
      invoke_logged("cyclone", self->topic_, [&] {
        self->cbs_.on_alive_writers_changed(static_cast<int>(status.alive_count));
      });
    });
  }

  void take_all(dds_entity_t reader) {
    void* samples[kBatch];
    dds_sample_info_t infos[kBatch];
    for (;;) {
      samples[0] = nullptr;  // ask Cyclone to loan the samples
      const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
      if (n <= 0) return;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        invoke_logged("cyclone", topic_, [&] {
          Plain plain;
          cyclone_wire::from_wire(*static_cast<const Wire*>(samples[i]), plain);
          cbs_.on_sample(&plain);
        });
      }
      dds_return_loan(reader, samples, n);
      if (static_cast<std::uint32_t>(n) < kBatch) return;
    }
  }

  std::shared_ptr<CycloneParticipant> participant_;
  std::string topic_;
  ReaderCallbacks cbs_;
  CallbackGuard guard_;
  dds_entity_t reader_ = 0;
};

}  // namespace cosim::detail

#pragma once
// Writer of one plain type over Cyclone: convert (bounds checked), then write.
#include <memory>
#include <stdexcept>
#include <string>

#include "cyclone/cyclone_convert.hpp"
#include "cyclone/cyclone_participant.hpp"
#include "cyclone/cyclone_types.hpp"

namespace cosim::detail {

template <class Plain>
class CycloneWriter final : public RawWriter {
 public:
  using Wire = typename cyclone_wire::CycloneTypes<Plain>::Wire;

  CycloneWriter(std::shared_ptr<CycloneParticipant> participant, std::string topic,
                dds_entity_t writer)
      : participant_(std::move(participant)), topic_(std::move(topic)), writer_(writer) {}

  ~CycloneWriter() override { dds_delete(writer_); }

  void write(const void* plain) override {
    Wire wire{};
    cyclone_wire::Scratch scratch;
    cyclone_wire::to_wire(*static_cast<const Plain*>(plain), wire, scratch);
    const dds_return_t rc = dds_write(writer_, &wire);
    if (rc < 0) {
      throw std::runtime_error("Cyclone write on topic '" + topic_ +
                               "' failed: " + dds_strretcode(rc));
    }
  }

  int matched_readers() const override {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(writer_, &status) < 0) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  std::shared_ptr<CycloneParticipant> participant_;
  std::string topic_;
  dds_entity_t writer_;
};

}  // namespace cosim::detail

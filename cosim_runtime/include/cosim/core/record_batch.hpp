#pragma once
// The entries of a RecordBatch (protocol_types.hpp): the samples a participant's recorded
// output ports wrote since its last batch, in the order they were written, each as its port's
// name and the sample's XCDR1 bytes (xcdr1.hpp, the bytes DDS would have carried), all as hex
// text. Written by the participant (RecordBatchBuilder), read by the recorder
// (for_each_record_entry), which handles each entry exactly as the data sample it stands for.
//
// Layout of one entry before hex: u8 port-name length, the name, u32 little-endian sample
// length, the sample's bytes. Written by hand: no library frames a handful of byte strings in
// one text field more simply.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/core/xcdr1.hpp"

namespace cosim {

class RecordBatchBuilder {
 public:
  template <class T>
  void add(const std::string& port, const Stamped<T>& sample) {
    const std::vector<std::uint8_t> bytes = cdr::encode(sample);
    append(port, sample.header.step, bytes.data(), bytes.size());
  }
  bool empty() const { return entries_.empty(); }
  // The entries so far, as RecordBatch::entries; the builder is empty afterwards.
  std::string take();
  // The entries of samples of steps before `step` only, the others dropped (a participant
  // whose step `step` failed: what it wrote of that step never completes a recorded row, so
  // an aborted run's recording ends at the same step whatever the window or the timing).
  std::string take_before(StepIndex step);

 private:
  void append(const std::string& port, StepIndex step, const std::uint8_t* data, std::size_t size);
  std::string entries_;
  // Where each entry starts in entries_, and its sample's step (for take_before only).
  std::vector<std::pair<std::size_t, StepIndex>> starts_;
};

// Calls `f(port, bytes, size)` for each entry of `entries`, in order. Throws
// std::invalid_argument naming what is wrong (not hex, an entry cut short).
void for_each_record_entry(
    const std::string& entries,
    const std::function<void(const std::string& port, const std::uint8_t* data, std::size_t size)>&
        f);

}  // namespace cosim

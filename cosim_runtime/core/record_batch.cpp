#include "cosim/core/record_batch.hpp"

#include <stdexcept>
#include <vector>

#include "cosim/core/hex_text.hpp"

namespace cosim {

void RecordBatchBuilder::append(const std::string& port, StepIndex step, const std::uint8_t* data,
                                std::size_t size) {
  if (port.size() > 255)
    throw std::invalid_argument("record batch: port name '" + port + "' too long");
  starts_.emplace_back(entries_.size(), step);
  std::uint8_t head[1 + 255 + 4];
  std::size_t n = 0;
  head[n++] = static_cast<std::uint8_t>(port.size());
  for (char c : port) head[n++] = static_cast<std::uint8_t>(c);
  for (int i = 0; i < 4; ++i) head[n++] = static_cast<std::uint8_t>(size >> (8 * i));
  append_hex(entries_, head, n);
  append_hex(entries_, data, size);
}

std::string RecordBatchBuilder::take() {
  std::string out = std::move(entries_);
  entries_.clear();
  starts_.clear();
  return out;
}

std::string RecordBatchBuilder::take_before(StepIndex step) {
  std::string out;
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    if (starts_[i].second >= step) continue;
    const std::size_t end = i + 1 < starts_.size() ? starts_[i + 1].first : entries_.size();
    out.append(entries_, starts_[i].first, end - starts_[i].first);
  }
  entries_.clear();
  starts_.clear();
  return out;
}

void for_each_record_entry(
    const std::string& entries,
    const std::function<void(const std::string&, const std::uint8_t*, std::size_t)>& f) {
  const std::vector<std::uint8_t> bytes = bytes_of_hex(entries, "record batch");
  std::size_t at = 0;
  while (at < bytes.size()) {
    const std::size_t name_len = bytes[at++];
    if (at + name_len + 4 > bytes.size())
      throw std::invalid_argument("record batch: an entry is cut short");
    const std::string port(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                           bytes.begin() + static_cast<std::ptrdiff_t>(at + name_len));
    at += name_len;
    std::size_t size = 0;
    for (int i = 0; i < 4; ++i) size |= std::size_t{bytes[at + i]} << (8 * i);
    at += 4;
    if (at + size > bytes.size())
      throw std::invalid_argument("record batch: the sample of port '" + port + "' is cut short");
    f(port, bytes.data() + at, size);
    at += size;
  }
}

}  // namespace cosim

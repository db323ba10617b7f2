#pragma once
// Takes an MCAP file apart record by record, for the tests (spec "File Structure",
// "Records"): every length checked against the file, nothing trusted that was not checked.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim::mcap::test {

struct Record {
  std::uint8_t op = 0;
  std::uint64_t offset = 0;  // of the opcode, in the buffer it was read from
  std::string content;
  std::uint64_t length() const { return 1 + 8 + content.size(); }
};

class Cursor {
 public:
  Cursor(const std::string& bytes, std::uint64_t at = 0) : b_(bytes), at_(at) {}
  std::uint64_t at() const { return at_; }
  bool done() const { return at_ >= b_.size(); }
  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)[0]); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str() { return take(u32()); }
  std::string take(std::uint64_t n) {
    if (n > b_.size() - at_)
      throw std::runtime_error("read past the end at " + std::to_string(at_));
    std::string s = b_.substr(at_, n);
    at_ += n;
    return s;
  }
  Record record() {
    Record r;
    r.offset = at_;
    r.op = u8();
    r.content = take(u64());
    return r;
  }

 private:
  std::uint64_t le(int n) {
    const std::string s = take(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i)
      v = (v << 8) | static_cast<std::uint8_t>(s[static_cast<std::size_t>(i)]);
    return v;
  }
  const std::string& b_;
  std::uint64_t at_;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace cosim::mcap::test

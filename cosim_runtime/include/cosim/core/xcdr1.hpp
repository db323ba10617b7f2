#pragma once
// The bytes a data sample has on the wire: XCDR1 (plain CDR, little-endian) with the 4-byte
// encapsulation header, as both vendors send every @final struct of idl/ (see
// idl/sample_header.idl for why everything is @final). Written here rather than taken from a
// vendor so that a recording does not depend on the vendor that carried it;
// cdr_encoding_test checks these bytes against Fast DDS's and Cyclone DDS's own serializers
// for every data type. The reader (decode) takes those bytes back to the plain value: a
// participant's recorded samples travel to the recorder in these bytes (record_batch.hpp).
//
// Rules (OMG DDS-XTypes 1.3, 7.4.1 "Plain CDR" and 7.6.3.1.2 "Encapsulation"): the header is
// {0x00, 0x01} (CDR_LE) followed by two option bytes; each primitive is aligned to its size
// (at most 8) counted from the first byte after the header; a string is a uint32 length that
// counts its terminating NUL, its bytes and the NUL; a nested struct is its members in order.
// The option bytes hold the number of padding bytes that bring the payload to a multiple of 4
// (XTypes 7.6.3.1.2); every data type here ends with a double or a sequence of them, so that
// is 0 and no padding is added (an empty sequence ends on its 4-byte length: 0 as well).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "cosim/core/record_fields.hpp"
#include "cosim/types/sample_header.hpp"

namespace cosim::cdr {

class Xcdr1Writer {
 public:
  Xcdr1Writer() { buf_ = {0x00, 0x01, 0x00, 0x00}; }
  void put_i64(std::int64_t v) { put_aligned(static_cast<std::uint64_t>(v), 8); }
  void put_u16(std::uint16_t v) { put_aligned(v, 2); }
  void put_u32(std::uint32_t v) { put_aligned(v, 4); }
  void put_bool(bool v) { buf_.push_back(v ? 1 : 0); }
  void put_double(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    put_aligned(bits, 8);
  }
  void put_string(const std::string& s) {
    put_u32(static_cast<std::uint32_t>(s.size() + 1));
    buf_.insert(buf_.end(), s.begin(), s.end());
    buf_.push_back(0);
  }
  std::vector<std::uint8_t> take() {
    // The payload already ends on a 4-byte boundary for every data type (see above); were it
    // not, the options would say how many bytes were added.
    const std::size_t pad = (4 - (buf_.size() - 4) % 4) % 4;
    buf_.insert(buf_.end(), pad, 0);
    buf_[3] = static_cast<std::uint8_t>(pad);
    return std::move(buf_);
  }

 private:
  void put_aligned(std::uint64_t v, std::size_t size) {
    while ((buf_.size() - 4) % size != 0) buf_.push_back(0);
    for (std::size_t i = 0; i < size; ++i) buf_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> buf_;
};

// Reads what Xcdr1Writer wrote; throws std::invalid_argument on bytes that end too soon.
class Xcdr1Reader {
 public:
  Xcdr1Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
    if (size < 4 || data[0] != 0x00 || data[1] != 0x01)
      throw std::invalid_argument("XCDR1: no CDR_LE encapsulation header");
  }
  std::int64_t get_i64() { return static_cast<std::int64_t>(get_aligned(8)); }
  std::uint16_t get_u16() { return static_cast<std::uint16_t>(get_aligned(2)); }
  std::uint32_t get_u32() { return static_cast<std::uint32_t>(get_aligned(4)); }
  bool get_bool() {
    need(1);
    return data_[pos_++] != 0;
  }
  double get_double() {
    const std::uint64_t bits = get_aligned(8);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string get_string() {
    const std::uint32_t n = get_u32();  // counts the NUL
    if (n == 0) throw std::invalid_argument("XCDR1: string without its NUL");
    need(n);
    std::string out(reinterpret_cast<const char*>(data_ + pos_), n - 1);
    pos_ += n;
    return out;
  }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > size_) throw std::invalid_argument("XCDR1: sample ends too soon");
  }
  std::uint64_t get_aligned(std::size_t size) {
    while ((pos_ - 4) % size != 0) ++pos_;
    need(size);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) v |= std::uint64_t{data_[pos_ + i]} << (8 * i);
    pos_ += size;
    return v;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 4;
};

// cosim::wire::SampleHeader hdr, then the value's fields (the X-macro order, which the IDL
// follows: the vendors' conversions copy fields through the same lists).
inline void put_header(Xcdr1Writer& w, const SampleHeader& h) {
  w.put_i64(h.step);
  w.put_string(h.source);
  w.put_bool(h.shadow);
  w.put_i64(h.offset_ns);
  w.put_u16(h.part);
  w.put_u16(h.parts);
  w.put_i64(h.next_step);
  w.put_bool(h.promise_only);
}

template <class T>
std::vector<std::uint8_t> encode(const Stamped<T>& s) {
  Xcdr1Writer w;
  put_header(w, s.header);
  for (double v : RecordFields<T>::values(s.value)) w.put_double(v);
  return w.take();
}

// TendonPlan: its fixed fields, then `sequence<double, 1600> currents` (a uint32 length, then
// the doubles, each aligned to 8; XTypes 7.4.1.1.3). An empty sequence ends on its 4-byte
// length, which is 4-aligned too.
inline std::vector<std::uint8_t> encode(const Stamped<TendonPlan>& s) {
  Xcdr1Writer w;
  put_header(w, s.header);
  for (double v : RecordFields<TendonPlan>::values(s.value)) w.put_double(v);
  w.put_u32(static_cast<std::uint32_t>(s.value.currents.size()));
  for (double v : s.value.currents) w.put_double(v);
  return w.take();
}

inline SampleHeader get_header(Xcdr1Reader& r) {
  SampleHeader h;
  h.step = r.get_i64();
  h.source = r.get_string();
  h.shadow = r.get_bool();
  h.offset_ns = r.get_i64();
  h.part = r.get_u16();
  h.parts = r.get_u16();
  h.next_step = r.get_i64();
  h.promise_only = r.get_bool();
  return h;
}

// The inverse of encode(): the sample those bytes are.
template <class T>
Stamped<T> decode(const std::uint8_t* data, std::size_t size) {
  Xcdr1Reader r(data, size);
  Stamped<T> s;
  s.header = get_header(r);
  std::vector<double> fields(RecordFields<T>::count);
  for (double& v : fields) v = r.get_double();
  s.value = RecordFields<T>::from_values(fields);
  if constexpr (std::is_same_v<T, TendonPlan>) {
    s.value.currents.resize(r.get_u32());
    for (double& v : s.value.currents) v = r.get_double();
  }
  return s;
}

}  // namespace cosim::cdr

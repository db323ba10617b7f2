#include "mcap_writer.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <utility>

namespace cosim::mcap {

void put_u8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }

// Spec "Fixed-width types": multi-byte integers are little-endian.
template <class U>
static void put_le(std::string& out, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF));
}

void put_u16(std::string& out, std::uint16_t v) { put_le(out, v); }
void put_u32(std::string& out, std::uint32_t v) { put_le(out, v); }
void put_u64(std::string& out, std::uint64_t v) { put_le(out, v); }

// Spec "String": a uint32 byte length, then the UTF-8 bytes (no terminator).
void put_string(std::string& out, const std::string& s) {
  if (s.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("MCAP string longer than 4 GiB");
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t crc) {
  const auto* p = static_cast<const Bytef*>(data);
  uLong c = crc;
  while (size > 0) {  // zlib takes uInt lengths
    const uInt n = size > (1u << 30) ? (1u << 30) : static_cast<uInt>(size);
    c = ::crc32(c, p, n);
    p += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(c);
}

namespace {

// Spec "Map<key_type, value_type>": a uint32 byte length of the entries, then the entries.
void put_map(std::string& out, const KeyValues& m) {
  std::string entries;
  for (const auto& [k, v] : m) {
    put_string(entries, k);
    put_string(entries, v);
  }
  put_u32(out, static_cast<std::uint32_t>(entries.size()));
  out += entries;
}

void put_u16_u64_map(std::string& out, const std::map<std::uint16_t, std::uint64_t>& m) {
  put_u32(out, static_cast<std::uint32_t>(m.size() * (2 + 8)));
  for (const auto& [k, v] : m) {
    put_u16(out, k);
    put_u64(out, v);
  }
}

// Spec "Records": <opcode uint8><content length uint64><content>.
void put_record(std::string& out, Op op, const std::string& content) {
  put_u8(out, static_cast<std::uint8_t>(op));
  put_u64(out, content.size());
  out += content;
}

constexpr std::uint64_t kRecordPrefix = 1 + 8;

}  // namespace

Writer::Writer(const std::string& path, WriterOptions options)
    : path_(path), options_(std::move(options)) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW,
               0644);  // never through a link
  if (fd_ < 0) throw McapWriteError("cannot write " + path + ": " + std::strerror(errno));
  pending_.assign(reinterpret_cast<const char*>(kMagic), sizeof(kMagic));
  data_crc_ = crc32_of(kMagic, sizeof(kMagic));
  // Header (op=0x01): profile, library.
  std::string h;
  put_string(h, options_.profile);
  put_string(h, options_.library);
  emit(Op::header, h);
  write_pending();
}

Writer::~Writer() {
  try {
    finish();
  } catch (const std::exception&) {
    // finish() called by the owner reports errors; a destructor cannot.
  }
  if (fd_ >= 0) ::close(fd_);
}

void Writer::check_usable() const {
  if (!error_.empty()) throw McapWriteError(error_);
  if (finished_) throw std::logic_error(path_ + ": MCAP file already finished");
}

void Writer::emit(Op op, const std::string& content) {
  const std::size_t at = pending_.size();
  put_record(pending_, op, content);
  if (in_data_section_) data_crc_ = crc32_of(pending_.data() + at, pending_.size() - at, data_crc_);
}

void Writer::fail(const std::string& what) {
  error_ = "cannot write " + path_ + ": " + what;
  throw McapWriteError(error_);
}

void Writer::write_pending() {
  std::size_t written = 0;
  while (written < pending_.size()) {
    const ssize_t n = ::pwrite(fd_, pending_.data() + written, pending_.size() - written,
                               static_cast<off_t>(committed_ + written));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
      // Cut a torn chunk off: the file ends where the last complete write ended.
      if (::ftruncate(fd_, static_cast<off_t>(committed_)) != 0)
        fail(why + "; cutting back to the last complete chunk failed too: " + std::strerror(errno));
      fail(why + " (the file keeps its records up to byte " + std::to_string(committed_) + ")");
    }
    written += static_cast<std::size_t>(n);
  }
  committed_ += pending_.size();
  pending_.clear();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 const std::string& data) {
  check_usable();
  if (next_schema_id_ == std::numeric_limits<std::uint16_t>::max())
    throw std::length_error(path_ + ": more than 65534 MCAP schemas");
  const std::uint16_t id = next_schema_id_++;
  // Schema (op=0x03): id, name, encoding, data (uint32 length-prefixed bytes).
  std::string s;
  put_u16(s, id);
  put_string(s, name);
  put_string(s, encoding);
  put_string(s, data);
  emit(Op::schema, s);
  schema_records_.push_back(std::move(s));
  return id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding, const KeyValues& metadata) {
  check_usable();
  if (channel_records_.size() > std::numeric_limits<std::uint16_t>::max())
    throw std::length_error(path_ + ": more than 65536 MCAP channels");
  const std::uint16_t id = next_channel_id_++;
  // Channel (op=0x04): id, schema_id, topic, message_encoding, metadata.
  std::string c;
  put_u16(c, id);
  put_u16(c, schema_id);
  put_string(c, topic);
  put_string(c, message_encoding);
  put_map(c, metadata);
  emit(Op::channel, c);
  channel_records_.push_back(std::move(c));
  channel_counts_[id];  // listed in the statistics even with no message
  return id;
}

void Writer::add_attachment(const std::string& name, const std::string& media_type,
                            std::uint64_t log_time, std::uint64_t create_time,
                            const std::string& data) {
  check_usable();
  close_chunk();  // "Attachment records must not appear within a chunk."
  // Attachment (op=0x09): log_time, create_time, name, media_type, data (uint64
  // length-prefixed), crc: CRC32 of the preceding fields of the record.
  std::string a;
  put_u64(a, log_time);
  put_u64(a, create_time);
  put_string(a, name);
  put_string(a, media_type);
  put_u64(a, data.size());
  a += data;
  put_u32(a, crc32_of(a.data(), a.size()));
  AttachmentIndexEntry e;
  e.offset = position();
  e.length = kRecordPrefix + a.size();
  e.log_time = log_time;
  e.create_time = create_time;
  e.data_size = data.size();
  e.name = name;
  e.media_type = media_type;
  emit(Op::attachment, a);
  attachments_.push_back(std::move(e));
}

void Writer::add_metadata(const std::string& name, const KeyValues& metadata) {
  check_usable();
  close_chunk();  // a chunk holds only Schema, Channel and Message records
  // Metadata (op=0x0C): name, metadata.
  std::string m;
  put_string(m, name);
  put_map(m, metadata);
  MetadataIndexEntry e;
  e.offset = position();
  e.length = kRecordPrefix + m.size();
  e.name = name;
  emit(Op::metadata, m);
  metadata_.push_back(std::move(e));
}

void Writer::write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                           std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  check_usable();
  if (channel_id >= next_channel_id_)
    throw std::logic_error(path_ + ": message on unknown channel " + std::to_string(channel_id));
  // Message (op=0x05): channel_id, sequence, log_time, publish_time, data (the rest).
  const std::uint64_t offset = chunk_.size();  // Message Index offsets: into the records
  put_u8(chunk_, static_cast<std::uint8_t>(Op::message));
  put_u64(chunk_, 2 + 4 + 8 + 8 + size);
  put_u16(chunk_, channel_id);
  put_u32(chunk_, sequence);
  put_u64(chunk_, log_time);
  put_u64(chunk_, publish_time);
  chunk_.append(reinterpret_cast<const char*>(data), size);
  chunk_index_[channel_id].emplace_back(log_time, offset);
  if (!chunk_has_message_ || log_time < chunk_start_) chunk_start_ = log_time;
  if (!chunk_has_message_ || log_time > chunk_end_) chunk_end_ = log_time;
  if (message_count_ == 0 || log_time < start_time_) start_time_ = log_time;
  if (message_count_ == 0 || log_time > end_time_) end_time_ = log_time;
  chunk_has_message_ = true;
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_size) {
    close_chunk();
    write_pending();
  }
}

void Writer::close_chunk() {
  if (chunk_.empty()) return;
  std::string compressed;
  const char* records = chunk_.data();
  std::size_t records_size = chunk_.size();
  const char* compression = "";
  if (options_.compression == Compression::zstd) {
    compressed.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(),
                                        chunk_.size(), options_.zstd_level);
    if (ZSTD_isError(n))
      throw std::runtime_error(path_ + ": zstd: " + std::string(ZSTD_getErrorName(n)));
    compressed.resize(n);
    records = compressed.data();
    records_size = n;
    compression = "zstd";
  }
  // Chunk (op=0x06): message_start_time, message_end_time, uncompressed_size,
  // uncompressed_crc (CRC32 of the uncompressed records), compression, records (uint64
  // length-prefixed, compressed).
  std::string c;
  put_u64(c, chunk_has_message_ ? chunk_start_ : 0);
  put_u64(c, chunk_has_message_ ? chunk_end_ : 0);
  put_u64(c, chunk_.size());
  put_u32(c, crc32_of(chunk_.data(), chunk_.size()));
  put_string(c, compression);
  put_u64(c, records_size);
  c.append(records, records_size);

  ChunkIndexEntry e;
  e.start_time = chunk_has_message_ ? chunk_start_ : 0;
  e.end_time = chunk_has_message_ ? chunk_end_ : 0;
  e.offset = position();
  e.length = kRecordPrefix + c.size();
  e.compressed_size = records_size;
  e.uncompressed_size = chunk_.size();
  emit(Op::chunk, c);
  // Message Index (op=0x07) records right after the chunk, one per channel in it:
  // channel_id, records: Array<Tuple<Timestamp, uint64>> (uint32 byte length first).
  const std::uint64_t index_start = position();
  for (const auto& [channel, entries] : chunk_index_) {
    std::string m;
    put_u16(m, channel);
    put_u32(m, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      put_u64(m, t);
      put_u64(m, off);
    }
    e.message_index_offsets[channel] = position();
    emit(Op::message_index, m);
  }
  e.message_index_length = position() - index_start;
  chunks_.push_back(std::move(e));
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_message_ = false;
}

void Writer::flush() {
  if (!error_.empty()) throw McapWriteError(error_);
  write_pending();
}

void Writer::finish() {
  if (finished_) return;
  if (!error_.empty()) throw McapWriteError(error_);
  close_chunk();
  // Data End (op=0x0F): data_section_crc, the CRC32 of every byte before this record.
  std::string d;
  put_u32(d, data_crc_);
  emit(Op::data_end, d);
  in_data_section_ = false;

  // Summary section, grouped by opcode (spec "Summary Section"); Channel records come before
  // Statistics, as a Statistics record with channel_message_counts requires.
  const std::uint64_t summary_start = position();
  struct Group {
    Op op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Op op, const std::vector<std::string>& contents) {
    if (contents.empty()) return;
    const std::uint64_t start = position();
    for (const auto& c : contents) emit(op, c);
    groups.push_back({op, start, position() - start});
  };
  group(Op::schema, schema_records_);
  group(Op::channel, channel_records_);
  {
    // Statistics (op=0x0B): message_count, schema_count, channel_count, attachment_count,
    // metadata_count, chunk_count, message_start_time, message_end_time,
    // channel_message_counts.
    std::string s;
    put_u64(s, message_count_);
    put_u16(s, static_cast<std::uint16_t>(schema_records_.size()));
    put_u32(s, static_cast<std::uint32_t>(channel_records_.size()));
    put_u32(s, static_cast<std::uint32_t>(attachments_.size()));
    put_u32(s, static_cast<std::uint32_t>(metadata_.size()));
    put_u32(s, static_cast<std::uint32_t>(chunks_.size()));
    put_u64(s, message_count_ ? start_time_ : 0);
    put_u64(s, message_count_ ? end_time_ : 0);
    put_u16_u64_map(s, channel_counts_);
    group(Op::statistics, {s});
  }
  {
    // Chunk Index (op=0x08): message_start_time, message_end_time, chunk_start_offset,
    // chunk_length, message_index_offsets, message_index_length, compression,
    // compressed_size, uncompressed_size.
    std::vector<std::string> v;
    for (const auto& e : chunks_) {
      std::string c;
      put_u64(c, e.start_time);
      put_u64(c, e.end_time);
      put_u64(c, e.offset);
      put_u64(c, e.length);
      put_u16_u64_map(c, e.message_index_offsets);
      put_u64(c, e.message_index_length);
      put_string(c, options_.compression == Compression::zstd ? "zstd" : "");
      put_u64(c, e.compressed_size);
      put_u64(c, e.uncompressed_size);
      v.push_back(std::move(c));
    }
    group(Op::chunk_index, v);
  }
  {
    // Attachment Index (op=0x0A): offset, length, log_time, create_time, data_size, name,
    // media_type.
    std::vector<std::string> v;
    for (const auto& e : attachments_) {
      std::string a;
      put_u64(a, e.offset);
      put_u64(a, e.length);
      put_u64(a, e.log_time);
      put_u64(a, e.create_time);
      put_u64(a, e.data_size);
      put_string(a, e.name);
      put_string(a, e.media_type);
      v.push_back(std::move(a));
    }
    group(Op::attachment_index, v);
  }
  {
    // Metadata Index (op=0x0D): offset, length, name.
    std::vector<std::string> v;
    for (const auto& e : metadata_) {
      std::string m;
      put_u64(m, e.offset);
      put_u64(m, e.length);
      put_string(m, e.name);
      v.push_back(std::move(m));
    }
    group(Op::metadata_index, v);
  }
  // Summary Offset (op=0x0E) per group: group_opcode, group_start, group_length.
  const std::uint64_t summary_offset_start = position();
  for (const auto& g : groups) {
    std::string o;
    put_u8(o, static_cast<std::uint8_t>(g.op));
    put_u64(o, g.start);
    put_u64(o, g.length);
    emit(Op::summary_offset, o);
  }
  // Footer (op=0x02): summary_start, summary_offset_start, summary_crc: the CRC32 of every
  // byte from the summary's start through the footer's summary_offset_start field.
  const std::size_t summary_at = pending_.size() - (position() - summary_start);
  std::string f;
  put_u64(f, summary_start);
  put_u64(f, summary_offset_start);
  std::string footer_prefix;
  put_u8(footer_prefix, static_cast<std::uint8_t>(Op::footer));
  put_u64(footer_prefix, 8 + 8 + 4);
  footer_prefix += f;
  std::uint32_t crc = crc32_of(pending_.data() + summary_at, pending_.size() - summary_at);
  crc = crc32_of(footer_prefix.data(), footer_prefix.size(), crc);
  put_u32(f, crc);
  emit(Op::footer, f);
  pending_.append(reinterpret_cast<const char*>(kMagic), sizeof(kMagic));
  write_pending();
  if (::fsync(fd_) != 0) fail(std::strerror(errno));
  finished_ = true;
}

}  // namespace cosim::mcap

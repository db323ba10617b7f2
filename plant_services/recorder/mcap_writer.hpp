#pragma once
// A writer of MCAP files (https://mcap.dev/spec, format version 0 as of the spec's
// "File Structure" section), written here because Debian packages no C++ MCAP library
// (`apt-cache search mcap` finds none): records, opcodes, lengths and CRC32s follow the
// specification's "Records" and "Serialization" sections field by field; the CRC is zlib's
// crc32 (the spec's CRC32 is the same ISO-HDLC polynomial), chunk compression is zstd
// (libzstd-dev), one of the two formats the spec's registry names.
//
// Layout of a finished file (the spec's "Multiple Messages with Chunk Indices" diagram):
//
//   Magic Header [Schema ...] [Channel ...] [Attachment ...] [Metadata ...]
//   (Chunk [Message Index ...])... [Metadata ...] DataEnd
//   Schema... Channel... Statistics ChunkIndex... AttachmentIndex... MetadataIndex...
//   SummaryOffset... Footer Magic
//
// Schemas, channels, attachments and metadata given before the first message go straight
// into the data section and are on disk at once; messages go into chunks. The data section is
// written to disk a whole chunk (with its message indexes) at a time, so a writer killed
// mid-run leaves a file that ends after its last complete chunk: readable by a streaming
// reader or `mcap recover`, without the summary. finish() writes the summary and the footer.
//
// Everything the file holds comes from the calls made: no clock, no host, no random value, so
// the same calls give the same bytes.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim::mcap {

// A write to the file failed: what() names the file and the error. The file is cut back to
// the end of its last complete chunk (or its opening records) before this is thrown, and every
// later call throws the same error.
class McapWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Compression { none, zstd };

struct WriterOptions {
  std::string profile;                // Header.profile: "" (no well-known profile fits)
  std::string library = "cosim-dds";  // Header.library
  Compression compression = Compression::zstd;
  std::size_t chunk_size = 64 * 1024;  // a chunk is closed once its records reach this size
  int zstd_level = 3;                  // libzstd's default level
};

// Record opcodes (spec "Records").
enum class Op : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// The 8 magic bytes that open and close every file (spec "Magic").
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

using KeyValues = std::map<std::string, std::string>;  // sorted: deterministic bytes

class Writer {
 public:
  // Creates (truncates) `path` and writes the magic and the Header. Throws McapWriteError.
  Writer(const std::string& path, WriterOptions options = {});
  // Finishes the file if finish() was not called (errors are dropped: finish() reports them).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids start at 1 (a schema id of 0 means "no schema"); channel ids start at 0.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding, const KeyValues& metadata = {});
  void add_attachment(const std::string& name, const std::string& media_type,
                      std::uint64_t log_time, std::uint64_t create_time, const std::string& data);
  void add_metadata(const std::string& name, const KeyValues& metadata);
  // Appends a Message record to the open chunk, closing the chunk once it is full.
  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                     std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  // Closes the open chunk (if it holds any record) and writes it, with its message indexes.
  void close_chunk();
  // Puts the records given so far, except the open chunk, on disk.
  void flush();
  // Closes the chunk, writes DataEnd, the summary, the summary offsets, the footer and the
  // closing magic, then fsyncs. Idempotent; throws McapWriteError.
  void finish();
  bool finished() const { return finished_; }
  const std::string& path() const { return path_; }
  std::uint64_t message_count() const { return message_count_; }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_time = 0, end_time = 0, offset = 0, length = 0;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length = 0, compressed_size = 0, uncompressed_size = 0;
  };
  struct AttachmentIndexEntry {
    std::uint64_t offset = 0, length = 0, log_time = 0, create_time = 0, data_size = 0;
    std::string name, media_type;
  };
  struct MetadataIndexEntry {
    std::uint64_t offset = 0, length = 0;
    std::string name;
  };

  std::uint64_t position() const { return committed_ + pending_.size(); }
  // Appends a whole record to the pending bytes (and to the data section's CRC while open).
  void emit(Op op, const std::string& content);
  void write_pending();  // pending bytes to disk (pwrite), or throw with the file cut back
  [[noreturn]] void fail(const std::string& what);
  void check_usable() const;

  std::string path_;
  WriterOptions options_;
  int fd_ = -1;
  std::string pending_;          // records not yet on disk
  std::uint64_t committed_ = 0;  // bytes on disk, ending at a record boundary
  std::string error_;
  bool finished_ = false;
  bool in_data_section_ = true;
  std::uint32_t data_crc_ = 0;  // running CRC32 of the data section (spec "Data End")

  std::vector<std::string> schema_records_;  // contents, for the summary copies
  std::vector<std::string> channel_records_;
  std::uint16_t next_schema_id_ = 1;
  std::uint16_t next_channel_id_ = 0;

  // The open chunk: its uncompressed records and, per channel, (log_time, offset) pairs.
  std::string chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  bool chunk_has_message_ = false;

  std::vector<ChunkIndexEntry> chunks_;
  std::vector<AttachmentIndexEntry> attachments_;
  std::vector<MetadataIndexEntry> metadata_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0;
  std::uint64_t start_time_ = 0, end_time_ = 0;
};

// Little-endian field serializers of the spec's "Serialization" section, shared with the
// tests that take files apart.
void put_u8(std::string& out, std::uint8_t v);
void put_u16(std::string& out, std::uint16_t v);
void put_u32(std::string& out, std::uint32_t v);
void put_u64(std::string& out, std::uint64_t v);
void put_string(std::string& out, const std::string& s);  // uint32 length + bytes
std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace cosim::mcap

// The MCAP writer alone: record layout byte for byte, lengths, offsets, CRCs, the index and
// the summary, what a killed writer leaves, and a write the disk cuts short. The files are
// taken apart here by the spec (mcap_file.hpp); the recording test reads them with the
// reference TypeScript reader too.
#include "mcap_writer.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zstd.h>

#include <csignal>
#include <filesystem>
#include <map>

#include "mcap_file.hpp"

namespace cosim::mcap {
namespace {

using test::Cursor;
using test::Record;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("mcap_writer_" + std::to_string(::getpid()) + "_" + name + ".mcap"))
      .string();
}

// Removes the file when the test ends, passed or failed.
struct TempFile {
  explicit TempFile(const std::string& name) : path(temp_path(name)) {}
  ~TempFile() { std::filesystem::remove(path); }
  std::string path;
};

std::string le(std::uint64_t v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  return s;
}
std::string str(const std::string& s) { return le(s.size(), 4) + s; }
const std::string kMagicBytes(reinterpret_cast<const char*>(kMagic), sizeof(kMagic));

// Everything a finished file says about itself, each part checked against the others.
struct Parsed {
  std::vector<Record> data;  // data section records, DataEnd last
  std::vector<Record> summary;
  std::vector<Record> summary_offsets;
  std::uint64_t summary_start = 0, summary_offset_start = 0;
};

Parsed parse_finished(const std::string& bytes) {
  Parsed p;
  EXPECT_EQ(bytes.substr(0, 8), kMagicBytes);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), kMagicBytes);
  // Footer: the 29 bytes (opcode, length 20, three fields) before the closing magic.
  Cursor f(bytes, bytes.size() - 8 - 29);
  const Record footer = f.record();
  EXPECT_EQ(footer.op, static_cast<std::uint8_t>(Op::footer));
  Cursor fc(footer.content);
  p.summary_start = fc.u64();
  p.summary_offset_start = fc.u64();
  const std::uint32_t summary_crc = fc.u32();
  EXPECT_EQ(summary_crc,
            crc32_of(bytes.data() + p.summary_start, footer.offset + 1 + 8 + 16 - p.summary_start))
      << "summary_crc covers the summary through the footer's summary_offset_start";

  Cursor c(bytes, 8);
  const Record header = c.record();
  EXPECT_EQ(header.op, static_cast<std::uint8_t>(Op::header));
  for (;;) {
    Record r = c.record();
    p.data.push_back(r);
    if (r.op == static_cast<std::uint8_t>(Op::data_end)) break;
  }
  const Record& end = p.data.back();
  EXPECT_EQ(Cursor(end.content).u32(), crc32_of(bytes.data(), end.offset))
      << "data_section_crc covers every byte before DataEnd";
  EXPECT_EQ(c.at(), p.summary_start);
  while (c.at() < p.summary_offset_start) p.summary.push_back(c.record());
  while (c.at() < footer.offset) p.summary_offsets.push_back(c.record());
  EXPECT_EQ(c.at(), footer.offset);
  return p;
}

TEST(McapWriter, AnEmptyFileIsHeaderDataEndStatisticsAndFooterByteForByte) {
  TempFile f("empty");
  {
    WriterOptions o;
    o.profile = "p";
    o.library = "lib";
    Writer w(f.path, o);
    w.finish();
    EXPECT_TRUE(w.finished());
  }
  const std::string b = test::slurp(f.path);
  std::string expect = kMagicBytes;
  expect += '\x01' + le(4 + 1 + 4 + 3, 8) + str("p") + str("lib");  // Header
  const std::uint32_t data_crc = crc32_of(expect.data(), expect.size());
  expect += '\x0f' + le(4, 8) + le(data_crc, 4);  // DataEnd
  const std::uint64_t summary_start = expect.size();
  // Statistics: counts 0, times 0, an empty channel_message_counts map.
  const std::string stats = le(0, 8) + le(0, 2) + le(0, 4) + le(0, 4) + le(0, 4) + le(0, 4) +
                            le(0, 8) + le(0, 8) + le(0, 4);
  expect += '\x0b' + le(stats.size(), 8) + stats;
  const std::uint64_t summary_offset_start = expect.size();
  expect += '\x0e' + le(17, 8) + '\x0b' + le(summary_start, 8) + le(9 + stats.size(), 8);
  expect += '\x02' + le(20, 8) + le(summary_start, 8) + le(summary_offset_start, 8);
  const std::uint32_t summary_crc =
      crc32_of(expect.data() + summary_start, expect.size() - summary_start);
  expect += le(summary_crc, 4) + kMagicBytes;
  EXPECT_EQ(b, expect);
  EXPECT_EQ(stats.size(), 46u);  // the spec's Statistics fields: 8+2+4+4+4+4+8+8+4
}

TEST(McapWriter, SchemaChannelAndMessageRecordsHaveTheSpecsFieldsInOrder) {
  TempFile f("layout");
  WriterOptions o;
  o.compression = Compression::none;
  {
    Writer w(f.path, o);
    EXPECT_EQ(w.add_schema("m::T", "omgidl", "struct T { double x; };"), 1);
    EXPECT_EQ(w.add_channel(1, "a.b", "cdr", {{"k2", "v2"}, {"k1", "v1"}}), 0);
    const std::uint8_t data[3] = {7, 8, 9};
    w.write_message(0, 42, 5'000'000, 5'000'001, data, sizeof data);
    w.finish();
  }
  const std::string b = test::slurp(f.path);
  const Parsed p = parse_finished(b);
  ASSERT_EQ(p.data.size(), 5u);  // Schema, Channel, Chunk, MessageIndex, DataEnd
  EXPECT_EQ(p.data[0].op, 0x03);
  EXPECT_EQ(p.data[0].content,
            le(1, 2) + str("m::T") + str("omgidl") + str("struct T { double x; };"));
  EXPECT_EQ(p.data[1].op, 0x04);
  // Map<string, string>: byte length, then key/value strings (sorted by key here).
  const std::string map = str("k1") + str("v1") + str("k2") + str("v2");
  EXPECT_EQ(p.data[1].content,
            le(0, 2) + le(1, 2) + str("a.b") + str("cdr") + le(map.size(), 4) + map);
  // The chunk, uncompressed: one Message record.
  const std::string msg = '\x05' + le(2 + 4 + 8 + 8 + 3, 8) + le(0, 2) + le(42, 4) +
                          le(5'000'000, 8) + le(5'000'001, 8) + "\x07\x08\x09";
  EXPECT_EQ(p.data[2].op, 0x06);
  EXPECT_EQ(p.data[2].content, le(5'000'000, 8) + le(5'000'000, 8) + le(msg.size(), 8) +
                                   le(crc32_of(msg.data(), msg.size()), 4) + str("") +
                                   le(msg.size(), 8) + msg);
  EXPECT_EQ(p.data[3].op, 0x07);
  EXPECT_EQ(p.data[3].content, le(0, 2) + le(16, 4) + le(5'000'000, 8) + le(0, 8));
  // Summary: Schema, Channel copies, Statistics, ChunkIndex; one offset record per group.
  ASSERT_EQ(p.summary.size(), 4u);
  EXPECT_EQ(p.summary[0].content, p.data[0].content);
  EXPECT_EQ(p.summary[1].content, p.data[1].content);
  EXPECT_EQ(p.summary[2].op, 0x0B);
  EXPECT_EQ(p.summary[2].content, le(1, 8) + le(1, 2) + le(1, 4) + le(0, 4) + le(0, 4) + le(1, 4) +
                                      le(5'000'000, 8) + le(5'000'000, 8) + le(10, 4) + le(0, 2) +
                                      le(1, 8));
  EXPECT_EQ(p.summary[3].op, 0x08);
  EXPECT_EQ(p.summary[3].content, le(5'000'000, 8) + le(5'000'000, 8) + le(p.data[2].offset, 8) +
                                      le(p.data[2].length(), 8) + le(10, 4) + le(0, 2) +
                                      le(p.data[3].offset, 8) + le(p.data[3].length(), 8) +
                                      str("") + le(msg.size(), 8) + le(msg.size(), 8));
  ASSERT_EQ(p.summary_offsets.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    Cursor c(p.summary_offsets[i].content);
    EXPECT_EQ(c.u8(), p.summary[i].op);
    EXPECT_EQ(c.u64(), p.summary[i].offset);
    EXPECT_EQ(c.u64(), p.summary[i].length());
  }
}

// Many messages on three channels in small zstd chunks, an attachment and metadata: every
// index entry points at what it says, every CRC and count is right.
TEST(McapWriter, ChunksMessageIndexesAndTheSummaryAgreeWithTheData) {
  TempFile f("index");
  WriterOptions o;
  o.chunk_size = 1000;
  constexpr int kSteps = 200;
  {
    Writer w(f.path, o);
    const auto s = w.add_schema("S", "omgidl", "struct S { double x; };");
    for (int c = 0; c < 3; ++c) w.add_channel(s, "ch" + std::to_string(c), "cdr");
    w.add_attachment("scenario.yaml", "application/yaml", 0, 0, "name: x\n");
    w.add_metadata("m", {{"a", "1"}});
    for (int k = 0; k < kSteps; ++k)
      for (std::uint16_t c = 0; c < 3; ++c) {
        if (c == 2 && k % 2) continue;  // channel 2 every other step
        std::vector<std::uint8_t> data(20 + c, static_cast<std::uint8_t>(k));
        w.write_message(c, static_cast<std::uint32_t>(k), static_cast<std::uint64_t>(k) * 5000,
                        static_cast<std::uint64_t>(k) * 5000, data.data(), data.size());
      }
    w.add_metadata("end", {});
    w.finish();
  }
  const std::string b = test::slurp(f.path);
  const Parsed p = parse_finished(b);

  std::map<std::uint16_t, std::uint64_t> counts;
  std::vector<Record> chunks;
  std::uint64_t messages = 0;
  for (std::size_t i = 0; i < p.data.size(); ++i) {
    const Record& r = p.data[i];
    if (r.op == 0x05) ADD_FAILURE() << "a message outside a chunk";
    if (r.op == 0x09) {  // Attachment: crc of the fields before it
      EXPECT_EQ(Cursor(r.content, r.content.size() - 4).u32(),
                crc32_of(r.content.data(), r.content.size() - 4));
    }
    if (r.op != 0x06) continue;
    chunks.push_back(r);
    Cursor c(r.content);
    const std::uint64_t t0 = c.u64(), t1 = c.u64(), usize = c.u64();
    const std::uint32_t ucrc = c.u32();
    EXPECT_EQ(c.str(), "zstd");
    const std::string compressed = c.take(c.u64());
    EXPECT_TRUE(c.done());
    std::string records(usize, '\0');
    ASSERT_EQ(ZSTD_decompress(records.data(), usize, compressed.data(), compressed.size()), usize);
    EXPECT_EQ(crc32_of(records.data(), records.size()), ucrc);
    // The message indexes right after the chunk: one per channel, each entry a Message.
    std::map<std::uint16_t, std::size_t> in_chunk;
    Cursor rc(records);
    std::uint64_t lo = UINT64_MAX, hi = 0;
    while (!rc.done()) {
      const Record m = rc.record();
      ASSERT_EQ(m.op, 0x05);
      Cursor mc(m.content);
      const std::uint16_t ch = mc.u16();
      mc.u32();
      const std::uint64_t t = mc.u64();
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      ++in_chunk[ch];
      ++counts[ch];
      ++messages;
    }
    EXPECT_EQ(t0, lo);
    EXPECT_EQ(t1, hi);
    std::size_t j = i + 1;
    for (; j < p.data.size() && p.data[j].op == 0x07; ++j) {
      Cursor mi(p.data[j].content);
      const std::uint16_t ch = mi.u16();
      const std::uint32_t bytes = mi.u32();
      EXPECT_EQ(bytes % 16, 0u);
      EXPECT_EQ(bytes / 16, in_chunk[ch]) << "channel " << ch;
      for (std::uint32_t e = 0; e < bytes / 16; ++e) {
        const std::uint64_t t = mi.u64(), off = mi.u64();
        Cursor at(records, off);
        const Record m = at.record();
        ASSERT_EQ(m.op, 0x05);
        Cursor mc(m.content);
        EXPECT_EQ(mc.u16(), ch);
        mc.u32();
        EXPECT_EQ(mc.u64(), t);
      }
      in_chunk.erase(ch);
    }
    EXPECT_TRUE(in_chunk.empty()) << "a channel of the chunk has no message index";
  }
  EXPECT_GT(chunks.size(), 5u);
  EXPECT_EQ(messages, 3u * kSteps - kSteps / 2);

  // The summary: schema, channels, statistics, chunk indexes, attachment and metadata index.
  std::map<std::uint8_t, std::vector<Record>> by_op;
  for (const auto& r : p.summary) by_op[r.op].push_back(r);
  EXPECT_EQ(by_op[0x03].size(), 1u);
  EXPECT_EQ(by_op[0x04].size(), 3u);
  ASSERT_EQ(by_op[0x0B].size(), 1u);
  {
    Cursor s(by_op[0x0B][0].content);
    EXPECT_EQ(s.u64(), messages);
    EXPECT_EQ(s.u16(), 1);
    EXPECT_EQ(s.u32(), 3u);
    EXPECT_EQ(s.u32(), 1u);             // attachments
    EXPECT_EQ(s.u32(), 2u);             // metadata
    EXPECT_EQ(s.u32(), chunks.size());  // chunks
    EXPECT_EQ(s.u64(), 0u);
    EXPECT_EQ(s.u64(), (kSteps - 1) * 5000u);
    EXPECT_EQ(s.u32(), 3u * 10);
    for (int i = 0; i < 3; ++i) {
      const std::uint16_t ch = s.u16();
      EXPECT_EQ(s.u64(), counts[ch]);
    }
  }
  ASSERT_EQ(by_op[0x08].size(), chunks.size());
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    Cursor ci(by_op[0x08][i].content);
    Cursor ch(chunks[i].content);
    EXPECT_EQ(ci.u64(), ch.u64());
    EXPECT_EQ(ci.u64(), ch.u64());
    EXPECT_EQ(ci.u64(), chunks[i].offset);
    EXPECT_EQ(ci.u64(), chunks[i].length());
    const std::uint32_t map_bytes = ci.u32();
    std::uint64_t index_end = 0;
    for (std::uint32_t e = 0; e < map_bytes / 10; ++e) {
      const std::uint16_t channel = ci.u16();
      const std::uint64_t off = ci.u64();
      Cursor at(b, off);
      const Record mi = at.record();
      EXPECT_EQ(mi.op, 0x07);
      EXPECT_EQ(Cursor(mi.content).u16(), channel);
      index_end = std::max(index_end, at.at());
    }
    const std::uint64_t index_length = ci.u64();
    EXPECT_EQ(chunks[i].offset + chunks[i].length() + index_length, index_end);
    EXPECT_EQ(ci.str(), "zstd");
    const std::uint64_t usize = ch.u64();
    ch.u32();
    ch.str();
    EXPECT_EQ(ci.u64(), ch.u64());  // compressed_size = the records field's length
    EXPECT_EQ(ci.u64(), usize);
  }
  ASSERT_EQ(by_op[0x0A].size(), 1u);
  {
    Cursor ai(by_op[0x0A][0].content);
    Cursor at(b, ai.u64());
    const Record a = at.record();
    EXPECT_EQ(a.op, 0x09);
    EXPECT_EQ(ai.u64(), a.length());
    ai.u64();
    ai.u64();
    EXPECT_EQ(ai.u64(), 8u);
    EXPECT_EQ(ai.str(), "scenario.yaml");
    EXPECT_EQ(ai.str(), "application/yaml");
  }
  ASSERT_EQ(by_op[0x0D].size(), 2u);
  for (const auto& r : by_op[0x0D]) {
    Cursor mi(r.content);
    Cursor at(b, mi.u64());
    const Record m = at.record();
    EXPECT_EQ(m.op, 0x0C);
    EXPECT_EQ(mi.u64(), m.length());
    EXPECT_EQ(mi.str(), Cursor(m.content).str());
  }
  // One Summary Offset per group, in the summary's order, covering it exactly.
  ASSERT_EQ(p.summary_offsets.size(), by_op.size());
  std::uint64_t next = p.summary_start;
  for (const auto& r : p.summary_offsets) {
    Cursor so(r.content);
    const std::uint8_t op = so.u8();
    EXPECT_EQ(so.u64(), next);
    const std::uint64_t len = so.u64();
    std::uint64_t group = 0;
    for (const auto& g : by_op[op]) group += g.length();
    EXPECT_EQ(len, group) << "group 0x" << std::hex << int(op);
    next += len;
  }
  EXPECT_EQ(next, p.summary_offset_start);
}

TEST(McapWriter, TheSameCallsGiveTheSameBytes) {
  TempFile a("same_a"), b("same_b");
  for (const auto* f : {&a, &b}) {
    Writer w(f->path);
    const auto s = w.add_schema("S", "omgidl", "x");
    w.add_channel(s, "t", "cdr");
    for (std::uint32_t k = 0; k < 5000; ++k)
      w.write_message(0, k, k, k, reinterpret_cast<const std::uint8_t*>(&k), sizeof k);
    w.finish();
  }
  EXPECT_EQ(test::slurp(a.path), test::slurp(b.path));
}

// A writer that dies (kill -9: no destructor, no finish) leaves its opening records and every
// chunk it completed, each followed by its message indexes, and nothing torn.
TEST(McapWriter, AKilledWriterLeavesEveryCompletedChunkWhole) {
  TempFile f("killed");
  const pid_t child = fork();
  if (child == 0) {
    WriterOptions o;
    o.chunk_size = 4096;
    auto* w = new Writer(f.path, o);  // never destroyed: the process dies with it
    const auto s = w->add_schema("S", "omgidl", "x");
    w->add_channel(s, "t", "cdr");
    w->flush();
    std::vector<std::uint8_t> data(100, 1);
    for (std::uint32_t k = 0; k < 130; ++k) w->write_message(0, k, k, k, data.data(), data.size());
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::string b = test::slurp(f.path);
  Cursor c(b, 8);
  std::vector<std::uint8_t> ops;
  while (!c.done()) ops.push_back(c.record().op);  // throws on a torn record
  // Header, Schema, Channel, then the 4 chunks completed (a Message record is 131 bytes: a
  // chunk closes at 32 of them, 4192 >= 4096), each with its Message Index; the 2 messages of
  // the open chunk are lost.
  const std::vector<std::uint8_t> expect = {0x01, 0x03, 0x04, 0x06, 0x07, 0x06,
                                            0x07, 0x06, 0x07, 0x06, 0x07};
  EXPECT_EQ(ops, expect);
}

TEST(McapWriter, AWriteCutShortByAFullDiskEndsTheFileAtItsLastWholeChunk) {
  TempFile f("full");
  constexpr rlim_t kLimit = 10000;
  const pid_t child = fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal, as on a full disk
    rlimit lim{};
    getrlimit(RLIMIT_FSIZE, &lim);
    lim.rlim_cur = kLimit;
    setrlimit(RLIMIT_FSIZE, &lim);
    WriterOptions o;
    o.compression = Compression::none;
    o.chunk_size = 3000;
    Writer w(f.path, o);
    w.add_channel(0, "t", "cdr");
    std::vector<std::uint8_t> data(100, 1);
    try {
      for (std::uint32_t k = 0; k < 1000; ++k)
        w.write_message(0, k, k, k, data.data(), data.size());
      _exit(1);
    } catch (const McapWriteError& e) {
      if (std::string(e.what()).find("cannot write " + f.path + ": ") != 0) _exit(2);
      try {
        w.write_message(0, 0, 0, 0, data.data(), data.size());
        _exit(3);
      } catch (const McapWriteError&) {
      }
      try {
        w.finish();
        _exit(4);
      } catch (const McapWriteError&) {
      }
      _exit(0);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error, 2: message, 3/4: written after the error";
  const std::string b = test::slurp(f.path);
  EXPECT_LE(b.size(), kLimit);
  Cursor c(b, 8);
  std::vector<std::uint8_t> ops;
  while (!c.done()) ops.push_back(c.record().op);
  // The opening records are 63 bytes, each chunk with its index 3445 (23 messages): the third
  // would end at byte 10398, past the limit, so the file ends after the second.
  const std::vector<std::uint8_t> expect = {0x01, 0x04, 0x06, 0x07, 0x06, 0x07};
  EXPECT_EQ(ops, expect);
}

}  // namespace
}  // namespace cosim::mcap

// An independent reader of recording.mcap: Foxglove's reference TypeScript MCAP reader
// (@mcap/core) and OMG IDL/CDR decoder (@foxglove/omgidl-parser, -serialization), with fzstd
// for the zstd chunks, all from the npm registry. Nothing here comes from our C++ code: the
// file is read through its summary and index (McapIndexedReader, CRCs checked) and once more
// record by record (McapStreamReader, CRCs checked), and every message is decoded with the
// schema embedded in the file.
//
//   node mcap_reader.mjs NODE_MODULES_DIR FILE.mcap OUT.json
//
// OUT.json: header, statistics, chunk count, schemas, metadata, attachments (as text) and per
// channel its messages: log/publish time and sequence (as decimal strings), the decoded
// SampleHeader `hdr`, and every other field as [name, hex of its IEEE 754 float64 bits] (a
// sequence of doubles as [name, [hex, ...]]), so the C++ test compares bits, not printed
// decimals.
import { createRequire } from "node:module";
import { readFileSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";

const [modulesDir, file, out] = process.argv.slice(2);
if (!modulesDir || !file || !out) {
  console.error("usage: node mcap_reader.mjs NODE_MODULES_DIR FILE.mcap OUT.json");
  process.exit(2);
}
const require = createRequire(join(resolve(modulesDir), "package.json"));
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");
const fzstd = require("fzstd");

const decompressHandlers = {
  zstd: (buffer, decompressedSize) => fzstd.decompress(buffer, new Uint8Array(Number(decompressedSize))),
};
const bytes = new Uint8Array(readFileSync(file));
const text = (b) => new TextDecoder().decode(b);
const bits = (v) => {
  const dv = new DataView(new ArrayBuffer(8));
  dv.setFloat64(0, v);
  return dv.getBigUint64(0).toString(16).padStart(16, "0");
};
const str = (v) => (typeof v === "bigint" ? v.toString() : v);

// 1. Record by record, as a streaming reader sees the file (CRCs of chunks and data checked).
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
const streamed = { messages: 0, chunks: 0, dataEnd: false, footer: false };
for (let r; (r = stream.nextRecord()); ) {
  if (r.type === "Message") streamed.messages++;
  if (r.type === "DataEnd") streamed.dataEnd = true;
  if (r.type === "Footer") streamed.footer = true;
}
if (!stream.done()) throw new Error("the stream reader did not reach the end of the file");

// 2. Through the summary and the index.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });

const decoders = new Map();
const channels = {};
for (const [id, ch] of reader.channelsById) {
  const schema = reader.schemasById.get(ch.schemaId);
  if (!schema) throw new Error(`channel ${ch.topic} has no schema`);
  if (schema.encoding !== "omgidl") throw new Error(`schema ${schema.name}: ${schema.encoding}`);
  if (ch.messageEncoding !== "cdr") throw new Error(`channel ${ch.topic}: ${ch.messageEncoding}`);
  decoders.set(id, new MessageReader(schema.name, parseIDL(text(schema.data))));
  channels[ch.topic] = {
    id,
    schema: schema.name,
    message_encoding: ch.messageEncoding,
    metadata: Object.fromEntries(ch.metadata),
    messages: [],
  };
}
const topicOf = new Map([...reader.channelsById].map(([id, ch]) => [id, ch.topic]));
for await (const m of reader.readMessages({ validateCrcs: true })) {
  const v = decoders.get(m.channelId).readMessage(m.data);
  const fields = [];
  for (const [name, value] of Object.entries(v)) {
    if (name === "hdr") continue;
    // A sequence<double> (TendonPlan.currents): the bits of each element, in order.
    if (value instanceof Float64Array || Array.isArray(value)) {
      fields.push([name, Array.from(value, (x) => {
        if (typeof x !== "number") throw new Error(`${name} holds a non-float64`);
        return bits(x);
      })]);
      continue;
    }
    if (typeof value !== "number") throw new Error(`${name} is not a float64`);
    fields.push([name, bits(value)]);
  }
  const h = v.hdr;
  channels[topicOf.get(m.channelId)].messages.push({
    log_time: str(m.logTime),
    publish_time: str(m.publishTime),
    sequence: m.sequence,
    hdr: {
      step: str(h.step),
      source: h.source,
      shadow: h.shadow,
      offset_ns: str(h.offset_ns),
      part: h.part,
      parts: h.parts,
      next_step: str(h.next_step),
      promise_only: h.promise_only,
    },
    fields,
  });
}
const metadata = {};
for await (const md of reader.readMetadata()) metadata[md.name] = Object.fromEntries(md.metadata);
const attachments = {};
for await (const a of reader.readAttachments({ validateCrcs: true }))
  attachments[a.name] = { media_type: a.mediaType, log_time: str(a.logTime), text: text(a.data) };
const s = reader.statistics;
writeFileSync(
  out,
  JSON.stringify(
    {
      header: { profile: reader.header.profile, library: reader.header.library },
      statistics: s && {
        message_count: str(s.messageCount),
        chunk_count: s.chunkCount,
        channel_count: s.channelCount,
        schema_count: s.schemaCount,
        message_start_time: str(s.messageStartTime),
        message_end_time: str(s.messageEndTime),
      },
      chunk_indexes: reader.chunkIndexes.length,
      streamed,
      channels,
      metadata,
      attachments,
    },
    null,
    1,
  ),
);

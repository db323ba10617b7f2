#pragma once
// Plain <-> Cyclone (idlc C) types, one to_wire/from_wire pair per wire type. Field lists come
// from the X-macros (wire_fields.hpp, cosim/types/cmg_types.hpp), never by hand.
//
// to_wire fills a zero-initialised C struct that BORROWS from the plain value: unbounded
// strings point into it, sequences into `scratch`. Both must outlive the write; nothing is
// allocated by Cyclone, nothing needs freeing.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "cosim/transport/transport.hpp"
#include "cyclone/channel.h"
#include "cyclone/cmg.h"
#include "cyclone/cosim_protocol.h"
#include "cyclone/ping.h"
#include "cyclone/sample_header.h"
#include "cyclone/tendon.h"
#include "wire_bounds.hpp"
#include "wire_fields.hpp"

namespace cosim::cyclone_wire {

// Storage that a wire sample may point into (only Roster needs any).
struct Scratch {
  std::vector<cosim_wire_RosterEntry> roster_entries;
};

// IDL bound of a generated string member: char[N + 1] for string<N>, char* if unbounded.
template <class T>
struct StringBound;
template <>
struct StringBound<char*> : std::integral_constant<std::size_t, 0> {};
template <std::size_t N>
struct StringBound<char[N]> : std::integral_constant<std::size_t, N - 1> {};

template <std::size_t N>
void set_string(char (&dst)[N], const std::string& s) {
  std::memcpy(dst, s.data(), s.size());  // bound checked by the caller: s.size() < N
  dst[s.size()] = '\0';
}
inline void set_string(char*& dst, const std::string& s) {
  // Cyclone only reads the sample on write; the const_cast never leads to a write.
  dst = const_cast<char*>(s.c_str());
}
inline std::string get_string(const char* s) {
  return s != nullptr ? std::string(s) : std::string();
}

// Per-kind field copies; `in`, `out`, `kType` are in scope of the conversion functions.
#define COSIM_CYC_TO_num(f, bound) out.f = in.f;
#define COSIM_CYC_TO_enm(f, bound) out.f = static_cast<std::uint8_t>(in.f);
#define COSIM_CYC_TO_arr(f, bound)                                  \
  static_assert(sizeof(out.f) == sizeof(in.f), #f " size differs"); \
  std::memcpy(out.f, in.f.data(), sizeof(out.f));
#define COSIM_CYC_TO_str(f, bound)                                                   \
  static_assert(StringBound<std::remove_cvref_t<decltype(out.f)>>::value == (bound), \
                "wire_fields.hpp bound of " #f " differs from the IDL");             \
  wire_bounds::check_string(kType, #f, in.f, (bound));                               \
  set_string(out.f, in.f);
#define COSIM_CYC_TO(f, kind, bound) COSIM_CYC_TO_##kind(f, bound)

#define COSIM_CYC_FROM_num(f) out.f = in.f;
#define COSIM_CYC_FROM_enm(f) out.f = static_cast<decltype(out.f)>(in.f);
#define COSIM_CYC_FROM_arr(f) std::memcpy(out.f.data(), in.f, sizeof(in.f));
#define COSIM_CYC_FROM_str(f) out.f = get_string(in.f);
#define COSIM_CYC_FROM(f, kind, bound) COSIM_CYC_FROM_##kind(f)

#define COSIM_CYC_TO_DOUBLE(f) out.f = in.value.f;
#define COSIM_CYC_FROM_DOUBLE(f) out.value.f = in.f;

// A plain/generated pair whose fields are all listed by one X-macro.
#define COSIM_CYC_FLAT_CONVERSION(Plain, FIELDS)                            \
  inline void to_wire(const Plain& in, cosim_wire_##Plain& out, Scratch&) { \
    [[maybe_unused]] constexpr const char* kType = #Plain;                  \
    FIELDS(COSIM_CYC_TO)                                                    \
  }                                                                         \
  inline void from_wire(const cosim_wire_##Plain& in, Plain& out) { FIELDS(COSIM_CYC_FROM) }

COSIM_CYC_FLAT_CONVERSION(RunConfig, COSIM_WIRE_RUN_CONFIG_FIELDS)
COSIM_CYC_FLAT_CONVERSION(Announcement, COSIM_WIRE_ANNOUNCEMENT_FIELDS)
COSIM_CYC_FLAT_CONVERSION(StepGrant, COSIM_WIRE_STEP_GRANT_FIELDS)
COSIM_CYC_FLAT_CONVERSION(StepDone, COSIM_WIRE_STEP_DONE_FIELDS)
COSIM_CYC_FLAT_CONVERSION(ParticipantEvent, COSIM_WIRE_PARTICIPANT_EVENT_FIELDS)
COSIM_CYC_FLAT_CONVERSION(RosterEntry, COSIM_WIRE_ROSTER_ENTRY_FIELDS)
COSIM_CYC_FLAT_CONVERSION(Shutdown, COSIM_WIRE_SHUTDOWN_FIELDS)
COSIM_CYC_FLAT_CONVERSION(SwapRequest, COSIM_WIRE_SWAP_REQUEST_FIELDS)
COSIM_CYC_FLAT_CONVERSION(SwapReply, COSIM_WIRE_SWAP_REPLY_FIELDS)
COSIM_CYC_FLAT_CONVERSION(Ping, COSIM_WIRE_PING_FIELDS)
COSIM_CYC_FLAT_CONVERSION(RecordBatch, COSIM_WIRE_RECORD_BATCH_FIELDS)

inline void to_wire(const Roster& in, cosim_wire_Roster& out, Scratch& scratch) {
  [[maybe_unused]] constexpr const char* kType = "Roster";
  COSIM_WIRE_ROSTER_FIELDS(COSIM_CYC_TO)
  wire_bounds::check_sequence(kType, "entries", in.entries.size(),
                              wire_fields::kRosterEntriesBound);
  scratch.roster_entries.assign(in.entries.size(), cosim_wire_RosterEntry{});
  for (std::size_t i = 0; i < in.entries.size(); ++i) {
    to_wire(in.entries[i], scratch.roster_entries[i], scratch);
  }
  out.entries._length = static_cast<std::uint32_t>(in.entries.size());
  out.entries._maximum = out.entries._length;
  out.entries._buffer = scratch.roster_entries.data();
  out.entries._release = false;
}

inline void from_wire(const cosim_wire_Roster& in, Roster& out) {
  COSIM_WIRE_ROSTER_FIELDS(COSIM_CYC_FROM)
  out.entries.resize(in.entries._length);
  for (std::size_t i = 0; i < out.entries.size(); ++i) {
    from_wire(in.entries._buffer[i], out.entries[i]);
  }
}

// The header is checked under the data type's name, e.g. "CmgState.hdr.source".
inline void header_to_wire(const char* type, const SampleHeader& in, cosim_wire_SampleHeader& out) {
  const std::string qualified = std::string(type) + ".hdr";
  [[maybe_unused]] const char* kType = qualified.c_str();
  COSIM_WIRE_SAMPLE_HEADER_FIELDS(COSIM_CYC_TO)
}

inline void header_from_wire(const cosim_wire_SampleHeader& in, SampleHeader& out) {
  COSIM_WIRE_SAMPLE_HEADER_FIELDS(COSIM_CYC_FROM)
}
#define COSIM_CYC_STAMPED_CONVERSION(Plain, FIELDS)                                  \
  inline void to_wire(const Stamped<Plain>& in, cosim_wire_##Plain& out, Scratch&) { \
    header_to_wire(#Plain, in.header, out.hdr);                                      \
    FIELDS(COSIM_CYC_TO_DOUBLE)                                                      \
  }                                                                                  \
  inline void from_wire(const cosim_wire_##Plain& in, Stamped<Plain>& out) {         \
    header_from_wire(in.hdr, out.header);                                            \
    FIELDS(COSIM_CYC_FROM_DOUBLE)                                                    \
  }

// Every type of the list (cosim/types/wire_types.hpp) whose shape is `fixed`; a `sequence` one is
// converted by hand below.
#define COSIM_CYC_CONVERSION_fixed(Plain, FIELDS) COSIM_CYC_STAMPED_CONVERSION(Plain, FIELDS)
#define COSIM_CYC_CONVERSION_sequence(Plain, FIELDS)
#define COSIM_CYC_DATA_CONVERSION(Plain, id, idl, FIELDS, kind, shape) \
  COSIM_CYC_CONVERSION_##shape(Plain, FIELDS)
COSIM_DATA_TYPES(COSIM_CYC_DATA_CONVERSION)
#undef COSIM_CYC_DATA_CONVERSION
#undef COSIM_CYC_CONVERSION_sequence
#undef COSIM_CYC_CONVERSION_fixed

// TendonPlan: the fixed fields, then the currents (borrowed from the plain value's vector).
inline void to_wire(const Stamped<TendonPlan>& in, cosim_wire_TendonPlan& out, Scratch&) {
  static_assert(kMaxPlanCells * 4 == wire_fields::kPlanCurrentsBound);
  header_to_wire("TendonPlan", in.header, out.hdr);
  COSIM_TENDON_PLAN_FIXED_FIELDS(COSIM_CYC_TO_DOUBLE)
  wire_bounds::check_sequence("TendonPlan", "currents", in.value.currents.size(),
                              wire_fields::kPlanCurrentsBound);
  out.currents._length = static_cast<std::uint32_t>(in.value.currents.size());
  out.currents._maximum = out.currents._length;
  // Cyclone only reads the sample on write; the const_cast never leads to a write.
  out.currents._buffer = const_cast<double*>(in.value.currents.data());
  out.currents._release = false;
}
inline void from_wire(const cosim_wire_TendonPlan& in, Stamped<TendonPlan>& out) {
  header_from_wire(in.hdr, out.header);
  COSIM_TENDON_PLAN_FIXED_FIELDS(COSIM_CYC_FROM_DOUBLE)
  out.value.currents.assign(in.currents._buffer, in.currents._buffer + in.currents._length);
}

#undef COSIM_CYC_STAMPED_CONVERSION
#undef COSIM_CYC_FLAT_CONVERSION
#undef COSIM_CYC_FROM_DOUBLE
#undef COSIM_CYC_TO_DOUBLE
#undef COSIM_CYC_FROM
#undef COSIM_CYC_FROM_str
#undef COSIM_CYC_FROM_arr
#undef COSIM_CYC_FROM_enm
#undef COSIM_CYC_FROM_num
#undef COSIM_CYC_TO
#undef COSIM_CYC_TO_str
#undef COSIM_CYC_TO_arr
#undef COSIM_CYC_TO_enm
#undef COSIM_CYC_TO_num

}  // namespace cosim::cyclone_wire

#pragma once
// Plain <-> Fast DDS generated types, one to_wire/from_wire pair per wire type. Field lists
// come from the X-macros (wire_fields.hpp, cosim/types/cmg_types.hpp), never by hand.
#include <cstdint>
#include <fastrtps/utils/fixed_size_string.hpp>
#include <string>
#include <type_traits>

#include "cosim/transport/transport.hpp"
#include "fastdds/channel.h"
#include "fastdds/cmg.h"
#include "fastdds/cosim_protocol.h"
#include "fastdds/ping.h"
#include "fastdds/sample_header.h"
#include "fastdds/tendon.h"
#include "wire_bounds.hpp"
#include "wire_fields.hpp"

namespace cosim::fastdds_wire {

// IDL bound of a generated string member: fixed_string<N> for string<N>, std::string if none.
template <class T>
struct StringBound;
template <>
struct StringBound<std::string> : std::integral_constant<std::size_t, 0> {};
template <std::size_t N>
struct StringBound<eprosima::fastrtps::fixed_string<N>> : std::integral_constant<std::size_t, N> {};

inline std::string to_std(const std::string& s) { return s; }
template <std::size_t N>
std::string to_std(const eprosima::fastrtps::fixed_string<N>& s) {
  return s.to_string();
}

// Per-kind field copies; `in`, `out`, `kType` are in scope of the conversion functions.
#define COSIM_FAST_BOUND_MATCHES(f, bound)                                             \
  static_assert(StringBound<std::remove_cvref_t<decltype(out.f())>>::value == (bound), \
                "wire_fields.hpp bound of " #f " differs from the IDL");
#define COSIM_FAST_TO_num(f, bound) out.f(in.f);
#define COSIM_FAST_TO_arr(f, bound) out.f(in.f);
#define COSIM_FAST_TO_enm(f, bound) out.f(static_cast<std::uint8_t>(in.f));
#define COSIM_FAST_TO_str(f, bound)                    \
  COSIM_FAST_BOUND_MATCHES(f, bound)                   \
  wire_bounds::check_string(kType, #f, in.f, (bound)); \
  out.f(in.f);
#define COSIM_FAST_TO(f, kind, bound) COSIM_FAST_TO_##kind(f, bound)

#define COSIM_FAST_FROM_num(f) out.f = in.f();
#define COSIM_FAST_FROM_arr(f) out.f = in.f();
#define COSIM_FAST_FROM_enm(f) out.f = static_cast<decltype(out.f)>(in.f());
#define COSIM_FAST_FROM_str(f) out.f = to_std(in.f());
#define COSIM_FAST_FROM(f, kind, bound) COSIM_FAST_FROM_##kind(f)

#define COSIM_FAST_TO_DOUBLE(f) out.f(in.value.f);
#define COSIM_FAST_FROM_DOUBLE(f) out.value.f = in.f();

// A plain/generated pair whose fields are all listed by one X-macro.
#define COSIM_FAST_FLAT_CONVERSION(Plain, FIELDS)          \
  inline void to_wire(const Plain& in, wire::Plain& out) { \
    [[maybe_unused]] constexpr const char* kType = #Plain; \
    FIELDS(COSIM_FAST_TO)                                  \
  }                                                        \
  inline void from_wire(const wire::Plain& in, Plain& out) { FIELDS(COSIM_FAST_FROM) }

COSIM_FAST_FLAT_CONVERSION(RunConfig, COSIM_WIRE_RUN_CONFIG_FIELDS)
COSIM_FAST_FLAT_CONVERSION(Announcement, COSIM_WIRE_ANNOUNCEMENT_FIELDS)
COSIM_FAST_FLAT_CONVERSION(StepGrant, COSIM_WIRE_STEP_GRANT_FIELDS)
COSIM_FAST_FLAT_CONVERSION(StepDone, COSIM_WIRE_STEP_DONE_FIELDS)
COSIM_FAST_FLAT_CONVERSION(ParticipantEvent, COSIM_WIRE_PARTICIPANT_EVENT_FIELDS)
COSIM_FAST_FLAT_CONVERSION(RosterEntry, COSIM_WIRE_ROSTER_ENTRY_FIELDS)
COSIM_FAST_FLAT_CONVERSION(Shutdown, COSIM_WIRE_SHUTDOWN_FIELDS)
COSIM_FAST_FLAT_CONVERSION(SwapRequest, COSIM_WIRE_SWAP_REQUEST_FIELDS)
COSIM_FAST_FLAT_CONVERSION(SwapReply, COSIM_WIRE_SWAP_REPLY_FIELDS)
COSIM_FAST_FLAT_CONVERSION(Ping, COSIM_WIRE_PING_FIELDS)
COSIM_FAST_FLAT_CONVERSION(RecordBatch, COSIM_WIRE_RECORD_BATCH_FIELDS)

inline void to_wire(const Roster& in, wire::Roster& out) {
  [[maybe_unused]] constexpr const char* kType = "Roster";
  COSIM_WIRE_ROSTER_FIELDS(COSIM_FAST_TO)
  wire_bounds::check_sequence(kType, "entries", in.entries.size(),
                              wire_fields::kRosterEntriesBound);
  out.entries().resize(in.entries.size());
  for (std::size_t i = 0; i < in.entries.size(); ++i) to_wire(in.entries[i], out.entries()[i]);
}

inline void from_wire(const wire::Roster& in, Roster& out) {
  COSIM_WIRE_ROSTER_FIELDS(COSIM_FAST_FROM)
  out.entries.resize(in.entries().size());
  for (std::size_t i = 0; i < out.entries.size(); ++i) from_wire(in.entries()[i], out.entries[i]);
}

// The header is checked under the data type's name, e.g. "CmgState.hdr.source".
inline void header_to_wire(const char* type, const SampleHeader& in, wire::SampleHeader& out) {
  const std::string qualified = std::string(type) + ".hdr";
  [[maybe_unused]] const char* kType = qualified.c_str();
  COSIM_WIRE_SAMPLE_HEADER_FIELDS(COSIM_FAST_TO)
}

inline void header_from_wire(const wire::SampleHeader& in, SampleHeader& out) {
  COSIM_WIRE_SAMPLE_HEADER_FIELDS(COSIM_FAST_FROM)
}
#define COSIM_FAST_STAMPED_CONVERSION(Plain, FIELDS)                  \
  inline void to_wire(const Stamped<Plain>& in, wire::Plain& out) {   \
    header_to_wire(#Plain, in.header, out.hdr());                     \
    FIELDS(COSIM_FAST_TO_DOUBLE)                                      \
  }                                                                   \
  inline void from_wire(const wire::Plain& in, Stamped<Plain>& out) { \
    header_from_wire(in.hdr(), out.header);                           \
    FIELDS(COSIM_FAST_FROM_DOUBLE)                                    \
  }

// Every type of the list (cosim/types/wire_types.hpp) whose shape is `fixed`; a `sequence` one is
// converted by hand below.
#define COSIM_FAST_CONVERSION_fixed(Plain, FIELDS) COSIM_FAST_STAMPED_CONVERSION(Plain, FIELDS)
#define COSIM_FAST_CONVERSION_sequence(Plain, FIELDS)
#define COSIM_FAST_DATA_CONVERSION(Plain, id, idl, FIELDS, kind, shape) \
  COSIM_FAST_CONVERSION_##shape(Plain, FIELDS)
COSIM_DATA_TYPES(COSIM_FAST_DATA_CONVERSION)
#undef COSIM_FAST_DATA_CONVERSION
#undef COSIM_FAST_CONVERSION_sequence
#undef COSIM_FAST_CONVERSION_fixed

// TendonPlan: the fixed fields, then the currents.
inline void to_wire(const Stamped<TendonPlan>& in, wire::TendonPlan& out) {
  static_assert(kMaxPlanCells * 4 == wire_fields::kPlanCurrentsBound);
  header_to_wire("TendonPlan", in.header, out.hdr());
  COSIM_TENDON_PLAN_FIXED_FIELDS(COSIM_FAST_TO_DOUBLE)
  wire_bounds::check_sequence("TendonPlan", "currents", in.value.currents.size(),
                              wire_fields::kPlanCurrentsBound);
  out.currents(in.value.currents);
}
inline void from_wire(const wire::TendonPlan& in, Stamped<TendonPlan>& out) {
  header_from_wire(in.hdr(), out.header);
  COSIM_TENDON_PLAN_FIXED_FIELDS(COSIM_FAST_FROM_DOUBLE)
  out.value.currents = in.currents();
}

#undef COSIM_FAST_STAMPED_CONVERSION
#undef COSIM_FAST_FLAT_CONVERSION
#undef COSIM_FAST_FROM_DOUBLE
#undef COSIM_FAST_TO_DOUBLE
#undef COSIM_FAST_FROM
#undef COSIM_FAST_FROM_str
#undef COSIM_FAST_FROM_enm
#undef COSIM_FAST_FROM_arr
#undef COSIM_FAST_FROM_num
#undef COSIM_FAST_TO
#undef COSIM_FAST_TO_str
#undef COSIM_FAST_TO_enm
#undef COSIM_FAST_TO_arr
#undef COSIM_FAST_TO_num
#undef COSIM_FAST_BOUND_MATCHES

}  // namespace cosim::fastdds_wire

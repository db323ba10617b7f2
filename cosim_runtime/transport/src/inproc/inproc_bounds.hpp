#pragma once
// The IDL bounds an in-process write is held to, so that a sample refused on DDS (WireBoundError)
// is refused in-process too: the same field lists (wire_fields.hpp) and checks (wire_bounds.hpp)
// the DDS backends' conversions use, without converting. Data types carry only doubles besides
// their header (TendonPlan: and its bounded currents).
#include <string>

#include "cosim/transport/transport.hpp"
#include "wire_bounds.hpp"
#include "wire_fields.hpp"

namespace cosim::inproc_bounds {

#define COSIM_INPROC_CHECK_num(f, bound)
#define COSIM_INPROC_CHECK_enm(f, bound)
#define COSIM_INPROC_CHECK_arr(f, bound)
#define COSIM_INPROC_CHECK_str(f, bound) wire_bounds::check_string(kType, #f, in.f, (bound));
#define COSIM_INPROC_CHECK(f, kind, bound) COSIM_INPROC_CHECK_##kind(f, bound)

#define COSIM_INPROC_FLAT_CHECK(Plain, FIELDS)             \
  inline void check([[maybe_unused]] const Plain& in) {    \
    [[maybe_unused]] constexpr const char* kType = #Plain; \
    FIELDS(COSIM_INPROC_CHECK)                             \
  }

COSIM_INPROC_FLAT_CHECK(RunConfig, COSIM_WIRE_RUN_CONFIG_FIELDS)
COSIM_INPROC_FLAT_CHECK(Announcement, COSIM_WIRE_ANNOUNCEMENT_FIELDS)
COSIM_INPROC_FLAT_CHECK(StepGrant, COSIM_WIRE_STEP_GRANT_FIELDS)
COSIM_INPROC_FLAT_CHECK(StepDone, COSIM_WIRE_STEP_DONE_FIELDS)
COSIM_INPROC_FLAT_CHECK(ParticipantEvent, COSIM_WIRE_PARTICIPANT_EVENT_FIELDS)
COSIM_INPROC_FLAT_CHECK(RosterEntry, COSIM_WIRE_ROSTER_ENTRY_FIELDS)
COSIM_INPROC_FLAT_CHECK(Shutdown, COSIM_WIRE_SHUTDOWN_FIELDS)
COSIM_INPROC_FLAT_CHECK(SwapRequest, COSIM_WIRE_SWAP_REQUEST_FIELDS)
COSIM_INPROC_FLAT_CHECK(SwapReply, COSIM_WIRE_SWAP_REPLY_FIELDS)
COSIM_INPROC_FLAT_CHECK(Ping, COSIM_WIRE_PING_FIELDS)
COSIM_INPROC_FLAT_CHECK(RecordBatch, COSIM_WIRE_RECORD_BATCH_FIELDS)

inline void check(const Roster& in) {
  [[maybe_unused]] constexpr const char* kType = "Roster";
  COSIM_WIRE_ROSTER_FIELDS(COSIM_INPROC_CHECK)
  wire_bounds::check_sequence(kType, "entries", in.entries.size(),
                              wire_fields::kRosterEntriesBound);
  for (const auto& e : in.entries) check(e);
}

// The header is checked under the data type's name, e.g. "CmgState.hdr.source", as on DDS.
inline void check_header(const char* type, [[maybe_unused]] const SampleHeader& in) {
  const std::string qualified = std::string(type) + ".hdr";
  [[maybe_unused]] const char* kType = qualified.c_str();
  COSIM_WIRE_SAMPLE_HEADER_FIELDS(COSIM_INPROC_CHECK)
}

#define COSIM_INPROC_STAMPED_CHECK(Plain) \
  inline void check(const Stamped<Plain>& in) { check_header(#Plain, in.header); }
#define COSIM_INPROC_SHAPE_fixed(Plain) COSIM_INPROC_STAMPED_CHECK(Plain)
#define COSIM_INPROC_SHAPE_sequence(Plain)
#define COSIM_INPROC_DATA_CHECK(Plain, id, idl, FIELDS, kind, shape) \
  COSIM_INPROC_SHAPE_##shape(Plain)
// Every `fixed` type of the list (cosim/types/wire_types.hpp); a `sequence` one by hand below.
COSIM_DATA_TYPES(COSIM_INPROC_DATA_CHECK)
#undef COSIM_INPROC_DATA_CHECK
#undef COSIM_INPROC_SHAPE_sequence
#undef COSIM_INPROC_SHAPE_fixed
inline void check(const Stamped<TendonPlan>& in) {
  check_header("TendonPlan", in.header);
  wire_bounds::check_sequence("TendonPlan", "currents", in.value.currents.size(),
                              wire_fields::kPlanCurrentsBound);
}

#undef COSIM_INPROC_STAMPED_CHECK
#undef COSIM_INPROC_FLAT_CHECK
#undef COSIM_INPROC_CHECK
#undef COSIM_INPROC_CHECK_str
#undef COSIM_INPROC_CHECK_arr
#undef COSIM_INPROC_CHECK_enm
#undef COSIM_INPROC_CHECK_num

}  // namespace cosim::inproc_bounds

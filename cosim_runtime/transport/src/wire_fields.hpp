#pragma once
// Field lists of the protocol wire types, written once for both backends (the CMG data types
// use the X-macros of cosim/types/cmg_types.hpp directly). Each entry is X(field, kind, bound):
//   num  integer, bool or double, copied as is
//   enm  enum class carried as an octet
//   str  string; bound = IDL bound in characters, 0 = unbounded
//   arr  fixed-size array of octets
// Backends static_assert that these bounds equal the bounds of the generated types, so the
// IDL files and this list cannot disagree silently.
#include <cstddef>

#define COSIM_WIRE_RUN_CONFIG_FIELDS(X) \
  X(run_id, str, 64)                    \
  X(scenario_name, str, 64)             \
  X(scenario_yaml, str, 0)              \
  X(step_ns, num, 0)                    \
  X(steps, num, 0)                      \
  X(seed, num, 0)                       \
  X(out_dir, str, 0)                    \
  X(scenario_origin, str, 0)            \
  X(overrides, str, 0)                  \
  X(window, num, 0)

#define COSIM_WIRE_ANNOUNCEMENT_FIELDS(X) \
  X(run_id, str, 64)                      \
  X(name, str, 64)                        \
  X(role, str, 64)                        \
  X(service, str, 64)                     \
  X(pid, num, 0)                          \
  X(host, str, 64)                        \
  X(vendor, str, 64)                      \
  X(state, enm, 0)                        \
  X(detail, str, 1024)

#define COSIM_WIRE_STEP_GRANT_FIELDS(X) \
  X(step, num, 0)                       \
  X(t_ns, num, 0)                       \
  X(roster_version, num, 0)             \
  X(handover_from, str, 64)             \
  X(handover, str, 0)

#define COSIM_WIRE_STEP_DONE_FIELDS(X) \
  X(step, num, 0)                      \
  X(name, str, 64)                     \
  X(status, enm, 0)                    \
  X(detail, str, 1024)                 \
  X(state, str, 0)

#define COSIM_WIRE_PARTICIPANT_EVENT_FIELDS(X) \
  X(step, num, 0)                              \
  X(name, str, 64)                             \
  X(kind, str, 64)                             \
  X(detail, str, 1024)

#define COSIM_WIRE_ROSTER_ENTRY_FIELDS(X) \
  X(name, str, 64)                        \
  X(role, str, 64)                        \
  X(active, num, 0)                       \
  X(shadow, num, 0)                       \
  X(present, num, 0)

#define COSIM_WIRE_SWAP_REQUEST_FIELDS(X) \
  X(request_id, str, 64)                  \
  X(role, str, 64)                        \
  X(to, str, 64)                          \
  X(at_step, num, 0)                      \
  X(at_time_ns, num, 0)                   \
  X(strict, num, 0)

#define COSIM_WIRE_SWAP_REPLY_FIELDS(X) \
  X(request_id, str, 64)                \
  X(accepted, num, 0)                   \
  X(step, num, 0)                       \
  X(detail, str, 1024)

// Roster.entries (sequence<RosterEntry, kRosterEntriesBound>) is converted separately.
#define COSIM_WIRE_ROSTER_FIELDS(X) \
  X(version, num, 0)                \
  X(effective_step, num, 0)

#define COSIM_WIRE_SHUTDOWN_FIELDS(X) \
  X(status, enm, 0)                   \
  X(last_step, num, 0)                \
  X(reason, str, 1024)

#define COSIM_WIRE_PING_FIELDS(X) \
  X(seq, num, 0)                  \
  X(sent_ns, num, 0)              \
  X(payload, arr, 0)              \
  X(padding, str, 0)

#define COSIM_WIRE_RECORD_BATCH_FIELDS(X) \
  X(source, str, 64)                      \
  X(last_step, num, 0)                    \
  X(entries, str, 0)

// SampleHeader: plain Stamped<T>::header travels as member `hdr` (see idl/sample_header.idl).
#define COSIM_WIRE_SAMPLE_HEADER_FIELDS(X) \
  X(step, num, 0)                          \
  X(source, str, 64)                       \
  X(shadow, num, 0)                        \
  X(offset_ns, num, 0)                     \
  X(part, num, 0)                          \
  X(parts, num, 0)                         \
  X(next_step, num, 0)                     \
  X(promise_only, num, 0)

namespace cosim::wire_fields {

inline constexpr std::size_t kRosterEntriesBound = 256;
// TendonPlan.currents: sequence<double, 1600> = 4 x kMaxPlanCells (tendon_types.hpp).
inline constexpr std::size_t kPlanCurrentsBound = 1600;

}  // namespace cosim::wire_fields

#pragma once
// The one list of data wire types (issue 15): adding a type is its IDL file (idl/NAME.idl, each
// sample starting with `SampleHeader hdr`), its fields' X-macro beside its plain struct
// (cosim/types/), and one line here. Everything else follows from this list: the TypeId, the
// runtime-to-compile-time dispatch of each backend and of the recorder, the type's name, its CSV
// fields, both vendors' wire types and conversions, the in-process bounds checks, and the IDL
// text an MCAP recording embeds.
//
//   X(Plain, id, idl, FIELDS, kind, shape)
//     Plain   the plain C++ struct; also the IDL struct's name (cosim::wire::Plain)
//     id      its TypeId enumerator
//     idl     the IDL file it is in (idl/<idl>.idl)
//     FIELDS  the X-macro of its double fields, in CSV order
//     kind    periodic (one sample per step) | event (only when its value changes, with a
//             promise of the writer's next step: is_event_type)
//     shape   fixed (only FIELDS) | sequence (FIELDS, then a sequence converted by hand in each
//             backend: TendonPlan's currents)
//
// The order is the TypeId order (after the protocol types): append, never reorder.
#include "cosim/types/channel_types.hpp"
#include "cosim/types/cmg_types.hpp"
#include "cosim/types/tendon_types.hpp"

#define COSIM_DATA_TYPES(X)                                                                 \
  X(CmgState, cmg_state, cmg, COSIM_CMG_STATE_FIELDS, periodic, fixed)                      \
  X(CmgMeasurement, cmg_measurement, cmg, COSIM_CMG_STATE_FIELDS, periodic, fixed)          \
  X(CmgCommand, cmg_command, cmg, COSIM_CMG_COMMAND_FIELDS, periodic, fixed)                \
  X(CmgDisturbance, cmg_disturbance, cmg, COSIM_CMG_DISTURBANCE_FIELDS, periodic, fixed)    \
  X(CmgSaturationFlags, cmg_saturation, cmg, COSIM_CMG_SATURATION_FIELDS, periodic, fixed)  \
  X(TendonArmState, tendon_state, tendon, COSIM_TENDON_STATE_FIELDS, periodic, fixed)       \
  X(TendonArmCommand, tendon_command, tendon, COSIM_TENDON_COMMAND_FIELDS, periodic, fixed) \
  X(TendonArmOutputs, tendon_outputs, tendon, COSIM_TENDON_OUTPUT_FIELDS, periodic, fixed)  \
  X(ChannelDraw, channel_draw, channel, COSIM_CHANNEL_DRAW_FIELDS, periodic, fixed)         \
  X(TendonTarget, tendon_target, tendon, COSIM_TENDON_TARGET_FIELDS, event, fixed)          \
  X(TendonPlan, tendon_plan, tendon, COSIM_TENDON_PLAN_FIXED_FIELDS, event, sequence)

// The protocol's own types (cosim/types/protocol_types.hpp, ping.hpp): X(Plain, id).
#define COSIM_PROTOCOL_TYPES(X)          \
  X(RunConfig, run_config)               \
  X(Announcement, announcement)          \
  X(StepGrant, step_grant)               \
  X(StepDone, step_done)                 \
  X(ParticipantEvent, participant_event) \
  X(Roster, roster)                      \
  X(Shutdown, shutdown)                  \
  X(SwapRequest, swap_request)           \
  X(SwapReply, swap_reply)               \
  X(Ping, ping)                          \
  X(RecordBatch, record_batch)

// For code generated from the list: a type's kind as a value, and an entry only for periodic
// types.
#define COSIM_WIRE_IS_EVENT_periodic false
#define COSIM_WIRE_IS_EVENT_event true
#define COSIM_WIRE_IF_PERIODIC_periodic(...) __VA_ARGS__
#define COSIM_WIRE_IF_PERIODIC_event(...)

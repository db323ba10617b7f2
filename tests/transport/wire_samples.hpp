#pragma once
// One non-default sample of every wire type (every field set, strings at their bounds where it
// matters), and equality for the types that have no operator==.
#include <string>

#include "cosim/transport/transport.hpp"

namespace cosim::test {

template <class T>
T sample();

template <>
inline RunConfig sample<RunConfig>() {
  RunConfig c;
  c.run_id = "run-42";
  c.scenario_name = std::string(64, 's');
  c.scenario_yaml = "name: cmg\nsteps: 1000\n" + std::string(20000, '#');
  c.scenario_origin = "deploy/scenarios/cmg_step.yaml";
  c.overrides = "sensor.delay_steps=4\nstep=1ms\n";  // fragmented on the wire
  c.step_ns = 10'000'000;
  c.steps = 1000;
  c.seed = 0xdeadbeefcafeULL;
  c.window = 8;
  c.out_dir = "/tmp/" + std::string(300, 'd');
  return c;
}

template <>
inline Announcement sample<Announcement>() {
  Announcement a;
  a.run_id = "run-42";
  a.name = std::string(64, 'n');
  a.role = "plant";
  a.service = "cmg_plant";
  a.pid = 12345;
  a.host = "localhost";
  a.vendor = "cyclone";
  a.state = ParticipantState::failed;
  a.detail = std::string(1024, 'x');
  return a;
}

template <>
inline StepGrant sample<StepGrant>() {
  return StepGrant{7, 70'000'000, 3, "controller", "01000000deadbeef"};
}

template <>
inline ParticipantEvent sample<ParticipantEvent>() {
  ParticipantEvent e;
  e.step = 1234;
  e.name = std::string(64, 'n');
  e.kind = "saturation";
  e.detail = std::string(1024, 'd');
  return e;
}

template <>
inline StepDone sample<StepDone>() {
  StepDone d;
  d.step = 7;
  d.name = "controller";
  d.status = StepStatus::failed;
  d.detail = "diverged";
  d.state = std::string(10000, 'a');  // unbounded: a large handover blob
  return d;
}

template <>
inline Roster sample<Roster>() {
  Roster r;
  r.version = 2;
  r.effective_step = 100;
  r.entries = {{"plant", "plant", true, false, true},
               {"ctrl-a", "controller", false, true, true},
               {"ctrl-b", "controller", true, false, false}};
  return r;
}

template <>
inline SwapRequest sample<SwapRequest>() {
  return SwapRequest{"req-1", "controller", "controller_b", 200, -1, true};
}

template <>
inline SwapReply sample<SwapReply>() {
  return SwapReply{"req-1", true, 200, std::string(1024, 'r')};
}

template <>
inline Shutdown sample<Shutdown>() {
  return Shutdown{RunStatus::aborted, 99, "participant ctrl-a lost"};
}

template <>
inline Ping sample<Ping>() {
  Ping p;
  p.seq = 123456789;
  p.sent_ns = -5;
  for (std::size_t i = 0; i < p.payload.size(); ++i)
    p.payload[i] = static_cast<std::uint8_t>(i * 5);
  p.padding = std::string(300, 'p');
  return p;
}

inline SampleHeader sample_header() {
  return SampleHeader{41, std::string(64, 'p'), true, -1'250'000, 3, 4};
}

template <>
inline Stamped<CmgState> sample<Stamped<CmgState>>() {
  Stamped<CmgState> s{sample_header(), {}};
  double v = 0.5;
#define COSIM_TEST_SET(f) s.value.f = (v += 1.25);
  COSIM_CMG_STATE_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<CmgMeasurement> sample<Stamped<CmgMeasurement>>() {
  Stamped<CmgMeasurement> s{sample_header(), {}};
  double v = -3.0;
  COSIM_CMG_STATE_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<CmgCommand> sample<Stamped<CmgCommand>>() {
  Stamped<CmgCommand> s{sample_header(), {}};
  double v = 1e-9;
  COSIM_CMG_COMMAND_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<CmgDisturbance> sample<Stamped<CmgDisturbance>>() {
  Stamped<CmgDisturbance> s{sample_header(), {}};
  double v = 100.0;
  COSIM_CMG_DISTURBANCE_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<CmgSaturationFlags> sample<Stamped<CmgSaturationFlags>>() {
  Stamped<CmgSaturationFlags> s{sample_header(), {}};
  double v = -0.5;
  COSIM_CMG_SATURATION_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<TendonArmState> sample<Stamped<TendonArmState>>() {
  Stamped<TendonArmState> s{sample_header(), {}};
  double v = 0.125;
  COSIM_TENDON_STATE_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<TendonArmCommand> sample<Stamped<TendonArmCommand>>() {
  Stamped<TendonArmCommand> s{sample_header(), {}};
  double v = 4.0;
  COSIM_TENDON_COMMAND_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<TendonArmOutputs> sample<Stamped<TendonArmOutputs>>() {
  Stamped<TendonArmOutputs> s{sample_header(), {}};
  double v = 7.0;
  COSIM_TENDON_OUTPUT_FIELDS(COSIM_TEST_SET)
  return s;
}

template <>
inline Stamped<ChannelDraw> sample<Stamped<ChannelDraw>>() {
  Stamped<ChannelDraw> s{sample_header(), {}};
  double v = 0.0125;
  COSIM_CHANNEL_DRAW_FIELDS(COSIM_TEST_SET)
#undef COSIM_TEST_SET
  return s;
}

template <class T>
bool same(const T& a, const T& b) {
  return a == b;
}

template <class T>
bool same(const Stamped<T>& a, const Stamped<T>& b) {
  return a.header.step == b.header.step && a.header.source == b.header.source &&
         a.header.shadow == b.header.shadow && a.header.offset_ns == b.header.offset_ns &&
         a.header.part == b.header.part && a.header.parts == b.header.parts && a.value == b.value;
}

}  // namespace cosim::test

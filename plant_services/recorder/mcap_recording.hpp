#pragma once
// RUN_DIR/recording.mcap: what the recorder writes with `format: mcap` (or `both`).
//
//   - per data type one Schema, encoding `omgidl`: the type's globally scoped IDL name
//     (cosim::wire::CmgState) and the self-contained IDL text of idl/ (idl_schemas.hpp);
//   - per recorded signal one Channel, topic SOURCE.PORT (the CSV's name), message encoding
//     `cdr`, metadata: the DDS topic it travels on and whether it is recorded per instance;
//   - per DDS sample of the signal one Message: the XCDR1 bytes it travels as
//     (cosim/core/xcdr1.hpp), log_time = publish_time = the simulated time of its step in ns,
//     sequence = the channel's message count so far; a sample of several parts (sub-step
//     values, SampleHeader) is one message per part, all at the step's time, in part order;
//   - an Attachment `scenario.yaml` (application/yaml): the resolved scenario, as the run
//     directory's scenario.yaml;
//   - Metadata `cosim.manifest`: the parts of manifest.json that one scenario and seed
//     determine (scenario, scenario_file, overrides, seed, step_ns, steps_planned,
//     participants, signals); and, when the file is finished, Metadata `cosim.recording`:
//     steps_recorded, last_step and complete (true when every planned step is in the file).
//
// Nothing in it depends on the wall clock, the host, the pids or the DDS vendor (run ids,
// vendors, timings and exit codes are manifest.json's), so one scenario and seed give the same
// bytes on every vendor.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cosim/core/xcdr1.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/types/protocol_types.hpp"
#include "mcap_writer.hpp"

namespace cosim::recording {

class McapRecording {
 public:
  // Creates the file with its schemas, channels, attachment and manifest metadata (not yet
  // flushed). Throws mcap::McapWriteError.
  McapRecording(const std::string& path, const Scenario& scenario, const RunConfig& config,
                const std::vector<std::string>& signals);

  std::uint16_t channel_of(const std::string& signal) const { return channels_.at(signal); }

  template <class T>
  void write(std::uint16_t channel, SimTimeNs t_ns, const Stamped<T>& sample) {
    const std::vector<std::uint8_t> bytes = cdr::encode(sample);
    const auto t = static_cast<std::uint64_t>(t_ns);
    writer_.write_message(channel, sequence_[channel]++, t, t, bytes.data(), bytes.size());
  }
  void step_done(StepIndex step);
  void flush() { writer_.flush(); }
  // Writes `cosim.recording` and the summary; idempotent. Throws mcap::McapWriteError.
  void finish();

 private:
  mcap::Writer writer_;
  std::map<std::string, std::uint16_t> channels_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  StepIndex steps_planned_ = 0;
  StepIndex last_step_ = -1;
  StepIndex steps_recorded_ = 0;
};

}  // namespace cosim::recording

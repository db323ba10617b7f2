#include "fastdds/fastdds_qos.hpp"

#include <algorithm>
#include <chrono>

namespace cosim::detail {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

Duration_t to_duration(std::chrono::nanoseconds d) {
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(d);
  return Duration_t(static_cast<std::int32_t>(s.count()),
                    static_cast<std::uint32_t>((d - s).count()));
}

template <class Qos>
void apply_common(const TopicQos& in, Qos& out) {
  out.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  out.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = in.depth;
  // Keyless topics have one instance: its sample limit must hold the whole history.
  auto& limits = out.resource_limits();
  limits.max_samples_per_instance = std::max(limits.max_samples_per_instance, in.depth);
  limits.max_samples = std::max(limits.max_samples, limits.max_samples_per_instance);
  // Fast DDS writers default to TRANSIENT_LOCAL: always set it explicitly.
  out.durability().kind =
      in.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  out.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  if (in.lease.count() > 0) out.liveliness().lease_duration = to_duration(in.lease);
  // Fast DDS turns on data sharing (segments in /dev/shm) by itself for plain types such as
  // Ping: those segments outlive a kill -9, and it measured slower here than UDP.
  out.data_sharing().off();
}

}  // namespace

void apply(const TopicQos& in, dds::DataWriterQos& out) {
  apply_common(in, out);
  if (in.lease.count() > 0) {
    // Fast DDS requires announcements more often than the lease; three per lease survive a
    // lost one.
    out.liveliness().announcement_period = to_duration(in.lease / 3);
  }
  // Repairs (e.g. of the first samples after matching) wait for a heartbeat: Fast DDS's default
  // period is 3 s, Cyclone's 100 ms. Use Cyclone's.
  out.reliable_writer_qos().times.heartbeatPeriod = to_duration(std::chrono::milliseconds(100));
  // After each sample sent to a reader, Fast DDS starts that reader's NACK suppression timer;
  // with its default of 0 the timer fires at once, so every write woke the event thread, which
  // then took the writer's mutex while the writing thread still held it (`perf` of the loop:
  // a cond_signal and a contended lock per sample, 14 futex calls per step). A timer that is
  // running is not restarted, so 5 ms wakes it at most once per 5 ms and reader. What it
  // changes: a NACK of a sample younger than 5 ms is ignored, and the repair comes with the
  // next heartbeat (100 ms, above) instead. The loop: 7,800 -> 12,000 steps/s.
  // cmg_initial_state (recording on) per duration: 0: 7,300; 0.2 ms: 8,300; 1 ms: 8,500;
  // 5 ms: 9,700; 20 ms: 10,000 steps/s. 5 ms keeps the chance that a repair waits for one more
  // heartbeat at 5 %.
  out.reliable_writer_qos().times.nackSupressionDuration =
      to_duration(std::chrono::milliseconds(5));
  out.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
}

void apply(const TopicQos& in, dds::DataReaderQos& out) { apply_common(in, out); }

}  // namespace cosim::detail

#pragma once
// One topic of an in-process bus: its type, its writers (with the history a transient-local
// writer keeps for late joiners) and its readers. Matching follows DDS's rule for the QoS used
// here (always RELIABLE, KEEP_LAST): a transient-local reader does not match a volatile writer.
// Liveliness: a writer is alive from its creation until it is destroyed (in one process it
// cannot be cut off or frozen apart from its reader), so a reader's alive writers are its
// matched writers, and `lease` plays no part.
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cosim/transport/transport.hpp"
#include "inproc/inproc_delivery.hpp"

namespace cosim::detail {

class InprocEndpoint;

class InprocTopic {
 public:
  InprocTopic(std::string name, TypeId type) : name_(std::move(name)), type_(type) {}
  const std::string& name() const { return name_; }
  TypeId type() const { return type_; }

  std::uint64_t add_writer(const TopicQos& qos);
  void remove_writer(std::uint64_t id);
  // Queues `sample` for every matched reader (and keeps it, transient-local, for late ones).
  void publish(std::uint64_t writer, InprocSample sample);
  int matched_readers(std::uint64_t writer) const;

  // The new reader is told its alive writers and gets the transient-local history of each
  // matched writer (the last `depth` samples), before anything written after this call.
  std::uint64_t add_reader(const TopicQos& qos, std::shared_ptr<InprocEndpoint> endpoint,
                           std::shared_ptr<InprocDelivery> delivery);
  void remove_reader(std::uint64_t id);
  int matched_writers(std::uint64_t reader) const;

 private:
  struct WriterState {
    std::uint64_t id = 0;
    TopicQos qos;
    std::deque<InprocSample> history;  // transient-local only: the last qos.depth samples
  };
  struct ReaderState {
    std::uint64_t id = 0;
    TopicQos qos;
    std::shared_ptr<InprocEndpoint> endpoint;
    std::shared_ptr<InprocDelivery> delivery;  // its Transport's listener thread
  };
  static bool matches(const WriterState& w, const ReaderState& r) {
    return w.qos.transient_local || !r.qos.transient_local;
  }
  int matched_writers_locked(const ReaderState& r) const;

  const std::string name_;
  const TypeId type_;
  mutable std::mutex mu_;
  std::uint64_t next_id_ = 1;
  std::vector<WriterState> writers_;
  std::vector<ReaderState> readers_;
};

}  // namespace cosim::detail

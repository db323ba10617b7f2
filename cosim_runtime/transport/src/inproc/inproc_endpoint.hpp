#pragma once
// The receiving end of one in-process reader: its callbacks behind a guard, and its history: the
// undelivered samples of each writer, at most `depth` of them (KEEP_LAST).
// Shared by the reader, its topic and the queued items, so a queued item never dangles; once
// close() has returned (the reader's destructor) nothing is called back any more.
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <unordered_map>

#include "callback_errors.hpp"
#include "callback_guard.hpp"
#include "cosim/transport/transport.hpp"

namespace cosim::detail {

class InprocDelivery;

class InprocEndpoint {
 public:
  InprocEndpoint(std::string topic, ReaderCallbacks cbs)
      : topic_(std::move(topic)), cbs_(std::move(cbs)) {}

  void deliver_sample(const void* plain) {
    guard_.run([&] { invoke_logged("inproc", topic_, [&] { cbs_.on_sample(plain); }); });
  }
  void deliver_alive(int alive_writers) {
    if (!cbs_.on_alive_writers_changed) return;
    guard_.run([&] {
      invoke_logged("inproc", topic_, [&] { cbs_.on_alive_writers_changed(alive_writers); });
    });
  }
  // Waits for a callback in flight; later ones do nothing. Not from this reader's callback.
  void close() { guard_.close(); }

 private:
  friend class InprocDelivery;
  // Per writer, oldest first. Touched only under the delivery queue's mutex (each endpoint
  // belongs to one delivery queue). The queue holds one item per sample held here.
  std::unordered_map<std::uint64_t, std::deque<std::shared_ptr<const void>>> history_;

  std::string topic_;
  ReaderCallbacks cbs_;
  CallbackGuard guard_;
};

}  // namespace cosim::detail

#pragma once
// The receiving end of one in-process reader: its callbacks behind a guard, and how many
// samples of each writer wait for it in its Transport's delivery queue (KEEP_LAST accounting).
// Shared by the reader, its topic and the queued items, so a queued item never dangles; once
// close() has returned (the reader's destructor) nothing is called back any more.
#include <cstdint>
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
  // Per writer: samples queued, and how many of the oldest of them are to be dropped. Touched
  // only under the delivery queue's mutex (each endpoint belongs to one delivery queue).
  struct Backlog {
    std::int32_t queued = 0;
    std::int32_t dropped = 0;
  };
  std::unordered_map<std::uint64_t, Backlog> backlog_;

  std::string topic_;
  ReaderCallbacks cbs_;
  CallbackGuard guard_;
};

}  // namespace cosim::detail

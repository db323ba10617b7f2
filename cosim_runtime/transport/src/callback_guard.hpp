#pragma once
// Keeps a reader's vendor callbacks away from a reader being destroyed: callbacks run under the
// guard, and close() waits for the one in flight and turns later ones into no-ops. The vendors'
// own delete calls are not relied upon for this (Fast DDS 2.9 does not wait for listeners).
#include <mutex>

namespace cosim::detail {

class CallbackGuard {
 public:
  template <class F>
  void run(F&& f) {
    std::lock_guard lock(mutex_);
    if (!closed_) f();
  }

  // After this returns no callback body runs any more. Must not be called from a callback.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }

 private:
  std::mutex mutex_;
  bool closed_ = false;
};

}  // namespace cosim::detail

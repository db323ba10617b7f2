#pragma once
// Collects what a reader's callback receives, and lets a test wait for it with a timeout
// (never by sleeping: DDS timing varies, conditions do not).
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <vector>

namespace cosim::test {

// A deadline, not a wait: generous, because a loaded 2-core machine (builds, other runs) can take
// seconds to discover a peer or to report a lapsed lease.
inline constexpr std::chrono::seconds kDdsTimeout{30};

template <class T>
class Inbox {
 public:
  std::function<void(const T&)> callback() {
    return [this](const T& v) {
      std::lock_guard lock(mutex_);
      items_.push_back(v);
      cv_.notify_all();
    };
  }

  // True once at least n items arrived, false after `timeout`.
  bool wait_for(std::size_t n, std::chrono::milliseconds timeout = kDdsTimeout) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return items_.size() >= n; });
  }

  std::vector<T> items() const {
    std::lock_guard lock(mutex_);
    return items_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<T> items_;
};

// Writes `value` until `inbox` holds something (the first samples after matching may be
// lost), for at most kDdsTimeout. Returns whether anything arrived.
template <class Writer, class T>
bool write_until_received(Writer& writer, const T& value, Inbox<T>& inbox) {
  const auto deadline = std::chrono::steady_clock::now() + kDdsTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    writer.write(value);
    if (inbox.wait_for(1, std::chrono::milliseconds(100))) return true;
  }
  return false;
}

}  // namespace cosim::test

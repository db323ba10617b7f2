#pragma once
// The listener thread of one in-process Transport (as a DDS participant has one): every sample
// and liveliness change for the Transport's readers is queued here and delivered on this
// thread, never on the writer's. The runtime writes while holding its own mutex, and a reader's
// callback takes another participant's mutex: delivered synchronously, two participants writing
// to each other would deadlock.
//
// Order: one FIFO per Transport, so what one writer sends one reader arrives in the order it
// was written (and, while no history overflows, in write order across the Transport's readers).
// KEEP_LAST: a reader holds at most `depth` undelivered samples of each writer; one more drops
// the oldest, as a DDS reader's history of that depth would. The sample itself sits in the
// reader's history and the queue holds one "deliver the oldest of this writer" item per sample
// there, so a writer faster than the delivery thread neither grows the queue without bound nor
// starves the reader behind a run of samples that are only to be dropped.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

namespace cosim::detail {

class InprocEndpoint;

// A sample as written: one immutable copy of the plain value, shared by every reader.
using InprocSample = std::shared_ptr<const void>;

class InprocDelivery {
 public:
  InprocDelivery();
  // Joins the thread (delivering nothing more); when the last owner lets go on the thread
  // itself (a reader destroyed in a callback), the thread is detached and ends on its own: it
  // shares the queue's state, so nothing it touches is freed under it.
  ~InprocDelivery();
  InprocDelivery(const InprocDelivery&) = delete;
  InprocDelivery& operator=(const InprocDelivery&) = delete;

  // `depth` is the reader's KEEP_LAST depth. Never calls back: the caller may hold any lock.
  void post_sample(std::shared_ptr<InprocEndpoint> reader, std::uint64_t writer,
                   InprocSample sample, std::int32_t depth);
  void post_alive(std::shared_ptr<InprocEndpoint> reader, int alive_writers);
  // Items waiting for the thread (the bound on it is what a test checks).
  std::size_t queued() const;

 private:
  struct Item {
    std::shared_ptr<InprocEndpoint> reader;
    std::uint64_t writer = 0;
    bool sample = false;  // false: a liveliness change
    int alive = 0;
  };
  struct Queue {
    mutable std::mutex mu;
    std::condition_variable cv;
    std::deque<Item> items;
    bool stop = false;
  };
  static void loop(const std::shared_ptr<Queue>& q);

  std::shared_ptr<Queue> queue_;
  std::thread thread_;
};

}  // namespace cosim::detail

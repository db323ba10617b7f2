#include "inproc/inproc_delivery.hpp"

#include <algorithm>

#include "inproc/inproc_endpoint.hpp"

namespace cosim::detail {

InprocDelivery::InprocDelivery()
    : queue_(std::make_shared<Queue>()), thread_([q = queue_] { loop(q); }) {}

InprocDelivery::~InprocDelivery() {
  {
    std::lock_guard lock(queue_->mu);
    queue_->stop = true;
  }
  queue_->cv.notify_all();
  if (thread_.get_id() == std::this_thread::get_id())
    thread_.detach();
  else
    thread_.join();
}

void InprocDelivery::post_sample(std::shared_ptr<InprocEndpoint> reader, std::uint64_t writer,
                                 InprocSample sample, std::int32_t depth) {
  {
    std::lock_guard lock(queue_->mu);
    auto& history = reader->history_[writer];
    history.push_back(std::move(sample));
    // The reader's history is full: the oldest undelivered sample of this writer goes, and the
    // item queued for it delivers the next one instead.
    if (std::ssize(history) > std::max<std::int32_t>(depth, 1)) {
      history.pop_front();
      return;
    }
    queue_->items.push_back(Item{std::move(reader), writer, true, 0});
  }
  queue_->cv.notify_one();
}

void InprocDelivery::post_alive(std::shared_ptr<InprocEndpoint> reader, int alive_writers) {
  {
    std::lock_guard lock(queue_->mu);
    queue_->items.push_back(Item{std::move(reader), 0, false, alive_writers});
  }
  queue_->cv.notify_one();
}

std::size_t InprocDelivery::queued() const {
  std::lock_guard lock(queue_->mu);
  return queue_->items.size();
}

void InprocDelivery::loop(const std::shared_ptr<Queue>& q) {
  std::unique_lock lock(q->mu);
  for (;;) {
    q->cv.wait(lock, [&] { return q->stop || !q->items.empty(); });
    if (q->stop) {
      // Undelivered items go here, outside the lock (they may hold the last reference to an
      // endpoint, whose callbacks may own anything).
      std::deque<Item> rest = std::move(q->items);
      lock.unlock();
      return;
    }
    Item item = std::move(q->items.front());
    q->items.pop_front();
    InprocSample sample;
    if (item.sample) {
      auto it = item.reader->history_.find(item.writer);
      sample = std::move(it->second.front());
      it->second.pop_front();
      if (it->second.empty()) item.reader->history_.erase(it);
    }
    lock.unlock();
    if (sample)
      item.reader->deliver_sample(sample.get());
    else
      item.reader->deliver_alive(item.alive);
    sample.reset();  // the last reference to an endpoint or sample goes outside the lock
    item = Item{};
    lock.lock();
  }
}

}  // namespace cosim::detail

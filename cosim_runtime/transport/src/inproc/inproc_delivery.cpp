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
    auto& b = reader->backlog_[writer];
    ++b.queued;
    // The reader's history is full: the oldest undelivered sample of this writer goes.
    if (b.queued - b.dropped > std::max<std::int32_t>(depth, 1)) ++b.dropped;
    queue_->items.push_back(Item{std::move(reader), writer, std::move(sample), 0});
  }
  queue_->cv.notify_one();
}

void InprocDelivery::post_alive(std::shared_ptr<InprocEndpoint> reader, int alive_writers) {
  {
    std::lock_guard lock(queue_->mu);
    queue_->items.push_back(Item{std::move(reader), 0, nullptr, alive_writers});
  }
  queue_->cv.notify_one();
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
    bool drop = false;
    if (item.sample) {
      // FIFO per writer and reader: the item delivered now is the oldest one queued of its
      // writer, so it is the one a full history dropped.
      auto it = item.reader->backlog_.find(item.writer);
      --it->second.queued;
      if (it->second.dropped > 0) {
        --it->second.dropped;
        drop = true;
      }
      if (it->second.queued == 0) item.reader->backlog_.erase(it);
    }
    lock.unlock();
    if (!drop) {
      if (item.sample)
        item.reader->deliver_sample(item.sample.get());
      else
        item.reader->deliver_alive(item.alive);
    }
    item = Item{};  // the last reference to an endpoint or sample goes outside the lock
    lock.lock();
  }
}

}  // namespace cosim::detail

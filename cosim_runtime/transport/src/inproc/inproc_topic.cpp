#include "inproc/inproc_topic.hpp"

#include <algorithm>
#include <optional>

#include "inproc/inproc_endpoint.hpp"

namespace cosim::detail {

int InprocTopic::matched_writers_locked(const ReaderState& r) const {
  return static_cast<int>(std::count_if(writers_.begin(), writers_.end(),
                                        [&](const WriterState& w) { return matches(w, r); }));
}

std::uint64_t InprocTopic::add_writer(const TopicQos& qos) {
  std::lock_guard lock(mu_);
  const std::uint64_t id = next_id_++;
  writers_.push_back(WriterState{id, qos, {}});
  for (const auto& r : readers_)
    if (matches(writers_.back(), r)) r.delivery->post_alive(r.endpoint, matched_writers_locked(r));
  return id;
}

void InprocTopic::remove_writer(std::uint64_t id) {
  std::lock_guard lock(mu_);
  auto it = std::find_if(writers_.begin(), writers_.end(),
                         [&](const WriterState& w) { return w.id == id; });
  if (it == writers_.end()) return;
  const WriterState gone = std::move(*it);
  writers_.erase(it);
  // Samples already queued for a reader stay there (they are in its history, as in DDS).
  for (const auto& r : readers_)
    if (matches(gone, r)) r.delivery->post_alive(r.endpoint, matched_writers_locked(r));
}

void InprocTopic::publish(std::uint64_t writer, InprocSample sample) {
  std::lock_guard lock(mu_);
  auto w = std::find_if(writers_.begin(), writers_.end(),
                        [&](const WriterState& s) { return s.id == writer; });
  if (w == writers_.end()) return;
  for (const auto& r : readers_)
    if (matches(*w, r)) r.delivery->post_sample(r.endpoint, writer, sample, r.qos.depth);
  if (w->qos.transient_local) {
    w->history.push_back(std::move(sample));
    while (static_cast<std::int32_t>(w->history.size()) > std::max<std::int32_t>(w->qos.depth, 1))
      w->history.pop_front();
  }
}

int InprocTopic::matched_readers(std::uint64_t writer) const {
  std::lock_guard lock(mu_);
  auto w = std::find_if(writers_.begin(), writers_.end(),
                        [&](const WriterState& s) { return s.id == writer; });
  if (w == writers_.end()) return 0;
  return static_cast<int>(std::count_if(readers_.begin(), readers_.end(),
                                        [&](const ReaderState& r) { return matches(*w, r); }));
}

std::uint64_t InprocTopic::add_reader(const TopicQos& qos, std::shared_ptr<InprocEndpoint> endpoint,
                                      std::shared_ptr<InprocDelivery> delivery) {
  std::lock_guard lock(mu_);
  const std::uint64_t id = next_id_++;
  readers_.push_back(ReaderState{id, qos, std::move(endpoint), std::move(delivery)});
  const ReaderState& r = readers_.back();
  if (const int alive = matched_writers_locked(r); alive > 0)
    r.delivery->post_alive(r.endpoint, alive);
  if (r.qos.transient_local)
    for (const auto& w : writers_)
      if (matches(w, r))
        for (const auto& s : w.history) r.delivery->post_sample(r.endpoint, w.id, s, r.qos.depth);
  return id;
}

void InprocTopic::remove_reader(std::uint64_t id) {
  std::optional<ReaderState> gone;  // released outside the lock: it may own the last
                                    // reference to a delivery thread, which joins
  {
    std::lock_guard lock(mu_);
    auto it = std::find_if(readers_.begin(), readers_.end(),
                           [&](const ReaderState& r) { return r.id == id; });
    if (it == readers_.end()) return;
    gone = std::move(*it);
    readers_.erase(it);
  }
}

int InprocTopic::matched_writers(std::uint64_t reader) const {
  std::lock_guard lock(mu_);
  auto r = std::find_if(readers_.begin(), readers_.end(),
                        [&](const ReaderState& s) { return s.id == reader; });
  return r == readers_.end() ? 0 : matched_writers_locked(*r);
}

}  // namespace cosim::detail

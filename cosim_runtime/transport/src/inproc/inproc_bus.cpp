#include "inproc/inproc_bus.hpp"

#include <stdexcept>
#include <utility>

namespace cosim::detail {

std::shared_ptr<InprocBus> InprocBus::attach(std::uint32_t domain, const std::string& partition) {
  static std::mutex mu;
  static std::map<std::pair<std::uint32_t, std::string>, std::weak_ptr<InprocBus>> buses;
  std::lock_guard lock(mu);
  auto& slot = buses[{domain, partition}];
  if (auto bus = slot.lock()) return bus;
  auto bus = std::make_shared<InprocBus>();
  slot = bus;
  // Buses of ended runs leave expired entries: drop them, so a long sweep does not grow this.
  for (auto it = buses.begin(); it != buses.end();)
    it = it->second.expired() ? buses.erase(it) : std::next(it);
  return bus;
}

InprocTopic& InprocBus::topic(const std::string& name, TypeId type) {
  std::lock_guard lock(mu_);
  auto& t = topics_[name];
  if (!t) t = std::make_unique<InprocTopic>(name, type);
  if (t->type() != type)
    throw std::invalid_argument("topic '" + name + "' has type " +
                                std::to_string(static_cast<int>(t->type())) + ", not type " +
                                std::to_string(static_cast<int>(type)));
  return *t;
}

}  // namespace cosim::detail

#pragma once
// What the in-process Transports of one (domain, partition) share, as DDS participants share a
// domain and partition: the topics by name. Transports of another partition or domain get
// another bus and never see these topics. The bus lives as long as a Transport, writer or
// reader of it does.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cosim/transport/transport.hpp"
#include "inproc/inproc_topic.hpp"

namespace cosim::detail {

class InprocBus {
 public:
  // The bus of (domain, partition) in this process, created on first use.
  static std::shared_ptr<InprocBus> attach(std::uint32_t domain, const std::string& partition);

  // The topic `name`, created with `type` on first use. A topic has one type: another one
  // throws std::invalid_argument naming both (as creating it on a DDS participant fails).
  InprocTopic& topic(const std::string& name, TypeId type);

 private:
  std::mutex mu_;
  std::map<std::string, std::unique_ptr<InprocTopic>> topics_;  // nodes stay put
};

}  // namespace cosim::detail

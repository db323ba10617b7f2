#pragma once
// A Cyclone DDS participant with a writer and a reader per call, in this process: the bytes
// of the serialized sample the reader takes (its serdata, which for a local reader is the
// writer's own). In a translation unit of its own: Cyclone's ddsi headers define macros
// (PID_*) that break Fast DDS's headers.
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/transport/transport.hpp"

namespace cosim::test {

class CycloneLoop {
 public:
  CycloneLoop();
  ~CycloneLoop();
  CycloneLoop(const CycloneLoop&) = delete;
  CycloneLoop& operator=(const CycloneLoop&) = delete;
  bool ok() const { return participant_ > 0; }
  // Defined for every data type's Stamped<T>.
  template <class T>
  std::vector<std::uint8_t> bytes(const T& plain, const std::string& topic_name);

 private:
  std::int32_t participant_ = -1;
};

}  // namespace cosim::test

#pragma once
#include <string>

#include "cosim/sim_time.hpp"

namespace cosim {

// Every data sample carries the step it belongs to and the participant that wrote it, so a
// reader takes exactly the step it needs and a consumer can accept a role's samples only from
// the roster's active instance (shadow outputs of standbys are marked, and ignored by consumers).
struct SampleHeader {
  StepIndex step = 0;
  std::string source;  // participant name, at most 63 characters on the wire
  bool shadow = false;
};

// A typed value stamped with its header: what data topics carry.
template <class T>
struct Stamped {
  SampleHeader header;
  T value;
};

}  // namespace cosim

#pragma once
// The `cosim run` words for where the runs of a sweep, study or bench put their participants: a
// DDS vendor (`--dds fast|cyclone|mixed`, processes) or `inproc` (`--inproc`, threads of one
// process per run, no DDS).
#include <string>

namespace cosim {

inline std::string placement_flags(const std::string& dds) {
  return dds == "inproc" ? "--inproc" : "--dds " + dds;
}

}  // namespace cosim

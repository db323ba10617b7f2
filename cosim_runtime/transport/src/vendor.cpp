#include <stdexcept>
#include <string>

#include "cosim/transport/transport.hpp"

namespace cosim {

const char* to_string(Vendor v) {
  switch (v) {
    case Vendor::fast:
      return "fast";
    case Vendor::cyclone:
      return "cyclone";
    case Vendor::inproc:
      return "inproc";
  }
  return "unknown";
}

Vendor parse_vendor(const std::string& s) {
  if (s == "fast") return Vendor::fast;
  if (s == "cyclone") return Vendor::cyclone;
  if (s == "inproc") return Vendor::inproc;
  throw std::invalid_argument("unknown DDS vendor '" + s + "' (expected fast, cyclone or inproc)");
}

}  // namespace cosim

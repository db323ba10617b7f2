#include <stdexcept>
#include <string>

#include "cosim/transport/transport.hpp"
#include "cyclone/cyclone_transport.hpp"
#include "fastdds/fastdds_transport.hpp"
#include "inproc/inproc_transport.hpp"

namespace cosim {

std::unique_ptr<Transport> make_transport(Vendor vendor, const TransportOptions& options) {
  try {
    switch (vendor) {
      case Vendor::fast:
        return std::make_unique<detail::FastDdsTransport>(options);
      case Vendor::cyclone:
        return std::make_unique<detail::CycloneTransport>(options);
      case Vendor::inproc:
        return std::make_unique<detail::InprocTransport>(options);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("cannot create the ") + to_string(vendor) +
                             (vendor == Vendor::inproc ? " transport: " : " DDS transport: ") +
                             e.what());
  }
  throw std::runtime_error("unknown DDS vendor " + std::to_string(static_cast<int>(vendor)));
}

}  // namespace cosim

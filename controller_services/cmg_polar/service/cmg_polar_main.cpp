// cmg_polar: the cmg_polar service (cmg_polar_service.cpp) as a process of its own.
#include "cosim/core/service_main.hpp"
#include "cosim/service_registry/service_entries.hpp"

int main(int argc, char** argv) {
  return cosim::service_main(argc, argv, cosim::services::cmg_polar());
}

// cmg_outer_gimbal: the cmg_outer_gimbal service (cmg_outer_gimbal_service.cpp) as a process of its
// own.
#include "cosim/core/service_main.hpp"
#include "cosim/service_registry/service_entries.hpp"

int main(int argc, char** argv) {
  return cosim::service_main(argc, argv, cosim::services::cmg_outer_gimbal());
}

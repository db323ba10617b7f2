// cmg_actuator: passes CMG commands on, delayed by delay_steps steps (the actuator delay of
// NASA CR-66904 section IV-F).
#include "cosim/core/service_main.hpp"
#include "delay_channel_service.hpp"

int main(int argc, char** argv) {
  return cosim::service_main(
      argc, argv, "cmg_actuator", "cmg_actuator: CMG command -> command, delayed by delay_steps",
      [](cosim::ParticipantRuntime& rt) {
        cosim::configure_delay_channel<cosim::CmgCommand, cosim::CmgCommand>(
            rt, "command", "command", [](const cosim::CmgCommand& u) { return u; });
      });
}

// tendon_constant_current: a controller that holds constant motor currents [I1, I2, I3, I4]
// (A) for the whole run: the input of the memo's Table 2-1 (0, 4, 0, 4 A).
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& tendon_constant_current() {
  static const ServiceEntry entry{
      "tendon_constant_current",
      "tendon_constant_current: constant tendon motor currents (Table 2-1 input)",
      [](cosim::ParticipantRuntime& rt) {
        std::vector<double> i = rt.settings().get_double_list("currents");
        if (i.empty()) i = {0.0, 4.0, 0.0, 4.0};
        if (i.size() != 4)
          rt.settings().fail("currents", "must list 4 currents [I1, I2, I3, I4] (A), got " +
                                             std::to_string(i.size()));
        const cosim::TendonArmCommand u{i[0], i[1], i[2], i[3]};
        auto& out = rt.output<cosim::TendonArmCommand>("command");
        rt.on_outputs([u, &out](const cosim::StepContext& ctx) { out.publish(ctx, u); });
      }};
  return entry;
}

}  // namespace cosim::services

// cmg_time_energy: the time + energy law of NASA CR-66904 section IV-E: the switching curves of
// the time-optimal law with a dead zone whose width grows with the weighting k_bar.
#include "cmg_law_service.hpp"
#include "cmg_time_energy_law.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& cmg_time_energy() {
  static const ServiceEntry entry{"cmg_time_energy",
                                  "cmg_time_energy: CMG time + energy law (IV-E), dead zone",
                                  [](cosim::ParticipantRuntime& rt) {
                                    cosim::CmgTimeEnergyLawParameters p;
                                    p.base.alpha = rt.settings().get_double("alpha", p.base.alpha);
                                    p.k_bar = rt.settings().get_double("k_bar", p.k_bar);
                                    if (p.base.alpha <= 0)
                                      rt.settings().fail("alpha", "must be > 0 (rad/s)");
                                    if (p.k_bar < 0)
                                      rt.settings().fail("k_bar", "must be >= 0 (s/(ft-lb))");
                                    cosim::configure_cmg_law(rt, cosim::CmgTimeEnergyLaw(p));
                                  }};
  return entry;
}

}  // namespace cosim::services

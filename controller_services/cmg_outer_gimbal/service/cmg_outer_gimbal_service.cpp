// cmg_outer_gimbal: the outer-gimbal z-axis bang-bang law of NASA CR-66904 section IV-C,
// u3 = -beta sgn[x5 + x6|x6|/(2 delta)], delta = I beta / I_z, with u1 = u2 = 0.
#include "cmg_law_service.hpp"
#include "cmg_outer_gimbal_law.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& cmg_outer_gimbal() {
  static const ServiceEntry entry{"cmg_outer_gimbal",
                                  "cmg_outer_gimbal: CMG outer-gimbal z-axis law (IV-C)",
                                  [](cosim::ParticipantRuntime& rt) {
                                    cosim::CmgOuterGimbalLawParameters p;
                                    p.beta = rt.settings().get_double("beta", p.beta);
                                    if (p.beta <= 0)
                                      rt.settings().fail("beta", "must be > 0 (rad/s^2)");
                                    cosim::configure_cmg_law(rt, cosim::CmgOuterGimbalLaw(p));
                                  }};
  return entry;
}

}  // namespace cosim::services

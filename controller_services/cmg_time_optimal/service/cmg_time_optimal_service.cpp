// cmg_time_optimal: the suboptimal time-optimal law of NASA CR-66904, eqs. (38)-(41) with (26)
// and (27), as a lock-step participant: command of step k from the measurement of step k.
#include "cmg_law_service.hpp"
#include "cmg_time_optimal_law.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& cmg_time_optimal() {
  static const ServiceEntry entry{
      "cmg_time_optimal", "cmg_time_optimal: CMG time-optimal law, eqs. (38)-(41)",
      [](cosim::ParticipantRuntime& rt) {
        const cosim::Settings& s = rt.settings();
        cosim::CmgTimeOptimalLawParameters p;
        p.alpha = s.get_double("alpha", p.alpha);
        if (p.alpha <= 0) s.fail("alpha", "must be > 0 (rad/s)");
        const std::string den = s.get_string("denominator", "derived");
        if (den == "as_printed")
          p.denominator = cosim::SwitchingDenominator::kAsPrinted;
        else if (den != "derived")
          s.fail("denominator", "must be derived or as_printed, got '" + den + "'");
        cosim::configure_cmg_law(rt, cosim::CmgTimeOptimalLaw(p));
      }};
  return entry;
}

}  // namespace cosim::services

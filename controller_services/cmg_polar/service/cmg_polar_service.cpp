// cmg_polar: the polar-coordinate feedback law of NASA CR-66904 section IV-G and its appendix
// (Table A-2 in general, Table A-1 for the reduced system), square or circular control region.
#include "cmg_law_service.hpp"
#include "cmg_polar_law.hpp"
#include "cosim/service_registry/service_entries.hpp"

namespace cosim::services {

const ServiceEntry& cmg_polar() {
  static const ServiceEntry entry{
      "cmg_polar", "cmg_polar: CMG polar-coordinate law (IV-G, tables A-1/A-2)",
      [](cosim::ParticipantRuntime& rt) {
        const cosim::Settings& s = rt.settings();
        cosim::CmgPolarLawParameters p;
        p.table.alpha = s.get_double("alpha", p.table.alpha);
        if (p.table.alpha <= 0) s.fail("alpha", "must be > 0 (rad/s)");
        const std::string region = s.get_string("region", "square");
        if (region == "circular")
          p.table.region = cosim::PolarControlRegion::kCircular;
        else if (region != "square")
          s.fail("region", "must be square or circular, got '" + region + "'");
        const std::string table = s.get_string("table", "general");
        if (table == "reduced")
          p.which = cosim::PolarTable::kReduced;
        else if (table != "general")
          s.fail("table",
                 "must be general (Table A-2) or reduced (Table A-1), got '" + table + "'");
        cosim::configure_cmg_law(rt, cosim::CmgPolarLaw(p));
      }};
  return entry;
}

}  // namespace cosim::services

#include "cosim/core/sample_lags.hpp"

#include <algorithm>

#include "cosim/core/service_catalog.hpp"

namespace cosim {

std::vector<SimTimeNs> requested_sample_lags(const Scenario& sc, const std::string& producer,
                                             const std::string& port) {
  // Instances of a role share the role's topics: a consumer wired to any of them reads this
  // producer's samples.
  const std::string owner = sc.topic_owner(producer);
  std::vector<SimTimeNs> lags;
  for (const auto& p : sc.participants) {
    const ServiceSpec* svc = find_service(p.service);
    if (!svc || !svc->sample_lags) continue;
    for (const auto& w : p.inputs) {
      if (w.port != port || sc.topic_owner(w.source) != owner) continue;
      for (SimTimeNs lag : svc->sample_lags(p.settings, w.input, sc))
        if (lag > 0 && lag < sc.step_ns) lags.push_back(lag);
    }
  }
  std::sort(lags.begin(), lags.end());
  lags.erase(std::unique(lags.begin(), lags.end()), lags.end());
  return lags;
}

}  // namespace cosim

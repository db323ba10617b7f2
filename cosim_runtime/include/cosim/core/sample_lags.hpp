#pragma once
// Which sub-step values a producer sends with its samples (SampleHeader parts): the union of
// what the consumers of one output port ask for (ServiceSpec::sample_lags). Every participant
// computes it from the same scenario, so producer and consumers agree without a message.
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"
#include "cosim/sim_time.hpp"

namespace cosim {

// The lags (ns, each in (0, step), sorted, no duplicates) that consumers of `producer.port`
// need: its sample of step k should carry the value at t_k - lag for each.
std::vector<SimTimeNs> requested_sample_lags(const Scenario& sc, const std::string& producer,
                                             const std::string& port);

}  // namespace cosim

#pragma once
// The settings that the tendon-arm controller services (tendon_two_phase, tendon_planner,
// tendon_plan_executor) read alike, with the same defaults and the same one-line errors.
#include <string_view>

#include "cosim/core/settings.hpp"
#include "tendon_lqr_design.hpp"
#include "time_optimal_planner.hpp"

namespace cosim {

// `u_max` (A, default 4.4, eq. 3.16); fails unless > 0.
double tendon_u_max_from(const Settings& s);
// `k` (A, the sum of the steady-state currents, eq. 5.14) and `rho` (R = rho I); both > 0.
TendonLqrOptions tendon_lqr_options_from(const Settings& s);
// `planner`: fast (default) | memo. A service that knows more values of `planner` (and reads
// them before) names them in `also_known` (", table") for the error.
PlannerMethod tendon_planner_method_from(const Settings& s, std::string_view also_known = {});

}  // namespace cosim

#include "tendon_controller_settings.hpp"

#include <string>

namespace cosim {

double tendon_u_max_from(const Settings& s) {
  const double u_max = s.get_double("u_max", 4.4);
  if (u_max <= 0) s.fail("u_max", "must be > 0 (A)");
  return u_max;
}

TendonLqrOptions tendon_lqr_options_from(const Settings& s) {
  TendonLqrOptions lqr;
  lqr.k = s.get_double("k", lqr.k);
  if (lqr.k <= 0) s.fail("k", "must be > 0 (A, the sum of the steady-state currents, eq. 5.14)");
  lqr.rho = s.get_double("rho", lqr.rho);
  if (lqr.rho <= 0) s.fail("rho", "must be > 0");
  return lqr;
}

PlannerMethod tendon_planner_method_from(const Settings& s, std::string_view also_known) {
  const std::string method = s.get_string("planner", "fast");
  if (method == "fast") return PlannerMethod::kFast;
  if (method == "memo") return PlannerMethod::kMemoConjugateGradient;
  s.fail("planner", "unknown planner method '" + method + "' (known: fast, memo" +
                        std::string(also_known) + ")");
}

}  // namespace cosim

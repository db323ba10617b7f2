#include "plan_message.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim {
namespace {

// G (4 x 6) in the message's row-major order G_r_c.
#define COSIM_PLAN_G_CELLS(X)                                                                   \
  X(0, 0, G_1_1)                                                                                \
  X(0, 1, G_1_2)                                                                                \
  X(0, 2, G_1_3) X(0, 3, G_1_4) X(0, 4, G_1_5) X(0, 5, G_1_6) X(1, 0, G_2_1) X(1, 1, G_2_2)     \
      X(1, 2, G_2_3) X(1, 3, G_2_4) X(1, 4, G_2_5) X(1, 5, G_2_6) X(2, 0, G_3_1) X(2, 1, G_3_2) \
          X(2, 2, G_3_3) X(2, 3, G_3_4) X(2, 4, G_3_5) X(2, 5, G_3_6) X(3, 0, G_4_1)            \
              X(3, 1, G_4_2) X(3, 2, G_4_3) X(3, 3, G_4_4) X(3, 4, G_4_5) X(3, 5, G_4_6)

}  // namespace

TendonPlan to_message(const TwoPhasePlan& plan, const PlanStamp& stamp) {
  const std::size_t cells = plan.profile.cells.size();
  if (cells > kMaxPlanCells)
    throw std::length_error("a plan of " + std::to_string(cells) + " cells (t_f = " +
                            std::to_string(plan.profile.t_f()) + " s) is longer than the " +
                            std::to_string(kMaxPlanCells) + " cells a TendonPlan carries");
  TendonPlan m;
  m.plan_id = static_cast<double>(stamp.plan_id);
  m.target_id = static_cast<double>(stamp.target_id);
  m.request_step = static_cast<double>(stamp.request_step);
  m.start_step = static_cast<double>(stamp.start_step);
  m.theta = plan.target.theta;
  m.phi = plan.target.phi;
  m.psi = plan.target.psi;
  m.dt = plan.profile.dt;
  m.cells = static_cast<double>(cells);
  m.t_f = plan.profile.t_f();
  m.u_f1 = plan.u_f.I1;
  m.u_f2 = plan.u_f.I2;
  m.u_f3 = plan.u_f.I3;
  m.u_f4 = plan.u_f.I4;
#define COSIM_PLAN_G_TO(r, c, f) m.f = plan.G(r, c);
  COSIM_PLAN_G_CELLS(COSIM_PLAN_G_TO)
#undef COSIM_PLAN_G_TO
  m.currents.reserve(4 * cells);
  for (const TendonCommand& u : plan.profile.cells)
    m.currents.insert(m.currents.end(), {u.I1, u.I2, u.I3, u.I4});
  return m;
}

TwoPhasePlan from_message(const TendonPlan& m) {
  const double cells = m.cells;
  if (!(cells >= 0) || cells != std::floor(cells) || cells > static_cast<double>(kMaxPlanCells))
    throw std::invalid_argument("plan " + std::to_string(m.plan_id) + ": cell count " +
                                std::to_string(cells) + " is not a whole number in 0.." +
                                std::to_string(kMaxPlanCells));
  if (m.currents.size() != 4 * static_cast<std::size_t>(cells))
    throw std::invalid_argument(
        "plan " + std::to_string(m.plan_id) + ": " + std::to_string(m.currents.size()) +
        " currents for " + std::to_string(static_cast<std::size_t>(cells)) + " cells (4 per cell)");
  if (!(m.dt > 0) || !std::isfinite(m.dt))
    throw std::invalid_argument("plan " + std::to_string(m.plan_id) + ": cell length " +
                                std::to_string(m.dt) + " s is not positive");
  auto finite = [&m](double v, const char* what) {
    if (!std::isfinite(v))
      throw std::invalid_argument("plan " + std::to_string(m.plan_id) + ": " + what +
                                  " is not finite");
  };
#define COSIM_PLAN_FIELD_FINITE(f) finite(m.f, #f);
  COSIM_TENDON_PLAN_FIXED_FIELDS(COSIM_PLAN_FIELD_FINITE)
#undef COSIM_PLAN_FIELD_FINITE
  for (double v : m.currents) finite(v, "an open-loop current");
  TwoPhasePlan p;
  p.target = {m.theta, m.phi, m.psi};
  p.profile_target = {m.theta, m.phi, 0.0};
  p.profile.dt = m.dt;
  p.profile.cells.reserve(static_cast<std::size_t>(cells));
  for (std::size_t c = 0; 4 * c + 3 < m.currents.size(); ++c)
    p.profile.cells.push_back(
        {m.currents[4 * c], m.currents[4 * c + 1], m.currents[4 * c + 2], m.currents[4 * c + 3]});
  p.u_f = {m.u_f1, m.u_f2, m.u_f3, m.u_f4};
#define COSIM_PLAN_G_FROM(r, c, f) p.G(r, c) = m.f;
  COSIM_PLAN_G_CELLS(COSIM_PLAN_G_FROM)
#undef COSIM_PLAN_G_FROM
  p.source = "received plan " + std::to_string(static_cast<std::int64_t>(m.plan_id));
  return p;
}

PlanStamp stamp_of(const TendonPlan& m) {
  return {static_cast<std::int64_t>(m.plan_id), static_cast<std::int64_t>(m.target_id),
          static_cast<StepIndex>(m.request_step), static_cast<StepIndex>(m.start_step)};
}

}  // namespace cosim

#include "table_plan_source.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "full_tendon_model.hpp"

namespace cosim {

TablePlanSource::TablePlanSource(TrajectoryTable trajectories, GainTable gains,
                                 TendonParameters parameters)
    : trajectories_(std::move(trajectories)),
      gains_(std::move(gains)),
      parameters_(std::move(parameters)) {
  if (!(trajectories_.partition() == gains_.partition()))
    throw std::invalid_argument(
        "the trajectory table's partition (" + trajectories_.partition().to_string() +
        ") differs from the gain table's (" + gains_.partition().to_string() + ")");
}

TablePlanSource TablePlanSource::build(const WorkspacePartition& partition,
                                       const PlannerOptions& planner,
                                       const GainTableOptions& gains) {
  return TablePlanSource(TrajectoryTable::build(partition, planner),
                         GainTable::build(FullTendonModel{planner.parameters}, partition, gains),
                         planner.parameters);
}

TwoPhasePlan TablePlanSource::plan_from(const TendonState& x0,
                                        const TendonJointSetpoint& target) const {
  const double largest =
      std::max({std::abs(x0.theta), std::abs(x0.phi), std::abs(x0.psi), std::abs(x0.theta_dot),
                std::abs(x0.phi_dot), std::abs(x0.psi_dot)});
  if (!(largest <= kRestTolerance)) {
    char what[300];
    std::snprintf(what, sizeof(what),
                  "the memo's tables hold moves from upright rest only, and the arm is at theta "
                  "= %.4f, phi = %.4f, psi = %.4f rad, rates %.4f, %.4f, %.4f rad/s (rest: all "
                  "within %g)",
                  x0.theta, x0.phi, x0.psi, x0.theta_dot, x0.phi_dot, x0.psi_dot, kRestTolerance);
    throw std::invalid_argument(what);
  }
  return plan(target);
}

TwoPhasePlan TablePlanSource::plan(const TendonJointSetpoint& target) const {
  require_in_working_space(target);
  const auto t0 = std::chrono::steady_clock::now();
  TrajectoryLookup tl;
  try {
    tl = trajectories_.lookup_detail(target.theta, target.phi);
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(std::string("target outside the trajectory table: ") + e.what());
  }
  GainLookup gl;
  try {
    gl = gains_.lookup(FullTendonModel{parameters_}, target);  // u_f at the exact target
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("no regulator for this target (chapter 5): ") +
                                e.what());
  }
  TwoPhasePlan p;
  p.target = target;
  p.profile_target = {tl.profile.theta_f, tl.profile.phi_f, 0.0};
  p.profile.dt = tl.profile.dt;
  for (const PlanVec& u : sample_profile(tl.profile))
    p.profile.cells.push_back({u[0], u[1], u[2], u[3]});
  p.u_f = {gl.u_f[0], gl.u_f[1], gl.u_f[2], gl.u_f[3]};
  p.G = gl.G;
  p.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const WorkspaceRegion r = trajectories_.partition().region(tl.region);
  constexpr double kDeg = std::numbers::pi / 180.0;
  char src[300];
  std::snprintf(src, sizeof(src),
                "table: region %d (centre alpha %.0f, beta %.0f deg) from region %d%s%s, gains "
                "from region %d%s",
                tl.region, r.center.alpha / kDeg, r.center.beta / kDeg, tl.source_region,
                tl.exchanged_12 ? " u1<->u2" : "", tl.exchanged_34 ? " u3<->u4" : "",
                gl.source_region, gl.reflected ? " (quadrant rule)" : "");
  p.source = src;
  return p;
}

}  // namespace cosim

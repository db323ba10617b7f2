#include "trajectory_table.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace cosim {
namespace {

constexpr double kEps = 1e-12;

bool first_quadrant(const TendonJointSetpoint& c) { return c.theta >= -kEps && c.phi >= -kEps; }

nlohmann::json pair_json(const StraightLinePairProfile& p) {
  return {{"h1", p.h1}, {"h2", p.h2}, {"t1", p.t1}, {"t2", p.t2}, {"t3", p.t3}};
}

StraightLinePairProfile pair_from_json(const nlohmann::json& j) {
  StraightLinePairProfile p;
  p.h1 = j.at("h1").get<double>();
  p.h2 = j.at("h2").get<double>();
  p.t1 = j.at("t1").get<int>();
  p.t2 = j.at("t2").get<int>();
  p.t3 = j.at("t3").get<int>();
  return p;
}

void check_pair(const StraightLinePairProfile& p, int steps, double u_max) {
  if (!(0 <= p.t1 && p.t1 <= p.t2 && p.t2 <= p.t3 && p.t3 <= steps) ||
      !(std::abs(p.h1) <= u_max + 1e-9) || !(std::abs(p.h2) <= u_max + 1e-9)) {
    throw std::invalid_argument(
        "trajectory table: a pair needs 0 <= t1 <= t2 <= t3 <= steps and |h| <= u_max");
  }
}

}  // namespace

TrajectoryTable::TrajectoryTable(WorkspacePartition partition,
                                 std::vector<TrajectoryTableEntry> entries)
    : partition_(std::move(partition)), entries_(std::move(entries)) {
  std::sort(entries_.begin(), entries_.end(),
            [](const auto& a, const auto& b) { return a.region < b.region; });
  std::vector<int> have;
  for (const auto& e : entries_) have.push_back(e.region);
  if (have != planned_regions(partition_)) {
    throw std::invalid_argument(
        "trajectory table: entries must be exactly the first-quadrant regions of the partition");
  }
}

std::vector<int> TrajectoryTable::planned_regions(const WorkspacePartition& partition) {
  std::vector<int> out;
  for (int i = 0; i < partition.region_count(); ++i) {
    if (first_quadrant(partition.region(i).center_joint)) out.push_back(i);
  }
  return out;
}

TrajectoryTable TrajectoryTable::build(const WorkspacePartition& partition,
                                       const PlannerOptions& options, const Progress& progress) {
  const std::vector<int> regions = planned_regions(partition);
  std::vector<TrajectoryTableEntry> entries;
  for (int r : regions) {
    const WorkspaceRegion g = partition.region(r);
    TrajectoryTableEntry e;
    e.region = r;
    e.profile.dt = options.dt;
    e.profile.u_max = options.u_max;
    e.profile.theta_f = g.center_joint.theta;
    e.profile.phi_f = g.center_joint.phi;
    if (g.center.alpha == 0.0) {
      e.reached = true;  // upright: nothing to move, steps = 0
    } else {
      const PlanResult plan = plan_time_optimal(g.center_joint.theta, g.center_joint.phi, options);
      e.profile = refine_profile_levels(fit_straight_line_profile(plan), options.parameters,
                                        options.substeps);
      e.reached = plan.reached;
      e.fit = profile_fit_error(e.profile, plan.controls);
    }
    entries.push_back(e);
    if (progress) progress(static_cast<int>(entries.size()), static_cast<int>(regions.size()), e);
  }
  return TrajectoryTable(partition, std::move(entries));
}

nlohmann::json TrajectoryTable::to_json() const {
  nlohmann::json j;
  j["format"] = "cosim.tendon.trajectory_table";
  j["version"] = 1;
  j["partition"] = partition_.to_string();
  const double dt = entries_.empty() ? 0.005 : entries_.front().profile.dt;
  const double u_max = entries_.empty() ? 4.4 : entries_.front().profile.u_max;
  j["dt"] = dt;
  j["u_max"] = u_max;
  nlohmann::json arr = nlohmann::json::array();
  for (const TrajectoryTableEntry& e : entries_) {
    const WorkspaceRegion g = partition_.region(e.region);
    arr.push_back({{"region", e.region},
                   {"alpha", g.center.alpha},
                   {"beta", g.center.beta},
                   {"theta_f", e.profile.theta_f},
                   {"phi_f", e.profile.phi_f},
                   {"steps", e.profile.steps},
                   {"t_f", e.profile.t_f},
                   {"reached", e.reached},
                   {"pair12", pair_json(e.profile.pair12)},
                   {"pair34", pair_json(e.profile.pair34)},
                   {"fit_rms", e.fit.rms_all},
                   {"fit_max_abs", e.fit.max_abs_all}});
  }
  j["entries"] = std::move(arr);
  return j;
}

TrajectoryTable TrajectoryTable::from_json(const nlohmann::json& j) {
  try {
    if (j.at("format").get<std::string>() != "cosim.tendon.trajectory_table" ||
        j.at("version").get<int>() != 1) {
      throw std::invalid_argument("not a cosim.tendon.trajectory_table version 1");
    }
    WorkspacePartition p = WorkspacePartition::parse(j.at("partition").get<std::string>());
    const double dt = j.at("dt").get<double>(), u_max = j.at("u_max").get<double>();
    std::vector<TrajectoryTableEntry> entries;
    for (const auto& je : j.at("entries")) {
      TrajectoryTableEntry e;
      e.region = je.at("region").get<int>();
      e.profile.steps = je.at("steps").get<int>();
      e.profile.dt = dt;
      e.profile.t_f = e.profile.steps * dt;
      e.profile.u_max = u_max;
      e.profile.theta_f = je.at("theta_f").get<double>();
      e.profile.phi_f = je.at("phi_f").get<double>();
      e.profile.pair12 = pair_from_json(je.at("pair12"));
      e.profile.pair34 = pair_from_json(je.at("pair34"));
      check_pair(e.profile.pair12, e.profile.steps, u_max);
      check_pair(e.profile.pair34, e.profile.steps, u_max);
      e.reached = je.at("reached").get<bool>();
      e.fit.rms_all = je.value("fit_rms", 0.0);
      e.fit.max_abs_all = je.value("fit_max_abs", 0.0);
      entries.push_back(e);
    }
    return TrajectoryTable(std::move(p), std::move(entries));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("trajectory table: ") + e.what());
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(std::string("trajectory table: ") + e.what());
  }
}

void TrajectoryTable::save(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("trajectory table: cannot write " + path);
  f << to_json().dump(2) << '\n';
  if (!f) throw std::runtime_error("trajectory table: error writing " + path);
}

TrajectoryTable TrajectoryTable::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("trajectory table: cannot read " + path);
  nlohmann::json j;
  try {
    f >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("trajectory table: " + path + ": " + e.what());
  }
  return from_json(j);
}

const TrajectoryTableEntry& TrajectoryTable::entry(int region) const {
  for (const TrajectoryTableEntry& e : entries_) {
    if (e.region == region) return e;
  }
  throw std::out_of_range("trajectory table: region " + std::to_string(region) +
                          " is not a planned (first-quadrant) region");
}

TrajectoryLookup TrajectoryTable::lookup_detail(double theta_f, double phi_f) const {
  TrajectoryLookup out;
  out.region = partition_.locate(TendonJointSetpoint{theta_f, phi_f, 0.0});
  const TendonJointSetpoint c = partition_.region(out.region).center_joint;
  out.exchanged_12 = c.theta < -kEps;
  out.exchanged_34 = c.phi < -kEps;
  out.source_region = partition_.mirror(out.region, out.exchanged_12, out.exchanged_34);
  out.profile =
      mirror_profile(entry(out.source_region).profile, out.exchanged_12, out.exchanged_34);
  return out;
}

TrajectoryProfile TrajectoryTable::lookup(double theta_f, double phi_f) const {
  return lookup_detail(theta_f, phi_f).profile;
}

}  // namespace cosim

#include "gain_table.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace cosim {
namespace {

constexpr double kEps = 1e-12;

// Section 6.3: quadrants 3 and 4 (the half pi <= beta < 2 pi: theta < 0, or theta = 0 and
// phi < 0) take G from their point mirror.
bool needs_reflection(const TendonJointSetpoint& c) {
  return c.theta < -kEps || (std::abs(c.theta) <= kEps && c.phi < -kEps);
}

nlohmann::json gain_json(const TendonGain& g) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(g(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

TendonGain gain_from_json(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 4) throw std::invalid_argument("gain table: G needs 4 rows");
  TendonGain g;
  for (int i = 0; i < 4; ++i) {
    const auto& row = j[static_cast<std::size_t>(i)];
    if (!row.is_array() || row.size() != 6) {
      throw std::invalid_argument("gain table: G rows need 6 numbers");
    }
    for (int k = 0; k < 6; ++k) g(i, k) = row[static_cast<std::size_t>(k)].get<double>();
  }
  return g;
}

}  // namespace

bool is_main_gain_component(int row, int col) noexcept {
  if (col == 2 || col == 5) return true;      // psi, psi_dot: every u_i
  if (row <= 1) return col == 0 || col == 3;  // u1, u2: theta, theta_dot
  if (row <= 3) return col == 1 || col == 4;  // u3, u4: phi, phi_dot
  return false;
}

TendonGain main_gain_mask() {
  TendonGain m;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 6; ++j) m(i, j) = is_main_gain_component(i, j) ? 1.0 : 0.0;
  }
  return m;
}

TendonGain reflect_gain_quadrant(const TendonGain& g) {
  TendonGain r;
  constexpr int swap[4] = {1, 0, 3, 2};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double sign = (j == 2 || j == 5) ? 1.0 : -1.0;
      r(i, j) = sign * g(swap[i], j);
    }
  }
  return r;
}

GainTable::GainTable(WorkspacePartition partition, GainTableOptions options, TendonGain upright,
                     std::vector<GainTableEntry> entries)
    : partition_(std::move(partition)),
      options_(options),
      upright_(upright),
      entries_(std::move(entries)) {
  const std::vector<int> need = designed_regions(partition_, options_.quadrant_rule);
  for (int r : need) {
    bool found = false;
    for (const GainTableEntry& e : entries_) found = found || e.region == r;
    if (!found) {
      throw std::invalid_argument("gain table: no entry for region " + std::to_string(r));
    }
  }
}

std::vector<int> GainTable::designed_regions(const WorkspacePartition& partition,
                                             bool quadrant_rule) {
  std::vector<int> out;
  for (int i = 0; i < partition.region_count(); ++i) {
    if (!quadrant_rule || !needs_reflection(partition.region(i).center_joint)) out.push_back(i);
  }
  return out;
}

GainTable GainTable::build(const TendonModel& full_model, const WorkspacePartition& partition,
                           const GainTableOptions& options) {
  const TendonLqrDesign up = design_tendon_lqr(full_model, TendonJointSetpoint{}, options.lqr);
  std::vector<GainTableEntry> entries;
  for (int r : designed_regions(partition, options.quadrant_rule)) {
    const WorkspaceRegion g = partition.region(r);
    const TendonLqrDesign d = design_tendon_lqr(full_model, g.center_joint, options.lqr);
    GainTableEntry e;
    e.region = r;
    e.center = g.center_joint;
    e.G = d.G;
    e.u_f = {d.steady.u_f.I1, d.steady.u_f.I2, d.steady.u_f.I3, d.steady.u_f.I4};
    entries.push_back(e);
  }
  return GainTable(partition, options, up.G, std::move(entries));
}

nlohmann::json GainTable::to_json() const {
  nlohmann::json j;
  j["format"] = "cosim.tendon.gain_table";
  j["version"] = 1;
  j["partition"] = partition_.to_string();
  j["k"] = options_.lqr.k;
  j["rho"] = options_.lqr.rho;
  j["main_from_upright"] = options_.main_from_upright;
  j["quadrant_rule"] = options_.quadrant_rule;
  j["upright"] = {{"G", gain_json(upright_)}};
  nlohmann::json entries = nlohmann::json::array();
  for (const GainTableEntry& e : entries_) {
    const WorkspaceRegion g = partition_.region(e.region);
    entries.push_back({{"region", e.region},
                       {"alpha", g.center.alpha},
                       {"beta", g.center.beta},
                       {"theta", e.center.theta},
                       {"phi", e.center.phi},
                       {"G", gain_json(e.G)},
                       {"u_f", e.u_f}});
  }
  j["entries"] = std::move(entries);
  return j;
}

GainTable GainTable::from_json(const nlohmann::json& j) {
  try {
    if (j.at("format").get<std::string>() != "cosim.tendon.gain_table" ||
        j.at("version").get<int>() != 1) {
      throw std::invalid_argument("not a cosim.tendon.gain_table version 1");
    }
    GainTableOptions o;
    o.lqr.k = j.at("k").get<double>();
    o.lqr.rho = j.at("rho").get<double>();
    o.main_from_upright = j.at("main_from_upright").get<bool>();
    o.quadrant_rule = j.at("quadrant_rule").get<bool>();
    WorkspacePartition p = WorkspacePartition::parse(j.at("partition").get<std::string>());
    std::vector<GainTableEntry> entries;
    for (const auto& je : j.at("entries")) {
      GainTableEntry e;
      e.region = je.at("region").get<int>();
      e.center = p.region(e.region).center_joint;
      e.G = gain_from_json(je.at("G"));
      e.u_f = je.at("u_f").get<std::array<double, 4>>();
      entries.push_back(e);
    }
    return GainTable(std::move(p), o, gain_from_json(j.at("upright").at("G")), std::move(entries));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("gain table: ") + e.what());
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(std::string("gain table: ") + e.what());
  }
}

void GainTable::save(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("gain table: cannot write " + path);
  f << to_json().dump(2) << '\n';
  if (!f) throw std::runtime_error("gain table: error writing " + path);
}

GainTable GainTable::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("gain table: cannot read " + path);
  nlohmann::json j;
  try {
    f >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("gain table: " + path + ": " + e.what());
  }
  return from_json(j);
}

GainLookup GainTable::gain(double theta, double phi) const {
  GainLookup out;
  out.region = partition_.locate(TendonJointSetpoint{theta, phi, 0.0});
  const WorkspaceRegion g = partition_.region(out.region);
  out.reflected = options_.quadrant_rule && needs_reflection(g.center_joint);
  out.source_region = out.reflected ? partition_.mirror(out.region, true, true) : out.region;
  const GainTableEntry* src = nullptr;
  for (const GainTableEntry& e : entries_) {
    if (e.region == out.source_region) src = &e;
  }
  if (src == nullptr) {
    throw std::runtime_error("gain table: no entry for region " +
                             std::to_string(out.source_region));
  }
  const TendonGain cross = out.reflected ? reflect_gain_quadrant(src->G) : src->G;
  if (options_.main_from_upright) {
    const TendonGain mask = main_gain_mask();
    out.G = mask.cwiseProduct(upright_) + (TendonGain::Ones() - mask).cwiseProduct(cross);
  } else {
    out.G = cross;
  }
  return out;
}

GainLookup GainTable::lookup(const TendonModel& full_model,
                             const TendonJointSetpoint& target) const {
  GainLookup out = gain(target.theta, target.phi);
  const TendonSteadyState s = steady_state_control(full_model, target, options_.lqr.k);
  out.u_f = {s.u_f.I1, s.u_f.I2, s.u_f.I3, s.u_f.I4};
  return out;
}

}  // namespace cosim

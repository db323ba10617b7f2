#include "workspace_partition.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace cosim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double wrap_2pi(double b) {
  b = std::fmod(b, 2.0 * kPi);
  return b < 0.0 ? b + 2.0 * kPi : b;
}

}  // namespace

WorkspacePartition::WorkspacePartition(std::vector<WorkspaceRing> rings, bool centered_sectors)
    : rings_(std::move(rings)), centered_(centered_sectors) {
  if (rings_.empty()) throw std::invalid_argument("workspace partition: no rings");
  double inner = 0.0;
  for (std::size_t r = 0; r < rings_.size(); ++r) {
    const WorkspaceRing& ring = rings_[r];
    if (!(ring.alpha_outer > inner) || !(ring.alpha_outer < 0.5 * kPi)) {
      throw std::invalid_argument("workspace partition: ring " + std::to_string(r + 1) +
                                  ": outer edges must increase, within (0, 90) deg");
    }
    // One sector is a disk around upright only: an annulus as one region has no center that
    // the section 6.2 mirrors leave in place.
    const bool disk = r == 0 && ring.sectors == 1;
    if (!disk && (ring.sectors < 2 || ring.sectors % 2 != 0)) {
      throw std::invalid_argument("workspace partition: ring " + std::to_string(r + 1) +
                                  ": sectors must be even (1 only for the first ring, a disk)");
    }
    inner = ring.alpha_outer;
  }
}

WorkspacePartition WorkspacePartition::memo_figure_6_4() {
  return WorkspacePartition({{15.0 * kDeg, 1}, {45.0 * kDeg, 8}}, true);
}

WorkspacePartition WorkspacePartition::parse(const std::string& text) {
  std::string body = text;
  bool centered = true;
  if (const auto semi = body.find(';'); semi != std::string::npos) {
    const std::string opt = body.substr(semi + 1);
    if (opt == "edges") {
      centered = false;
    } else if (opt != "centered") {
      throw std::invalid_argument("partition '" + text + "': unknown option '" + opt +
                                  "' (expected edges or centered)");
    }
    body = body.substr(0, semi);
  }
  std::vector<WorkspaceRing> rings;
  std::stringstream ss(body);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const auto colon = part.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no ':'");
      std::size_t used = 0;
      const double deg = std::stod(part.substr(0, colon), &used);
      if (used != colon) throw std::invalid_argument("bad angle");
      const std::string sec = part.substr(colon + 1);
      const int sectors = std::stoi(sec, &used);
      if (used != sec.size()) throw std::invalid_argument("bad sector count");
      rings.push_back({deg * kDeg, sectors});
    } catch (const std::exception&) {
      throw std::invalid_argument("partition '" + text + "': ring '" + part +
                                  "' is not OUTER_DEG:SECTORS (e.g. 15:1,45:8)");
    }
  }
  return WorkspacePartition(std::move(rings), centered);
}

std::string WorkspacePartition::to_string() const {
  std::ostringstream os;
  os.precision(12);
  for (std::size_t r = 0; r < rings_.size(); ++r) {
    if (r > 0) os << ',';
    os << rings_[r].alpha_outer / kDeg << ':' << rings_[r].sectors;
  }
  if (!centered_) os << ";edges";
  return os.str();
}

double WorkspacePartition::alpha_max() const noexcept {
  return rings_.empty() ? 0.0 : rings_.back().alpha_outer;
}

int WorkspacePartition::region_count() const noexcept {
  int n = 0;
  for (const WorkspaceRing& r : rings_) n += r.sectors;
  return n;
}

WorkspaceRegion WorkspacePartition::region(int index) const {
  if (index < 0 || index >= region_count()) {
    throw std::out_of_range("workspace partition: no region " + std::to_string(index));
  }
  WorkspaceRegion g;
  g.index = index;
  int base = 0;
  for (std::size_t r = 0; r < rings_.size(); ++r) {
    const int n = rings_[r].sectors;
    if (index < base + n) {
      g.ring = static_cast<int>(r);
      g.sector = index - base;
      g.alpha_inner = r == 0 ? 0.0 : rings_[r - 1].alpha_outer;
      g.alpha_outer = rings_[r].alpha_outer;
      const double w = 2.0 * kPi / n;
      const double offset = (centered_ || n == 1) ? -0.5 * w : 0.0;
      g.beta_begin = g.sector * w + offset;
      g.beta_end = g.beta_begin + w;
      const bool disk = r == 0 && n == 1;
      g.center.alpha = disk ? 0.0 : 0.5 * (g.alpha_inner + g.alpha_outer);
      g.center.beta = disk ? 0.0 : wrap_2pi(0.5 * (g.beta_begin + g.beta_end));
      g.center.psi = 0.0;
      g.center_joint = to_joint(g.center);
      return g;
    }
    base += n;
  }
  throw std::out_of_range("workspace partition: no region " + std::to_string(index));
}

int WorkspacePartition::locate(const TendonPolarSetpoint& p) const {
  if (!(p.alpha >= -1e-12) || !(p.alpha <= alpha_max() + 1e-12)) {
    throw std::out_of_range("workspace partition: alpha outside [0, " +
                            std::to_string(alpha_max() / kDeg) + "] deg");
  }
  int base = 0;
  for (std::size_t r = 0; r < rings_.size(); ++r) {
    const int n = rings_[r].sectors;
    if (p.alpha < rings_[r].alpha_outer || r + 1 == rings_.size()) {
      if (n == 1) return base;
      const double w = 2.0 * kPi / n;
      const double b = wrap_2pi(p.beta + (centered_ ? 0.5 * w : 0.0));
      int s = static_cast<int>(std::floor(b / w));
      s = ((s % n) + n) % n;
      return base + s;
    }
    base += n;
  }
  return base - 1;
}

int WorkspacePartition::locate(const TendonJointSetpoint& j) const { return locate(to_polar(j)); }

int WorkspacePartition::mirror(int index, bool negate_theta, bool negate_phi) const {
  const WorkspaceRegion g = region(index);
  if (g.center.alpha == 0.0 || (!negate_theta && !negate_phi)) return index;
  // theta -> -theta: beta -> -beta; phi -> -phi: beta -> pi - beta (header).
  double b = g.center.beta;
  if (negate_theta) b = -b;
  if (negate_phi) b = kPi - b;
  return locate(TendonPolarSetpoint{g.center.alpha, b, 0.0});
}

bool operator==(const WorkspacePartition& a, const WorkspacePartition& b) {
  if (a.centered_sectors() != b.centered_sectors() || a.rings().size() != b.rings().size()) {
    return false;
  }
  for (std::size_t r = 0; r < a.rings().size(); ++r) {
    if (std::abs(a.rings()[r].alpha_outer - b.rings()[r].alpha_outer) > 1e-12 ||
        a.rings()[r].sectors != b.rings()[r].sectors) {
      return false;
    }
  }
  return true;
}

}  // namespace cosim

#include "two_phase_supervisor.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// ---- the state blob, version 1 (56 bytes, little-endian, no padding) ----
//   0  4  magic "TWPH"
//   4  2  uint16 version (1)
//   6  1  uint8 mode: 0 online, 1 table
//   7  1  uint8 phase: 0 idle, 1 open loop, 2 regulate
//   8  8  int64 command time t_c (ns)
//  16  8  int64 time of the last step handled (ns; -1: none yet)
//  24  4  int32 open-loop cell of the last step (-1: none / phase 2)
//  28  4  uint32 number of open-loop cells of the plan (0 when idle)
//  32 24  3 x float64 target theta, phi, psi (rad)
constexpr std::size_t kBlobSize = 56;
constexpr std::uint8_t kMagic[4] = {'T', 'W', 'P', 'H'};

std::uint8_t mode_byte(const char* mode) { return std::string(mode) == "table" ? 1 : 0; }
const char* mode_name(std::uint8_t b) { return b == 1 ? "table" : "online"; }

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  // Little-endian on the wire whatever the host (x86 and ARM hosts are little-endian already).
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.insert(out.end(), raw, raw + sizeof(T));
}

template <class T>
T get(const std::vector<std::uint8_t>& in, std::size_t at) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, in.data() + at, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, raw, sizeof(T));
  return v;
}

bool same_target(const TendonJointSetpoint& a, const TendonJointSetpoint& b) {
  return a.theta == b.theta && a.phi == b.phi && a.psi == b.psi;
}

}  // namespace

const char* to_string(TwoPhasePhase p) noexcept {
  switch (p) {
    case TwoPhasePhase::kIdle:
      return "idle";
    case TwoPhasePhase::kOpenLoop:
      return "open_loop";
    case TwoPhasePhase::kRegulate:
      return "regulate";
  }
  return "?";
}

void require_in_working_space(const TendonJointSetpoint& target) {
  if (!std::isfinite(target.theta) || !std::isfinite(target.phi) || !std::isfinite(target.psi))
    throw std::invalid_argument("target is not a finite set of angles");
  if (std::abs(target.theta) >= std::numbers::pi / 2 ||
      std::abs(target.phi) >= std::numbers::pi / 2) {
    char msg[200];
    std::snprintf(msg, sizeof(msg),
                  "target (theta, phi) = (%.4f, %.4f) rad is outside the model's domain "
                  "(|theta|, |phi| < pi/2)",
                  target.theta, target.phi);
    throw std::invalid_argument(msg);
  }
  const TendonPolarSetpoint p = to_polar(target);
  constexpr double kTol = 1e-9;  // the boundary itself belongs to the space
  if (p.alpha > std::numbers::pi / 4 + kTol || std::abs(p.psi) > std::numbers::pi / 4 + kTol) {
    char msg[300];
    std::snprintf(msg, sizeof(msg),
                  "target (alpha, beta, psi) = (%.2f, %.2f, %.2f) deg is outside the arm's "
                  "working space of eq. (6.1): 0 <= alpha <= 45 deg, -45 <= psi <= 45 deg",
                  p.alpha / kDeg, p.beta / kDeg, p.psi / kDeg);
    throw std::invalid_argument(msg);
  }
}

TwoPhaseSupervisor::TwoPhaseSupervisor(std::shared_ptr<const TwoPhasePlanSource> source,
                                       double u_max)
    : source_(std::move(source)), u_max_(u_max) {
  if (!source_) throw std::invalid_argument("TwoPhaseSupervisor: no plan source");
  if (!(u_max_ > 0.0)) throw std::invalid_argument("TwoPhaseSupervisor: u_max must be > 0 A");
}

TwoPhaseSupervisor::TwoPhaseSupervisor(double u_max) : u_max_(u_max) {
  if (!(u_max_ > 0.0)) throw std::invalid_argument("TwoPhaseSupervisor: u_max must be > 0 A");
}

const TwoPhasePlan& TwoPhaseSupervisor::command(const TendonJointSetpoint& target, SimTimeNs t_ns) {
  if (!source_) throw std::logic_error("TwoPhaseSupervisor: no plan source (plans are given)");
  return execute(source_->plan(target), t_ns);  // plan() throws: nothing changed
}

const TwoPhasePlan& TwoPhaseSupervisor::execute(TwoPhasePlan p, SimTimeNs t_ns) {
  const TendonJointSetpoint target = p.target;
  const SimTimeNs dt_ns = std::llround(p.profile.dt * 1e9);
  if (dt_ns <= 0) throw std::invalid_argument("plan with a non-positive control cell");
  TendonState x_f{target.theta, target.phi, target.psi, 0.0, 0.0, 0.0};
  regulator_.emplace(x_f, p.u_f, p.G, u_max_);
  plan_ = std::move(p);
  dt_ns_ = dt_ns;
  t_command_ns_ = t_ns;
  last_t_ns_ = -1;
  last_cell_ = -1;
  // An empty profile (target = start) goes straight to the regulator.
  phase_ = plan_->profile.cells.empty() ? TwoPhasePhase::kRegulate : TwoPhasePhase::kOpenLoop;
  return *plan_;
}

SimTimeNs TwoPhaseSupervisor::switch_time_ns() const {
  if (!plan_) throw std::logic_error("TwoPhaseSupervisor: no command yet");
  return t_command_ns_ + dt_ns_ * static_cast<SimTimeNs>(plan_->profile.cells.size());
}

TwoPhaseOutput TwoPhaseSupervisor::step(SimTimeNs t_ns, const TendonState& x) {
  if (!plan_) throw std::logic_error("TwoPhaseSupervisor::step before any set-point command");
  if (t_ns < t_command_ns_ || t_ns < last_t_ns_)
    throw std::logic_error("TwoPhaseSupervisor::step: time " + std::to_string(t_ns) +
                           " ns is before the command or the last step");
  TwoPhaseOutput out;
  last_t_ns_ = t_ns;
  if (phase_ == TwoPhasePhase::kOpenLoop) {
    const SimTimeNs cell = (t_ns - t_command_ns_) / dt_ns_;
    if (cell < static_cast<SimTimeNs>(plan_->profile.cells.size())) {
      // Phase 1: the stored open-loop control (section 6.4), within 0 <= u <= u_max.
      const TendonCommand& c = plan_->profile.cells[static_cast<std::size_t>(cell)];
      auto clamp = [this](double v) { return std::min(std::max(v, 0.0), u_max_); };
      out.u = {clamp(c.I1), clamp(c.I2), clamp(c.I3), clamp(c.I4)};
      out.phase = TwoPhasePhase::kOpenLoop;
      out.cell = static_cast<int>(cell);
      last_cell_ = out.cell;
      return out;
    }
    // "At the end of the first phase, determined by the final time of the open-loop control,
    // the closed-loop linear feedback law will be used" (section 6.4).
    phase_ = TwoPhasePhase::kRegulate;
    out.switched = true;
  }
  const TendonFeedbackOutput fb = (*regulator_)(x);  // eq. (6.3), clamped (5.13)
  out.u = fb.u;
  out.saturated = fb.saturated;
  out.phase = TwoPhasePhase::kRegulate;
  last_cell_ = -1;
  return out;
}

std::vector<std::uint8_t> TwoPhaseSupervisor::export_state() const {
  std::vector<std::uint8_t> b;
  b.reserve(kBlobSize);
  b.insert(b.end(), kMagic, kMagic + 4);
  put<std::uint16_t>(b, kStateVersion);
  put<std::uint8_t>(b, mode_byte(source_ ? source_->mode() : "online"));
  put<std::uint8_t>(b, static_cast<std::uint8_t>(phase_));
  put<std::int64_t>(b, t_command_ns_);
  put<std::int64_t>(b, last_t_ns_);
  put<std::int32_t>(b, last_cell_);
  put<std::uint32_t>(b, plan_ ? static_cast<std::uint32_t>(plan_->profile.cells.size()) : 0u);
  const TendonJointSetpoint t = plan_ ? plan_->target : TendonJointSetpoint{};
  put<double>(b, t.theta);
  put<double>(b, t.phi);
  put<double>(b, t.psi);
  return b;
}

void TwoPhaseSupervisor::import_state(const std::vector<std::uint8_t>& b) {
  if (b.size() < 6 || std::memcmp(b.data(), kMagic, 4) != 0)
    throw std::invalid_argument("two-phase state blob: not one (bad magic)");
  const auto version = get<std::uint16_t>(b, 4);
  if (version != kStateVersion)
    throw std::invalid_argument("two-phase state blob: version " + std::to_string(version) +
                                ", this supervisor reads version " + std::to_string(kStateVersion));
  if (b.size() != kBlobSize)
    throw std::invalid_argument("two-phase state blob: " + std::to_string(b.size()) +
                                " bytes, version 1 has " + std::to_string(kBlobSize));
  const auto mode = get<std::uint8_t>(b, 6);
  const auto phase_raw = get<std::uint8_t>(b, 7);
  if (phase_raw > 2)
    throw std::invalid_argument("two-phase state blob: unknown phase " + std::to_string(phase_raw));
  const auto phase = static_cast<TwoPhasePhase>(phase_raw);
  const auto t_c = get<std::int64_t>(b, 8);
  const auto last_t = get<std::int64_t>(b, 16);
  const auto cell = get<std::int32_t>(b, 24);
  const auto cells = get<std::uint32_t>(b, 28);
  const TendonJointSetpoint target{get<double>(b, 32), get<double>(b, 40), get<double>(b, 48)};
  if (phase == TwoPhasePhase::kIdle) {
    plan_.reset();
    regulator_.reset();
    phase_ = phase;
    t_command_ns_ = t_c;
    last_t_ns_ = last_t;
    last_cell_ = -1;
    return;
  }
  if (!source_)
    throw std::logic_error("TwoPhaseSupervisor: a plan executor takes no state handover yet");
  if (phase == TwoPhasePhase::kOpenLoop && mode != mode_byte(source_->mode()))
    throw std::invalid_argument(std::string("two-phase state blob: from a ") + mode_name(mode) +
                                "-mode supervisor in phase 1; this one is " + source_->mode() +
                                " (its open-loop control differs)");
  // Plan for the blob's target unless this supervisor already has that plan.
  std::optional<TwoPhasePlan> fresh;
  if (!plan_ || !same_target(plan_->target, target)) fresh = source_->plan(target);
  const TwoPhasePlan& p = fresh ? *fresh : *plan_;
  if (phase == TwoPhasePhase::kOpenLoop && p.profile.cells.size() != cells)
    throw std::invalid_argument("two-phase state blob: open-loop profile of " +
                                std::to_string(cells) + " cells, this plan has " +
                                std::to_string(p.profile.cells.size()));
  if (fresh) {
    const SimTimeNs dt_ns = std::llround(fresh->profile.dt * 1e9);
    TendonState x_f{target.theta, target.phi, target.psi, 0.0, 0.0, 0.0};
    regulator_.emplace(x_f, fresh->u_f, fresh->G, u_max_);
    plan_ = std::move(*fresh);
    dt_ns_ = dt_ns;
  }
  phase_ = phase;
  t_command_ns_ = t_c;
  last_t_ns_ = last_t;
  last_cell_ = cell;
}

}  // namespace cosim

#pragma once
// The overall control structure of AI Memo 617 chapter 6 (section 6.4, figure 6-7) as a plain
// class (no DDS):
//
//   command(target, t_c)   a set-point command at time t_c: the plan source gives the open-loop
//                          control of phase 1 and (u_f, G) of phase 2 (section 6.4, first
//                          paragraph); phase 1 starts at t_c.
//   step(t, x)             phase 1 (t - t_c < t_f): the open-loop cell floor((t - t_c) / dt)
//                          ("at each time step ... a control vector is output"); from t_f on,
//                          phase 2: u = u_f - G (x - x_f) (eq. 6.3), clamped to 0 <= u <= u_max
//                          (eq. 5.13), and it holds there for good.
//
// Time is integer nanoseconds (the co-simulation's clock), so the switch at t_f falls on an
// exact step. The open-loop phase ignores x (it is open loop); x is used from the switch on.
//
// State handover (live swap): export_state() / import_state() carry the phase, the command time,
// the last step's time and cell, and the target in a small versioned blob (layout in the .cpp);
// an importing supervisor with the same plan source continues bumplessly.
//
// Units: rad, rad/s, A; time in ns.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "cosim/sim_time.hpp"
#include "tendon_lqr_feedback.hpp"
#include "two_phase_plan.hpp"

namespace cosim {

enum class TwoPhasePhase : std::uint8_t { kIdle = 0, kOpenLoop = 1, kRegulate = 2 };
const char* to_string(TwoPhasePhase p) noexcept;

struct TwoPhaseOutput {
  TendonCommand u;                              // A, what goes to the motors
  TwoPhasePhase phase = TwoPhasePhase::kIdle;   // the phase that produced u
  bool switched = false;                        // this step is the first of phase 2
  int cell = -1;                                // open-loop cell applied (-1 in phase 2)
  std::array<TendonSaturation, 4> saturated{};  // phase 2: components clamped by eq. (5.13)
};

class TwoPhaseSupervisor {
 public:
  // Throws std::invalid_argument for a null source or u_max <= 0.
  TwoPhaseSupervisor(std::shared_ptr<const TwoPhasePlanSource> source, double u_max = 4.4);
  // A supervisor that only executes plans given to it (execute()): command() and importing a
  // state for another target throw std::logic_error.
  explicit TwoPhaseSupervisor(double u_max);

  // A set-point command arriving at t_ns. Plans (may take long: online mode), then starts phase
  // 1. Throws what the source throws (std::invalid_argument for a target it cannot reach); the
  // supervisor is unchanged then.
  const TwoPhasePlan& command(const TendonJointSetpoint& target, SimTimeNs t_ns);
  // A plan made elsewhere (a planner process, plan_message.hpp) taking over at t_ns: phase 1
  // of `plan` from t_ns, then its regulator; a plan in progress is dropped. Throws
  // std::invalid_argument for a non-positive cell (the supervisor is unchanged then).
  const TwoPhasePlan& execute(TwoPhasePlan plan, SimTimeNs t_ns);

  // The control for the step starting at t_ns >= the command time, from the state x(t_ns).
  // Throws std::logic_error before the first command or for t_ns earlier than the last step.
  TwoPhaseOutput step(SimTimeNs t_ns, const TendonState& x);

  TwoPhasePhase phase() const noexcept { return phase_; }
  const TwoPhasePlan* plan() const noexcept { return plan_ ? &*plan_ : nullptr; }
  SimTimeNs command_time_ns() const noexcept { return t_command_ns_; }
  SimTimeNs switch_time_ns() const;  // t_c + t_f, the first instant of phase 2
  double u_max() const noexcept { return u_max_; }

  static constexpr std::uint16_t kStateVersion = 1;
  std::vector<std::uint8_t> export_state() const;
  // Restores a state exported by a supervisor of the same mode. When the blob's target differs
  // from this supervisor's plan, it plans for the blob's target first. Throws
  // std::invalid_argument for a blob that is not one (magic, size), of another version, of the
  // other mode while in phase 1, or whose open-loop profile length differs from this plan's
  // while in phase 1 (the cell index would be meaningless); the supervisor is unchanged then.
  void import_state(const std::vector<std::uint8_t>& blob);

 private:
  std::shared_ptr<const TwoPhasePlanSource> source_;
  double u_max_;
  std::optional<TwoPhasePlan> plan_;
  std::optional<TendonLqrFeedback> regulator_;
  TwoPhasePhase phase_ = TwoPhasePhase::kIdle;
  SimTimeNs t_command_ns_ = 0;
  SimTimeNs dt_ns_ = 0;
  SimTimeNs last_t_ns_ = -1;
  int last_cell_ = -1;
};

}  // namespace cosim

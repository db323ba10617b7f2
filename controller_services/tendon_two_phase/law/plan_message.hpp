#pragma once
// A TwoPhasePlan as it crosses the wire (cosim::TendonPlan, idl/tendon.idl; issue 18): the
// planner process sends it, the plan executor runs it. Every number is copied bit for bit, so an
// executor runs exactly the plan the planner made: with no planning delay, the commands are the
// ones tendon_two_phase computes in one process.
//
// What does not travel: the wall-clock planning time and the planner's one-line account of how
// it planned (they go into the run's events instead; a recording must not depend on the wall
// clock), and profile_target, which for a plan made online is the target with psi = 0.
#include <cstdint>

#include "cosim/sim_time.hpp"
#include "cosim/types/tendon_types.hpp"
#include "two_phase_plan.hpp"

namespace cosim {

struct PlanStamp {
  std::int64_t plan_id = 0;    // 1, 2, ... per planner
  std::int64_t target_id = 0;  // the target it answers (0: the planner's own `target` setting)
  StepIndex request_step = 0;  // when the target arrived (the state the plan starts from)
  StepIndex start_step = 0;    // when phase 1 starts (request_step + the planning delay)
};

// Throws std::length_error for a plan of more than kMaxPlanCells cells (naming both).
TendonPlan to_message(const TwoPhasePlan& plan, const PlanStamp& stamp);
// Throws std::invalid_argument for a message that is not a plan: a cell count that does not
// match its currents, more than kMaxPlanCells cells, a non-positive cell, non-finite numbers.
TwoPhasePlan from_message(const TendonPlan& message);
PlanStamp stamp_of(const TendonPlan& message);

}  // namespace cosim

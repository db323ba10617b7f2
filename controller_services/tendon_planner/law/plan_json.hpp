#pragma once
// The planner's result as one JSON object, the contract of the future
// `tendon_design plan --theta RAD --phi RAD [--umax A] [--dt 0.005]` command:
//   method ("fast" | "memo"), steps, t_min (s), dt (s), u_max (A), theta_f, phi_f (rad), controls
//   (N x 4 currents, A, cell k on [k dt, (k+1) dt)), terminal_error {theta, phi (rad), theta_dot,
//   phi_dot (rad/s)}, J, reached, bang_bang {pair "12"|"34", switch_cell, switches,
//   saturated_fraction, accelerating, decelerating (tendon numbers 1..4)}, estimate {theta_steps,
//   phi_steps, steps}, iterations, rounds [{steps, J, iterations, reached}], J_history,
//   hamiltonian_max_abs.
//
// Units: SI, as named above.

#include <nlohmann/json.hpp>

#include "time_optimal_planner.hpp"

namespace cosim {

nlohmann::json plan_to_json(const PlanResult& r);

// plan_time_optimal() then plan_to_json().
nlohmann::json plan_target_json(double theta_f, double phi_f, const PlannerOptions& options = {});

}  // namespace cosim

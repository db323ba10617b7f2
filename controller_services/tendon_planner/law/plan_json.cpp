#include "plan_json.hpp"

namespace cosim {

nlohmann::json plan_to_json(const PlanResult& r) {
  nlohmann::json j;
  j["method"] = to_string(r.method);
  j["theta_f"] = r.theta_f;
  j["phi_f"] = r.phi_f;
  j["u_max"] = r.u_max;
  j["dt"] = r.dt;
  j["steps"] = r.steps;
  j["t_min"] = r.t_min;
  j["reached"] = r.reached;
  j["memo_round_limit_held"] = r.memo_round_limit_held;
  nlohmann::json controls = nlohmann::json::array();
  for (const PlanVec& u : r.controls) controls.push_back({u[0], u[1], u[2], u[3]});
  j["controls"] = std::move(controls);
  j["terminal_error"] = {{"theta", r.terminal_error[0]},
                         {"phi", r.terminal_error[1]},
                         {"theta_dot", r.terminal_error[2]},
                         {"phi_dot", r.terminal_error[3]}};
  j["J"] = r.J;
  j["bang_bang"] = {{"pair", to_string(r.bang_bang.pair)},
                    {"switch_cell", r.bang_bang.switch_cell},
                    {"switches", r.bang_bang.switches},
                    {"saturated_fraction", r.bang_bang.saturated},
                    {"accelerating", r.bang_bang.accelerating + 1},
                    {"decelerating", r.bang_bang.decelerating + 1}};
  j["estimate"] = {{"theta_steps", r.estimate_theta.steps},
                   {"phi_steps", r.estimate_phi.steps},
                   {"steps", r.estimated_steps},
                   {"pair", to_string(r.estimated_bang_bang_pair)}};
  j["iterations"] = r.iterations;
  nlohmann::json rounds = nlohmann::json::array();
  for (const PlanRound& pr : r.rounds) {
    rounds.push_back(
        {{"steps", pr.steps}, {"J", pr.J}, {"iterations", pr.iterations}, {"reached", pr.reached}});
  }
  j["rounds"] = std::move(rounds);
  j["J_history"] = r.J_history;
  j["hamiltonian_max_abs"] = r.hamiltonian.max_abs;
  return j;
}

nlohmann::json plan_target_json(double theta_f, double phi_f, const PlannerOptions& options) {
  return plan_to_json(plan_time_optimal(theta_f, phi_f, options));
}

}  // namespace cosim

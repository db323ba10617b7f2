#include "plan_command.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>

#include "plan_json.hpp"
#include "tendon_setpoint.hpp"
#include "time_optimal_planner.hpp"

namespace cosim {
namespace {

struct PlanArgs {
  double theta = 0, phi = 0, alpha_deg = 0, beta_deg = 0;
  double u_max = 4.4, dt = 0.005;
  std::string method = "fast";
};

}  // namespace

void register_plan_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<PlanArgs>();
  auto* cmd = app.add_subcommand(
      "plan",
      "time-optimal plan to a target (reduced model, bounded currents), as one JSON object");
  auto* theta = cmd->add_option("--theta", args->theta, "target theta (rad)");
  auto* phi = cmd->add_option("--phi", args->phi, "target phi (rad)");
  auto* alpha = cmd->add_option("--alpha", args->alpha_deg, "target alpha (deg, Figure 2-4)");
  auto* beta = cmd->add_option("--beta", args->beta_deg, "target beta (deg, Figure 2-4)");
  theta->needs(phi);
  phi->needs(theta);
  alpha->needs(beta);
  beta->needs(alpha);
  theta->excludes(alpha);
  alpha->excludes(theta);
  cmd->add_option("--umax", args->u_max, "current bound u_max (A)")->capture_default_str();
  cmd->add_option("--dt", args->dt, "control cell (s)")->capture_default_str();
  cmd->add_option("--method", args->method,
                  "fast (Gauss-Newton T_min search, ours) or memo (section 4.3 rounds solved by "
                  "the bounded conjugate gradient)")
      ->check(CLI::IsMember({"fast", "memo"}))
      ->capture_default_str();
  cmd->callback([args, theta, alpha, exit_code] {
    double th = args->theta, ph = args->phi;
    if (alpha->count() > 0) {
      constexpr double kDeg = 3.14159265358979323846 / 180.0;
      const TendonJointSetpoint j =
          to_joint(TendonPolarSetpoint{args->alpha_deg * kDeg, args->beta_deg * kDeg, 0.0});
      th = j.theta;
      ph = j.phi;
    } else if (theta->count() == 0) {
      std::fprintf(stderr,
                   "tendon_design plan: give --theta/--phi (rad) or --alpha/--beta (deg)\n");
      *exit_code = 2;
      return;
    }
    try {
      PlannerOptions o;
      o.u_max = args->u_max;
      o.dt = args->dt;
      o.method =
          args->method == "memo" ? PlannerMethod::kMemoConjugateGradient : PlannerMethod::kFast;
      // Wall time, and this thread's CPU time (the machine may be shared: the CPU time is what
      // the planner itself costs).
      auto cpu_s = [] {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
      };
      const double c0 = cpu_s();
      const auto t0 = std::chrono::steady_clock::now();
      const PlanResult r = plan_time_optimal(th, ph, o);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = cpu_s() - c0;
      nlohmann::json j = plan_to_json(r);
      j["planning_time_s"] = secs;
      j["planning_ms"] = 1e3 * secs;
      j["planning_cpu_ms"] = 1e3 * cpu;
      std::printf("%s\n", j.dump(2).c_str());
      *exit_code = 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tendon_design plan: %s\n", e.what());
      *exit_code = 1;
    }
  });
}

}  // namespace cosim

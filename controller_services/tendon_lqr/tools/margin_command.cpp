#include "margin_command.hpp"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "delay_margin.hpp"
#include "full_tendon_model.hpp"
#include "tendon_lqr_design.hpp"

namespace cosim {
namespace {

struct MarginArgs {
  double alpha = 0, beta = 0, psi = 0;  // deg
  std::optional<double> h;              // s
  double k = 7.0, rho = 0.2;
};

int run_margin(const MarginArgs& a) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  try {
    TendonLqrOptions opt;
    opt.k = a.k;
    opt.rho = a.rho;
    const FullTendonModel model;
    const TendonLqrDesign d =
        design_tendon_lqr(model, to_joint({a.alpha * kDeg, a.beta * kDeg, a.psi * kDeg}), opt);
    const ContinuousDelayMargin c = continuous_delay_margin(d.linear.A, d.linear.B, d.G);
    nlohmann::json j = {{"alpha_deg", a.alpha},
                        {"beta_deg", a.beta},
                        {"psi_deg", a.psi},
                        {"k", a.k},
                        {"rho", a.rho},
                        {"delay_margin_s", c.delay_margin_s},
                        {"crossover_rad_s", c.crossover_rad_s}};
    if (a.h) {
      const SampledCriticalDelay s = sampled_critical_delay(d.linear.A, d.linear.B, d.G, *a.h);
      j["h_s"] = *a.h;
      j["sampled_critical_delay_s"] = s.critical_delay_s;
      j["sampled_critical_steps"] = s.critical_steps;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tendon_design margin: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void register_margin_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<MarginArgs>();
  CLI::App* sub = app.add_subcommand(
      "margin",
      "Delay margin of the LQR loop (eq. 6.3) at one set-point: continuous-time, and with --h the "
      "sampled-data loop's critical total delay (zero-order hold, exact discretisation); JSON");
  sub->add_option("--alpha", args->alpha, "tilt from the vertical, deg (figure 2-4)")
      ->capture_default_str();
  sub->add_option("--beta", args->beta, "azimuth of the tilt, deg")->capture_default_str();
  sub->add_option("--psi", args->psi, "twist, deg")->capture_default_str();
  sub->add_option("--h", args->h, "co-simulation step, s (e.g. 0.005)");
  sub->add_option("--k", args->k, "sum of the steady-state currents, A (eq. 5.14)")
      ->capture_default_str();
  sub->add_option("--rho", args->rho, "R = rho I (section 5.3)")->capture_default_str();
  sub->callback([args, exit_code] { *exit_code = run_margin(*args); });
}

}  // namespace cosim

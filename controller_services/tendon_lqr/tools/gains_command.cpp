#include "gains_command.hpp"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "full_tendon_model.hpp"
#include "tendon_lqr_design.hpp"

namespace cosim {
namespace {

struct GainsArgs {
  std::optional<double> alpha_deg, beta_deg, theta, phi;
  double psi = 0.0;  // deg with --alpha/--beta, rad with --theta/--phi
  double k = 7.0;
  double rho = 0.2;
};

constexpr double kDeg = std::numbers::pi / 180.0;

int run_gains(const GainsArgs& a) {
  TendonJointSetpoint sp;
  if (a.alpha_deg) {
    sp = to_joint({*a.alpha_deg * kDeg, *a.beta_deg * kDeg, a.psi * kDeg});
  } else if (a.theta) {
    sp = {*a.theta, *a.phi, a.psi};
  } else {
    std::cerr << "tendon_design gains: give --alpha/--beta or --theta/--phi\n";
    return 1;
  }
  TendonLqrOptions opt;
  opt.k = a.k;
  opt.rho = a.rho;
  try {
    const FullTendonModel model;
    const TendonLqrDesign d = design_tendon_lqr(model, sp, opt);
    nlohmann::json j;
    j["setpoint"] = {{"theta_rad", d.joint.theta},      {"phi_rad", d.joint.phi},
                     {"psi_rad", d.joint.psi},          {"alpha_deg", d.polar.alpha / kDeg},
                     {"beta_deg", d.polar.beta / kDeg}, {"psi_deg", d.polar.psi / kDeg}};
    j["k"] = opt.k;
    j["rho"] = opt.rho;
    j["Q_diag"] = {1, 1, 1, 0, 0, 0};
    const TendonCommand& u = d.steady.u_f;
    j["u_f"] = {u.I1, u.I2, u.I3, u.I4};
    j["u_f_units"] = "A";
    nlohmann::json G = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int c = 0; c < 6; ++c) row.push_back(d.G(r, c));
      G.push_back(row);
    }
    j["G"] = G;
    j["G_units"] = "A/rad (columns 1-3), A s/rad (columns 4-6); u = u_f - G (x - x_f)";
    nlohmann::json ev = nlohmann::json::array();
    for (int i = 0; i < 6; ++i)
      ev.push_back({d.closed_loop_eigenvalues(i).real(), d.closed_loop_eigenvalues(i).imag()});
    j["eigenvalues"] = ev;
    j["riccati_residual"] = d.riccati_residual;
    j["riccati_relative_residual"] = d.riccati_relative_residual;
    j["wrapping"] = std::string(to_string(d.linear.wrapping));
    std::cout << j.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tendon_design gains: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void register_gains_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<GainsArgs>();
  CLI::App* sub = app.add_subcommand(
      "gains",
      "Steady-state currents u_f (eqs. 5.1, 5.14) and LQR gain G (eqs. 5.9-5.12, Q = diag(1,1,1,"
      "0,0,0), R = rho I) of the full model at one set-point; prints one JSON object");
  CLI::Option* alpha =
      sub->add_option("--alpha", args->alpha_deg, "tilt from the vertical, deg (figure 2-4)");
  CLI::Option* beta = sub->add_option("--beta", args->beta_deg, "azimuth of the tilt, deg");
  CLI::Option* theta = sub->add_option("--theta", args->theta, "joint angle theta, rad (fig. 2-3)");
  CLI::Option* phi = sub->add_option("--phi", args->phi, "joint angle phi, rad");
  sub->add_option("--psi", args->psi,
                  "twist psi: deg with --alpha/--beta, rad with --theta/--phi (default 0)");
  sub->add_option("--k", args->k, "sum of the steady-state currents, A (eq. 5.14)")
      ->capture_default_str();
  sub->add_option("--rho", args->rho, "R = rho I (section 5.3)")->capture_default_str();
  alpha->needs(beta);
  beta->needs(alpha);
  theta->needs(phi);
  phi->needs(theta);
  alpha->excludes(theta)->excludes(phi);
  beta->excludes(theta)->excludes(phi);
  sub->callback([args, exit_code] { *exit_code = run_gains(*args); });
}

}  // namespace cosim

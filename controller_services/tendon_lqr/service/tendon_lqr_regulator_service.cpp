// tendon_lqr_regulator: the LQR regulator of AI Memo 617 chapter 5 as a controller process:
// the design (u_f, G) for the scenario's target is made at start-up; each step,
// u = u_f - G (x - x_f) (eq. 6.3), clamped to 0 <= u_i <= u_max. The first saturation of each
// motor is reported as an event of the run.
#include <array>
#include <memory>
#include <numbers>
#include <string>

#include "cosim/core/require_finite.hpp"
#include "cosim/service_registry/service_entries.hpp"
#include "full_tendon_model.hpp"
#include "tendon_lqr_design.hpp"
#include "tendon_lqr_feedback.hpp"
#include "tendon_setpoint.hpp"

namespace {

cosim::TendonJointSetpoint target_from(const cosim::Settings& s) {
  const cosim::Settings t = s.child("target");
  constexpr double kDeg = std::numbers::pi / 180.0;
  if (t.has("alpha") || t.has("beta")) {
    if (t.has("theta") || t.has("phi"))
      t.fail("",
             "give the target as {alpha, beta, psi} (deg) or {theta, phi, psi} (rad), "
             "not both");
    return cosim::to_joint(cosim::TendonPolarSetpoint{t.get_double("alpha", 0.0) * kDeg,
                                                      t.get_double("beta", 0.0) * kDeg,
                                                      t.get_double("psi", 0.0) * kDeg});
  }
  return {t.get_double("theta", 0.0), t.get_double("phi", 0.0), t.get_double("psi", 0.0)};
}

struct Regulator {
  std::unique_ptr<cosim::TendonLqrFeedback> feedback;
  std::array<bool, 4> saturated_once{};
};

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  cosim::TendonLqrOptions o;
  o.k = s.get_double("k", o.k);
  o.rho = s.get_double("rho", o.rho);
  if (o.rho <= 0) s.fail("rho", "must be > 0");
  const double u_max = s.get_double("u_max", 4.4);
  if (u_max <= 0) s.fail("u_max", "must be > 0 (A)");
  const cosim::TendonJointSetpoint target = target_from(s);
  const cosim::FullTendonModel model{};
  cosim::TendonLqrDesign d;
  try {
    d = cosim::design_tendon_lqr(model, target, o);
  } catch (const std::exception& e) {
    s.fail("target", std::string("no regulator design for this target: ") + e.what());
  }
  const cosim::TendonState x_f{target.theta, target.phi, target.psi, 0.0, 0.0, 0.0};
  auto reg = std::make_shared<Regulator>();
  reg->feedback = std::make_unique<cosim::TendonLqrFeedback>(x_f, d.steady.u_f, d.G, u_max);
  std::fprintf(stderr,
               "controller: target theta = %.4f, phi = %.4f, psi = %.4f rad; u_f = [%.4f, %.4f, "
               "%.4f, %.4f] A; Riccati residual %.1e\n",
               target.theta, target.phi, target.psi, d.steady.u_f.I1, d.steady.u_f.I2,
               d.steady.u_f.I3, d.steady.u_f.I4, d.riccati_residual);
  auto& state = rt.input<cosim::TendonArmState>("state");
  auto& command = rt.output<cosim::TendonArmCommand>("command");
  rt.on_outputs([reg, &rt, &state, &command](const cosim::StepContext& ctx) {
    const cosim::TendonArmState& m = state.at(ctx.step);
    cosim::require_finite(m, "state", ctx.step);
    const cosim::TendonState x{m.theta, m.phi, m.psi, m.theta_dot, m.phi_dot, m.psi_dot};
    const cosim::TendonFeedbackOutput out = (*reg->feedback)(x);
    for (int i = 0; i < 4; ++i)
      if (out.saturated[static_cast<std::size_t>(i)] != cosim::TendonSaturation::kNone &&
          !reg->saturated_once[static_cast<std::size_t>(i)]) {
        reg->saturated_once[static_cast<std::size_t>(i)] = true;
        rt.report_event(
            ctx.step, "saturation",
            "motor " + std::to_string(i + 1) + " current clamped to " +
                (out.saturated[static_cast<std::size_t>(i)] == cosim::TendonSaturation::kLow
                     ? std::string("0 A")
                     : std::to_string(reg->feedback->u_max()) + " A") +
                " (first time)");
      }
    command.publish(ctx, {out.u.I1, out.u.I2, out.u.I3, out.u.I4});
  });
}

}  // namespace

namespace cosim::services {

const ServiceEntry& tendon_lqr_regulator() {
  static const ServiceEntry entry{
      "tendon_lqr_regulator",
      "tendon_lqr_regulator: AI Memo 617 LQR regulator at a target (eq. 6.3, chapter 5)",
      configure};
  return entry;
}

}  // namespace cosim::services

#include "tendon_linearization.hpp"

#include <stdexcept>
#include <string>

namespace cosim {

Eigen::Matrix<double, 6, 1> to_vector(const TendonState& x) {
  Eigen::Matrix<double, 6, 1> v;
  v << x.theta, x.phi, x.psi, x.theta_dot, x.phi_dot, x.psi_dot;
  return v;
}

TendonState to_state(const Eigen::Matrix<double, 6, 1>& v) {
  return {v(0), v(1), v(2), v(3), v(4), v(5)};
}

Eigen::Vector4d to_vector(const TendonCommand& u) { return {u.I1, u.I2, u.I3, u.I4}; }

TendonCommand to_command(const Eigen::Vector4d& v) { return {v(0), v(1), v(2), v(3)}; }

namespace {

struct Sample {
  Eigen::Matrix<double, 6, 1> f;
  TendonWrapping wrapping;
};

Sample sample(const TendonModel& model, const Eigen::Matrix<double, 6, 1>& x,
              const Eigen::Vector4d& u) {
  const TendonEvaluation e = model.evaluate(to_state(x), to_command(u));
  // A slack tendon is irrelevant here (u_f +- 1 A may be "pushing" in the model's bookkeeping);
  // a singular angle leaves nothing to differentiate.
  if (e.violation && e.violation->kind == TendonDomainViolation::Kind::kSingularAngle)
    throw TendonDomainError(*e.violation);
  return {to_vector(e.state_dot), e.outputs.wrapping};
}

}  // namespace

TendonLinearization linearize(const TendonModel& model, const TendonState& x_f,
                              const TendonCommand& u_f, const TendonLinearizationOptions& opt) {
  if (model.state_size() != 6)
    throw std::invalid_argument("linearize: needs the full 6-state model, got '" +
                                std::string(model.name()) + "'");
  if (!(opt.state_step > 0.0) || !(opt.input_step > 0.0))
    throw std::invalid_argument("linearize: steps must be positive");
  const Eigen::Matrix<double, 6, 1> x0 = to_vector(x_f);
  const Eigen::Vector4d u0 = to_vector(u_f);
  TendonLinearization lin;
  lin.wrapping = sample(model, x0, u0).wrapping;
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<double, 6, 1> xp = x0, xm = x0;
    xp(j) += opt.state_step;
    xm(j) -= opt.state_step;
    const Sample sp = sample(model, xp, u0), sm = sample(model, xm, u0);
    lin.A.col(j) = (sp.f - sm.f) / (2.0 * opt.state_step);
    if (sp.wrapping != lin.wrapping || sm.wrapping != lin.wrapping)
      lin.same_wrapping_in_stencil = false;
  }
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d up = u0, um = u0;
    up(j) += opt.input_step;
    um(j) -= opt.input_step;
    lin.B.col(j) = (sample(model, x0, up).f - sample(model, x0, um).f) / (2.0 * opt.input_step);
  }
  return lin;
}

}  // namespace cosim

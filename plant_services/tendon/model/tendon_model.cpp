#include "tendon_model.hpp"

namespace cosim {

TendonState TendonModel::derivatives(const TendonState& x, const TendonCommand& u,
                                     TendonDomainPolicy policy) const {
  TendonEvaluation e = evaluate(x, u);
  if (e.violation && (policy == TendonDomainPolicy::kStop ||
                      e.violation->kind == TendonDomainViolation::Kind::kSingularAngle)) {
    throw TendonDomainError(*e.violation);
  }
  return e.state_dot;
}

TendonOutputs TendonModel::outputs(const TendonState& x, const TendonCommand& u) const {
  TendonEvaluation e = evaluate(x, u);
  if (e.violation && e.violation->kind == TendonDomainViolation::Kind::kSingularAngle) {
    throw TendonDomainError(*e.violation);
  }
  return e.outputs;
}

void TendonModel::pack(const TendonState& x, double* out) const {
  if (state_size() == 6) {
    out[0] = x.theta, out[1] = x.phi, out[2] = x.psi;
    out[3] = x.theta_dot, out[4] = x.phi_dot, out[5] = x.psi_dot;
  } else {
    out[0] = x.theta, out[1] = x.phi, out[2] = x.theta_dot, out[3] = x.phi_dot;
  }
}

void TendonModel::unpack(const double* in, TendonState& into) const {
  if (state_size() == 6) {
    into.theta = in[0], into.phi = in[1], into.psi = in[2];
    into.theta_dot = in[3], into.phi_dot = in[4], into.psi_dot = in[5];
  } else {
    into.theta = in[0], into.phi = in[1], into.theta_dot = in[2], into.phi_dot = in[3];
  }
}

}  // namespace cosim

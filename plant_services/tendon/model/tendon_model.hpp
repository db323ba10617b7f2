#pragma once
// The interface shared by the full (6-state, eq. 2.48) and the reduced (4-state, eq. 2.60)
// tendon-arm models. Pure functions of (state, command): no DDS, no time dependence, no
// hidden state.
//
// Units: SI (rad, rad/s, rad/s^2, A, N, m).

#include <cstddef>
#include <optional>
#include <string_view>

#include "tendon_domain.hpp"
#include "tendon_types.hpp"

namespace cosim {

// The result of one evaluation of the equations of motion.
struct TendonEvaluation {
  // dx/dt laid out like TendonState: (theta_dot, phi_dot, psi_dot, theta_ddot, phi_ddot,
  // psi_ddot) in rad/s and rad/s^2. All NaN when the state is singular.
  TendonState state_dot;
  TendonOutputs outputs;                           // tensions, motor angles, lengths, wrapping case
  std::optional<TendonDomainViolation> violation;  // set when outside the domain
};

class TendonModel {
 public:
  virtual ~TendonModel() = default;

  // 6 for the full model, 4 for the reduced one (psi, psi_dot not integrated).
  virtual std::size_t state_size() const noexcept = 0;
  virtual std::string_view name() const noexcept = 0;
  virtual const TendonParameters& parameters() const noexcept = 0;

  // Never throws on a domain violation: it reports it in the result. A singular angle leaves
  // state_dot and the outputs NaN; a slack tendon leaves them computed (the caller chooses).
  virtual TendonEvaluation evaluate(const TendonState& x, const TendonCommand& u) const = 0;

  // state_dot of evaluate(). kStop throws TendonDomainError on any violation; kContinue throws
  // only for a singular angle (there is nothing to return) and otherwise returns the value.
  TendonState derivatives(const TendonState& x, const TendonCommand& u,
                          TendonDomainPolicy policy = TendonDomainPolicy::kStop) const;
  // outputs of evaluate() (never throws for a slack tendon: the tensions are what one inspects;
  // throws TendonDomainError for a singular angle).
  TendonOutputs outputs(const TendonState& x, const TendonCommand& u) const;

  // Packing to and from the integrator's array: full (theta, phi, psi, theta_dot, phi_dot,
  // psi_dot); reduced (theta, phi, theta_dot, phi_dot). unpack() keeps psi, psi_dot of `into`
  // for the reduced model.
  void pack(const TendonState& x, double* out) const;
  void unpack(const double* in, TendonState& into) const;
};

}  // namespace cosim

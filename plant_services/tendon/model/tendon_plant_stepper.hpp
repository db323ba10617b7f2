#pragma once
// Advances a tendon-arm model (full or reduced) over one co-simulation step with the motor
// currents held (zero-order hold), using CVODE through cosim_cvode_integrator.
//
// Units: SI (s, rad, rad/s, A, N).
//
// Domain: the RHS never stops the integration for a slack tendon (CVODE's trial stages may
// stray); the domain is checked at the start of the step (with the new command) and at its end.
// A singular angle met inside the step makes CVODE fail and step() throws TendonDomainError.

#include <memory>
#include <optional>

#include "cvode_integrator.hpp"
#include "tendon_model.hpp"

namespace cosim {

// Adams-Moulton with functional iteration, rtol 1e-8, atol 1e-10, at most 10000 internal steps.
// Why Adams: the arm is not stiff. With the motor inertias reflected through the tendons the
// effective inertias are ~0.19 kg m^2 (theta, phi) and ~1e-3 kg m^2 (psi); the fastest modes are
// the gravity instability sqrt(m g d / J_eff) ~ 3 1/s and the reflected friction, B_m/r^2
// (dl/dq)^2 / J_eff < 1 1/s for current inputs and ~50 1/s for voltage inputs (appendix F,
// B_m + K^2/R with R = 1 ohm). h |lambda| << 1 for a 5 ms step, so the explicit-like Adams
// corrector converges without Jacobians and takes the fewest RHS evaluations. Why these
// tolerances: Table 2-1 prints 4 decimals of O(1) rad and rad/s values; rtol 1e-8 keeps the
// integration error ~1e-4 of the last printed digit. atol 1e-10 (rad, rad/s) covers states
// that start at exactly 0 (psi). The right-hand side is only piecewise smooth at a wrapping
// switch (d2l/dq2 jumps there); Adams recovers by local error test failures.
// Step growth: eta_max_early_step = 2. Each 5 ms step restarts Adams at order 1 from CVODE's
// estimated first step (~1e-5 s); CVODE's default growth of 10x per early step overshoots and
// was rejected ~2.6 times per step. Doubling at most: 28 -> 19 RHS calls per step (20.8 on
// average over Table 2-1's 5 ms trajectory), no rejections, and a slightly smaller error
// (largest state error over Table 2-1 vs rtol 1e-13: 1.4e-6, was 2.2e-6). Measured and rejected:
// rtol 1e-6/1e-7 (errors 1.7e-4/2e-5, outside the tests' budget), BDF (40 RHS calls),
// CVodeSetInitStep (CVODE's own estimate is as good), lower max orders (no gain or worse).
CvodeSettings default_tendon_cvode_settings();

struct TendonStepResult {
  TendonState state;      // x(t0 + h)
  TendonOutputs outputs;  // at x(t0 + h) with the held command
  // The first violation found at the start or the end of the step (kContinue only; kStop
  // throws it).
  std::optional<TendonDomainViolation> violation;
};

class TendonPlantStepper {
 public:
  // The model must outlive the stepper. Throws std::invalid_argument for invalid settings.
  explicit TendonPlantStepper(const TendonModel& model,
                              CvodeSettings settings = default_tendon_cvode_settings(),
                              TendonDomainPolicy policy = TendonDomainPolicy::kStop);

  // x(t0 + h) from x(t0) with u held on [t0, t0 + h]; h >= 0 (h == 0 evaluates x only).
  // Throws std::invalid_argument for h < 0, TendonDomainError (kStop, or singular angle),
  // CvodeError if CVODE fails for another reason.
  TendonStepResult step(const TendonState& x, const TendonCommand& u, double t0, double h);

  const TendonModel& model() const noexcept { return *held_->model; }
  TendonDomainPolicy policy() const noexcept { return policy_; }
  const CvodeStatistics& statistics() const noexcept { return integrator_.statistics(); }

 private:
  // Kept on the heap so the integrator's RHS closure stays valid when the stepper is moved.
  struct Held {
    const TendonModel* model = nullptr;
    TendonCommand u;
    TendonState scratch;  // psi, psi_dot carried through for the reduced model
  };
  std::unique_ptr<Held> held_;
  TendonDomainPolicy policy_;
  CvodeIntegrator integrator_;
};

}  // namespace cosim

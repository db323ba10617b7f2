#include "tendon_plant_stepper.hpp"

#include <stdexcept>

namespace cosim {

CvodeSettings default_tendon_cvode_settings() {
  CvodeSettings s;
  s.method = CvodeMethod::kAdams;
  s.rtol = 1e-8;
  s.atol = 1e-10;
  s.max_num_steps = 10000;
  // Every step restarts Adams at order 1 from a tiny step; CVODE's default lets the early steps
  // grow 10x at a time, which overshoots and costs ~2.6 rejected steps per 5 ms step. Doubling
  // at most ramps up with (almost) no rejections: 28 -> 19 RHS calls per step at the same
  // tolerances, and a slightly smaller error (see default_tendon_cvode_settings() in the header).
  s.eta_max_early_step = 2.0;
  return s;
}

TendonPlantStepper::TendonPlantStepper(const TendonModel& model, CvodeSettings settings,
                                       TendonDomainPolicy policy)
    : held_(std::make_unique<Held>()),
      policy_(policy),
      integrator_(
          model.state_size(),
          [h = held_.get()](double, const double* x, double* xdot) {
            TendonState s = h->scratch;
            h->model->unpack(x, s);
            const TendonEvaluation e = h->model->evaluate(s, h->u);
            if (e.violation && e.violation->kind == TendonDomainViolation::Kind::kSingularAngle) {
              throw TendonDomainError(*e.violation);  // CVODE fails, advance() rethrows
            }
            // xdot in the packed layout: pack() of a TendonState holding the rates.
            h->model->pack(e.state_dot, xdot);
          },
          settings) {
  held_->model = &model;
}

TendonStepResult TendonPlantStepper::step(const TendonState& x, const TendonCommand& u, double t0,
                                          double h) {
  if (!(h >= 0.0)) throw std::invalid_argument("TendonPlantStepper::step: h must be >= 0");
  const TendonModel& model = *held_->model;
  held_->u = u;
  held_->scratch = x;

  TendonStepResult result;
  const TendonEvaluation start = model.evaluate(x, u);
  if (start.violation) {
    if (policy_ == TendonDomainPolicy::kStop ||
        start.violation->kind == TendonDomainViolation::Kind::kSingularAngle) {
      throw TendonDomainError(*start.violation);
    }
    result.violation = start.violation;
  }

  double buf[6];
  model.pack(x, buf);
  integrator_.advance(t0, t0 + h, buf);
  result.state = x;
  model.unpack(buf, result.state);

  const TendonEvaluation end = model.evaluate(result.state, u);
  if (end.violation) {
    if (policy_ == TendonDomainPolicy::kStop ||
        end.violation->kind == TendonDomainViolation::Kind::kSingularAngle) {
      throw TendonDomainError(*end.violation);
    }
    if (!result.violation) result.violation = end.violation;
  }
  result.outputs = end.outputs;
  return result;
}

}  // namespace cosim

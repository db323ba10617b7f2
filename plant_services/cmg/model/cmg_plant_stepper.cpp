#include "cmg_plant_stepper.hpp"

#include <stdexcept>
#include <string>

#include "cmg_state_vector.hpp"

namespace cosim {

namespace {

// The RHS closure only captures values that stay valid when the stepper is moved: a copy of
// the model (a few doubles) and the heap address of the held input.
template <class Held>
Rhs make_rhs(const CmgSimplifiedModel& model, const Held* held) {
  return [model, held](double /*t*/, const double* x, double* xdot) {
    store(model.derivatives(to_cmg_state(x), held->u, held->d), xdot);
  };
}

}  // namespace

CmgPlantStepper::CmgPlantStepper(CmgParameters p, CvodeSettings settings)
    : model_(p),
      held_(std::make_unique<HeldInput>()),
      integrator_(kCmgStateSize, make_rhs(model_, held_.get()), settings) {}

CmgState CmgPlantStepper::step(const CmgState& x, const CmgCommand& u, const CmgDisturbance& d,
                               double t0, double h) {
  if (!(h >= 0.0)) {
    throw std::invalid_argument("CmgPlantStepper::step: step h must be >= 0, got " +
                                std::to_string(h));
  }
  held_->u = u;
  held_->d = d;
  CmgStateVector v = to_vector(x);
  integrator_.advance(t0, t0 + h, v.data());
  return to_cmg_state(v);
}

}  // namespace cosim

#include "cmg_plant_stepper.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "cmg_model_factory.hpp"
#include "cmg_simplified_model.hpp"
#include "cmg_state_vector.hpp"

namespace cosim {

namespace {

// The RHS closure only captures heap addresses, which stay valid when the stepper is moved:
// the model's and the held input's. The model's derivatives() are evaluated exactly as
// before the interface existed (same function, same arithmetic), so the simplified model's
// results are bit-identical to the pre-interface stepper's.
template <class Held>
Rhs make_rhs(const CmgPlantModel* model, const Held* held) {
  return [model, held](double /*t*/, const double* x, double* xdot) {
    store(model->derivatives(to_cmg_state(x), held->u, held->d), xdot);
  };
}

std::unique_ptr<CmgPlantModel> non_null(std::unique_ptr<CmgPlantModel> model) {
  if (!model) throw std::invalid_argument("CmgPlantStepper: null model");
  return model;
}

}  // namespace

CmgPlantStepper::CmgPlantStepper(CmgParameters p, CvodeSettings settings)
    : CmgPlantStepper(std::make_unique<CmgSimplifiedModel>(p), settings) {}

CmgPlantStepper::CmgPlantStepper(const std::string& model_name, CmgParameters p,
                                 CvodeSettings settings)
    : CmgPlantStepper(make_cmg_model(model_name, p), settings) {}

CmgPlantStepper::CmgPlantStepper(std::unique_ptr<CmgPlantModel> model, CvodeSettings settings)
    : model_(non_null(std::move(model))),
      held_(std::make_unique<HeldInput>()),
      integrator_(kCmgStateSize, make_rhs(model_.get(), held_.get()), settings) {}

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

#pragma once
// Advances a CMG plant model (by default the simplified eq. 23 + eq. 20 disturbances; or any
// CmgPlantModel, e.g. by name through make_cmg_model) over one co-simulation step with the
// command and the disturbance held constant (zero-order hold), using CVODE. The DDS plant
// service calls step() once per step.
//
// Units are the report's: s, rad, rad/s, rad/s^2; ft-lb for the disturbance torques.

#include <memory>
#include <string>

#include "cmg_parameters.hpp"
#include "cmg_plant_model.hpp"
#include "cosim/types/cmg_types.hpp"
#include "cvode_integrator.hpp"

namespace cosim {

class CmgPlantStepper {
 public:
  // The simplified model of eq. (23).
  explicit CmgPlantStepper(CmgParameters p = {}, CvodeSettings settings = {});
  // The model make_cmg_model(model_name, p) builds; throws std::invalid_argument for an
  // unknown name.
  explicit CmgPlantStepper(const std::string& model_name, CmgParameters p = {},
                           CvodeSettings settings = {});
  // Any model; throws std::invalid_argument for a null model.
  explicit CmgPlantStepper(std::unique_ptr<CmgPlantModel> model, CvodeSettings settings = {});

  // x(t0 + h) from x(t0), with u and d held on [t0, t0 + h]. h >= 0 (h == 0 returns x).
  // Throws std::invalid_argument for h < 0, CvodeError if CVODE fails.
  CmgState step(const CmgState& x, const CmgCommand& u, const CmgDisturbance& d, double t0,
                double h);

  const CmgPlantModel& model() const noexcept { return *model_; }
  const CvodeStatistics& statistics() const noexcept { return integrator_.statistics(); }

 private:
  // The inputs held over the current step. Kept on the heap, like the model, so that the
  // integrator's RHS closure keeps pointing at them when the stepper is moved.
  struct HeldInput {
    CmgCommand u;
    CmgDisturbance d;
  };

  std::unique_ptr<CmgPlantModel> model_;
  std::unique_ptr<HeldInput> held_;
  CvodeIntegrator integrator_;
};

}  // namespace cosim

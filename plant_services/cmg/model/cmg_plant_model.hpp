#pragma once
// The common interface of the CMG + platform plant models of NASA CR-66904, so that
// CmgPlantStepper can integrate any of them: dx/dt = f(x, u, d) over the 10-state vector of
// eq. (22), with the command u and the external torques d held over a step.
//
// Units are the report's: rad, rad/s, rad/s^2 for states and commands; ft-lb for torques.

#include <string_view>

#include "cmg_parameters.hpp"
#include "cosim/types/cmg_types.hpp"

namespace cosim {

class CmgPlantModel {
 public:
  virtual ~CmgPlantModel() = default;

  // dx/dt at state x with command u (u1 = theta1_dot, u2 = theta2_dot, u3 = theta3_ddot) and
  // disturbance torques d (ft-lb, about the platform x, y, z axes, added to eq. 20).
  virtual CmgState derivatives(const CmgState& x, const CmgCommand& u,
                               const CmgDisturbance& d) const = 0;

  // The name make_cmg_model() knows the model by ("simplified", "nonlinear", ...).
  virtual std::string_view name() const noexcept = 0;

  virtual const CmgParameters& parameters() const noexcept = 0;

 protected:
  CmgPlantModel() = default;
  CmgPlantModel(const CmgPlantModel&) = default;
  CmgPlantModel& operator=(const CmgPlantModel&) = default;
};

}  // namespace cosim

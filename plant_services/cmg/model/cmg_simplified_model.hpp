#pragma once
// The simplified 10-state CMG + platform model of NASA CR-66904, eq. (23), with external
// torques on the platform added to eq. (20). Valid for gimbal angles and rates of at most a few
// degrees (degrees/s), the report's small-angle assumptions (sin x ~ x, cos x ~ 1 for theta1,
// theta2, and I11, I22 << H) behind eqs. (19), (21).
//
// Units are the report's: rad, rad/s, rad/s^2 for states and commands; ft-lb for torques;
// slug-ft^2 for inertias; ft-lb-s for H.

#include "cmg_parameters.hpp"
#include "cmg_plant_model.hpp"
#include "cosim/types/cmg_types.hpp"

namespace cosim {

class CmgSimplifiedModel final : public CmgPlantModel {
 public:
  explicit CmgSimplifiedModel(CmgParameters p = {}) : p_(p) {}

  // dx/dt of eq. (23) at state x with command u (u1 = theta1_dot, u2 = theta2_dot,
  // u3 = theta3_ddot) and disturbance torques d (ft-lb, about the platform x, y, z axes).
  CmgState derivatives(const CmgState& x, const CmgCommand& u,
                       const CmgDisturbance& d) const override;

  std::string_view name() const noexcept override { return "simplified"; }
  const CmgParameters& parameters() const noexcept override { return p_; }

 private:
  CmgParameters p_;
};

}  // namespace cosim

#pragma once
// The CMG + platform model of NASA CR-66904 with the trigonometry of the gimbal angles kept:
// the control-element torques of eqs. (110)-(112) (appendix; "the more exact equations" that
// the report puts "in place of Eqs. (19)") fed to the platform equations (20). These are the
// "original equations" on which the report says the laws designed on eq. (23) were tested.
// Gimbal inertias stay lumped in I = p.i_gimbals (the I theta3_ddot term of eq. 112); the
// other gimbal-inertia couples are in CmgGimbalInertiaModel.
//
// Units are the report's: rad, rad/s, rad/s^2 for states and commands; ft-lb for torques;
// slug-ft^2 for inertias; ft-lb-s for H.

#include "cmg_parameters.hpp"
#include "cmg_plant_model.hpp"
#include "cosim/types/cmg_types.hpp"

namespace cosim {

class CmgNonlinearModel final : public CmgPlantModel {
 public:
  explicit CmgNonlinearModel(CmgParameters p = {}) : p_(p) {}

  CmgState derivatives(const CmgState& x, const CmgCommand& u,
                       const CmgDisturbance& d) const override;

  std::string_view name() const noexcept override { return "nonlinear"; }
  const CmgParameters& parameters() const noexcept override { return p_; }

 private:
  CmgParameters p_;
};

}  // namespace cosim

#pragma once
// The CMG + platform model of NASA CR-66904 with the gimbal inertia couples: the torques about
// the three gimbal axes from Euler's equations of the gimbal bodies (eqs. 7-9, written out as
// eqs. 10-12; eqs. 16-18 are their small-angle form for the report's inertias), with the
// gimbal inertias p.inner_gimbal, p.middle_gimbal, p.outer_gimbal (I1 = diag(1, 1, 1),
// I2 = diag(1, 4, 4), I3 = diag(10, 6, 8) slug-ft^2, H = 1000 ft-lb-s), fed to eq. (20).
// With all gimbal inertias zero it is CmgNonlinearModel with i_gimbals = 0 (eqs. 110-112);
// p.i_gimbals is not used (the z-inertia comes from the matrices: I31 + I32 + I33 = 13 at zero
// gimbal angles, the report's I).
//
// Assumptions (the report's, or forced by the state of eq. 22):
//  - The platform rates are neglected in the gimbal kinematics (eq. 9 starts from
//    w3 = (0, 0, theta3_dot)), as in the report.
//  - theta1_ddot = theta2_ddot = 0: the state has no theta1_dot, theta2_dot (they are the
//    commands u1, u2, held over a step), so within a step their derivatives are zero. The
//    impulsive torques I11 du1, I22 du2 at the command jumps between steps are not modelled.
//
// Units are the report's: rad, rad/s, rad/s^2 for states and commands; ft-lb for torques;
// slug-ft^2 for inertias; ft-lb-s for H.

#include "cmg_parameters.hpp"
#include "cmg_plant_model.hpp"
#include "cmg_platform_dynamics.hpp"
#include "cosim/types/cmg_types.hpp"

namespace cosim {

class CmgGimbalInertiaModel final : public CmgPlantModel {
 public:
  explicit CmgGimbalInertiaModel(CmgParameters p = {}) : p_(p) {}

  CmgState derivatives(const CmgState& x, const CmgCommand& u,
                       const CmgDisturbance& d) const override;

  // T1, T2, T3 of eqs. (10)-(12) at x with u held (theta1_ddot = theta2_ddot = 0).
  CmgGimbalTorques torques(const CmgState& x, const CmgCommand& u) const;

  std::string_view name() const noexcept override { return "gimbal_inertia"; }
  const CmgParameters& parameters() const noexcept override { return p_; }

 private:
  CmgParameters p_;
};

}  // namespace cosim

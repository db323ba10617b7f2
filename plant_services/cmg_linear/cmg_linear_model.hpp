#pragma once
// The SDK's worked example of a plant (docs/extending.md): the CMG platform of NASA CR-66904
// linearized about zero gimbal angles and rates, eq. (23) with x7 = x8 = x9 = x10 = 0 in the
// coefficients (c9 = 1, s9 = 0, the products x7 x10, x8 x10, x7 u1, x8 u2 dropped):
//   x2' = -(H/I_x) u2,  x4' = (H/I_y) u1,  x6' = (I/I_z) u3,
//   x7' = u1,  x8' = u2,  x9' = x10,  x10' = u3.
// Every state is a chain of integrators, so a step with the command held is exact in closed form:
// no integrator. A plain class: no DDS, testable alone.
#include "cosim/types/cmg_types.hpp"

namespace cosim {

struct CmgLinearParameters {
  double h = 1000.0, ix = 40000.0, iy = 40000.0, iz = 20000.0, i_gimbals = 13.0;  // IV-C
};

class CmgLinearModel {
 public:
  explicit CmgLinearModel(CmgLinearParameters p = {}) : p_(p) {}
  // The state after `dt` seconds with `u` held (u1, u2 gimbal rates; u3 outer gimbal accel).
  CmgState step(const CmgState& x, const CmgCommand& u, double dt) const {
    CmgState n = x;
    double_integrate(n.theta_x, n.theta_x_dot, -(p_.h / p_.ix) * u.u2, dt);
    double_integrate(n.theta_y, n.theta_y_dot, (p_.h / p_.iy) * u.u1, dt);
    double_integrate(n.theta_z, n.theta_z_dot, (p_.i_gimbals / p_.iz) * u.u3, dt);
    n.theta1 += u.u1 * dt;
    n.theta2 += u.u2 * dt;
    double_integrate(n.theta3, n.theta3_dot, u.u3, dt);
    return n;
  }

 private:
  // q'' = a held for dt: q += dt q' + dt^2 a / 2, q' += dt a.
  static void double_integrate(double& q, double& q_dot, double a, double dt) {
    q += dt * q_dot + dt * dt * a / 2;
    q_dot += dt * a;
  }
  CmgLinearParameters p_;
};

}  // namespace cosim

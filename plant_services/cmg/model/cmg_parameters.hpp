#pragma once
// Physical data of the single three-gimbaled CMG and its platform, NASA CR-66904 (Kashiwagi,
// 1969). Units are the report's: ft, lb, slug, s, rad (so H in ft-lb-s, inertias in slug-ft^2).

namespace cosim {

// Principal moments of inertia of one gimbal body about its own axes 1, 2, 3 (the I_1i, I_2i,
// I_3i of eqs. 7-9 for body i), slug-ft^2. Axis 1 of the inner gimbal is the inner gimbal axis,
// axis 2 of the middle gimbal the middle gimbal axis, axis 3 of the outer gimbal the outer
// gimbal axis (= platform z); the rotor spins about axis 3 of the inner gimbal.
struct CmgBodyInertia {
  double i1 = 0.0;
  double i2 = 0.0;
  double i3 = 0.0;
};

struct CmgParameters {
  // Rotor angular momentum H = I~3 * w~ (eq. 3), "H = 1000 ft-lb-second" (data given by NASA).
  double h = 1000.0;
  // Platform principal inertias, slug-ft^2 (text after eq. 20: 40,000, 40,000 and 20,000).
  double ix = 40000.0;
  double iy = 40000.0;
  double iz = 20000.0;
  // I = I11 + I22 + I33 (eq. 19) = 1 + 4 + 8 = 13 slug-ft^2 (gimbal inertia matrices after
  // eq. 15; section IV-C uses I = 13 slug-ft^2).
  double i_gimbals = 13.0;
  // The gimbal inertia matrices "given by NASA" after eq. (15): I1 = diag(1, 1, 1) (inner gimbal
  // with the rotor's transverse inertia), I2 = diag(1, 4, 4) (middle), I3 = diag(10, 6, 8)
  // (outer), slug-ft^2. Used only by CmgGimbalInertiaModel (eqs. 10-12 / 16-18); the other
  // models lump them into i_gimbals (= I31 + I32 + I33, the z-inertia at zero gimbal angles).
  CmgBodyInertia inner_gimbal{1.0, 1.0, 1.0};
  CmgBodyInertia middle_gimbal{1.0, 4.0, 4.0};
  CmgBodyInertia outer_gimbal{10.0, 6.0, 8.0};
};

}  // namespace cosim

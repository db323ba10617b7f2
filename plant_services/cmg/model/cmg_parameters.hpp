#pragma once
// Physical data of the single three-gimbaled CMG and its platform, NASA CR-66904 (Kashiwagi,
// 1969). Units are the report's: ft, lb, slug, s, rad (so H in ft-lb-s, inertias in slug-ft^2).

namespace cosim {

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
};

}  // namespace cosim

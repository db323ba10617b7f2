#pragma once
// The heuristic feedback of NASA CR-66904, appendix: Table A-1 (the reduced system of eqs.
// 105-107: eta = 0, r = s, y10 = K r^2) and Table A-2 (the general case, eqs. 87, 88, 92), with
// the psi switching value pi/6 of the flow chart of Figure A-1 in place of the tables' pi/2.
//
//   case  condition                            w1                          w2
//   1     p <= r^2/2a,  psi = 0                -a                          -y10 s cos eta
//   2     p <  r^2/2a,  psi != 0               -a                          -a sgn psi
//   3     p >  r^2/2a,  psi = 0                +a                          -y10 s cos eta
//   4     p >= r^2/2a,  |psi| >= psi_switch    -a                          -a sgn psi
//   5     p >  r^2/2a,  0 < |psi| < psi_switch +a                          -a sgn psi
//   6     p =  r^2/2a,  0 < |psi| < psi_switch -a cos psi + y10 s sin eta  -a sgn psi
// (a = alpha; Table A-1 has -K r^3 for -y10 s cos eta and -a cos psi in case 6, which Table A-2
// reduces to when eta = 0, s = r, y10 = K r^2.) Why: case 1/3 w2 makes psi' = 0 in eq. (92)
// (or 107); case 6 w1 makes r' = -a cos psi in eq. (88), which keeps the state on the braking
// curve p = r^2/2a (p' = -r cos psi, eq. 87).
//
// OCR decisions: the tables print the case 5/6 condition as "0 < psi < pi/2" next to
// w2 = -a sgn(psi); with the sgn it can only mean 0 < |psi| (like case 4's |psi|). "a" in the
// w1 column of case 1 is alpha. The flow chart itself is not in the OCR text: its use is taken
// from the text ("psi = +-pi/6 instead of +-pi/2 ... was used in the flow chart").
// Sampled-data decisions (not in the report, whose tables use exact equalities): psi = 0 means
// |psi| <= psi_zero_band, and p = r^2/2a means |p - r^2/2a| <= curve_band * r^2/2a.
//
// Control regions: kSquare is the tables' |w1|, |w2| <= a (used for the report's Figures 14-17);
// kCircular scales the tables' (w1, w2) radially onto w1^2 + w2^2 <= a^2 when it lies outside
// (the report's Figures 12-13 used the circle for the optimal trajectories, and the text
// recommends it so that (theta1_dot, theta2_dot) is bounded by a circle; how the tables map
// onto it is not given: the radial scaling keeps each case's direction).

#include <numbers>

#include "cmg_polar_state.hpp"

namespace cosim {

enum class PolarControlRegion { kSquare, kCircular };

struct PolarTableParameters {
  double alpha = std::numbers::pi / 36.0;      // control bound, rad/s (appendix: 0.0872)
  double psi_switch = std::numbers::pi / 6.0;  // Figure A-1 (Tables print pi/2)
  double psi_zero_band = 1e-3;                 // |psi| <= this counts as psi = 0, rad
  double curve_band = 0.0;                     // relative band of p = r^2/2a (0: exact)
  PolarControlRegion region = PolarControlRegion::kSquare;
};

struct PolarTableResult {
  PolarControl w;
  int table_case = 0;  // 1..6 as in the tables; 0 at the origin (p = r = 0: w = 0)
};

// Table A-2 at (p, r, psi, s, eta, y10).
PolarTableResult polar_table_a2(double p, double r, double psi, double s, double eta, double y10,
                                const PolarTableParameters& t = {});

// Table A-1 at (p, r, psi) of the reduced system (eta = 0, s = r, y10 = K r^2).
PolarTableResult polar_table_a1(double p, double r, double psi, double k,
                                const PolarTableParameters& t = {});

}  // namespace cosim

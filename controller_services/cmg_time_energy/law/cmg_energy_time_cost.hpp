#pragma once
// The cost of eq. (25) of NASA CR-66904,
//   J = integral_{t0}^{t1} [ 2 |H u1 u2| + |I x10 u3| + k ] dt,
// over a sampled trajectory whose commands are held between samples (zero-order hold, as the
// co-simulation applies them). With k = 0 it is the gimbal energy; k weights the elapsed time.
//
// Units: H in ft-lb-s, I in slug-ft^2, rates in rad/s, u3 in rad/s^2, so the integrand is a
// power in ft-lb/s and J (k = 0) an energy in ft-lb; k in ft-lb/s.

#include <span>

#include "cosim/types/cmg_types.hpp"

namespace cosim {

struct CmgCostParameters {
  double h = 1000.0;        // rotor angular momentum H, ft-lb-s
  double i_gimbals = 13.0;  // I = I11 + I22 + I33, slug-ft^2 (eq. 19)
};

// One sample: the state at time t and the command held from t to the next sample's t.
struct CmgTrajectorySample {
  double t = 0.0;
  CmgState x;
  CmgCommand u;
};

// The integrand of eq. (25) at one instant, ft-lb/s.
double cmg_eq25_integrand(const CmgState& x, const CmgCommand& u, double k,
                          const CmgCostParameters& p = {});

// J of eq. (25) from samples[0].t to samples.back().t; the last sample's command is not used.
// Over each interval u is constant, so 2|H u1 u2| + k is constant, and x10 (x10' = u3 in eq. 23)
// is linear between the two sampled values: |x10| is integrated exactly for that linear x10
// (including a sign change inside the interval). Fewer than two samples give 0.
// Throws std::invalid_argument if the times are not strictly increasing.
double cmg_eq25_cost(std::span<const CmgTrajectorySample> samples, double k,
                     const CmgCostParameters& p = {});

}  // namespace cosim

#pragma once
// How much loop delay the LQR regulator of AI Memo 617 (eq. 6.3) tolerates at a set-point, from
// the linearised loop dx' = A dx + B du (eq. 5.5), du = -G dx(t - tau):
//
//   continuous_delay_margin: the smallest tau at which the continuous loop loses stability. The
//     characteristic equation det(I + e^{-s tau} L(s)) = 0, L(s) = G (sI - A)^{-1} B, has a root
//     s = j w exactly when an eigenvalue lambda of L(jw) has |lambda| = 1 and
//     e^{-j w tau} lambda = -1, i.e. tau = ((arg lambda - pi) mod 2 pi) / w. The crossovers
//     (|lambda(jw)| = 1) are found on a logarithmic grid of w and refined by bisection.
//   sampled_critical_delay: the same for the sampled-data loop of the co-simulation: a zero-order
//     hold of step h and a total loop delay tau = D h + f (0 <= f < h), discretised exactly:
//       x_{k+1} = e^{Ah} x_k + e^{A(h-f)} Gamma(f) u_{k-D-1} + Gamma(h-f) u_{k-D},
//       Gamma(t) = int_0^t e^{As} ds B,  u_k = -G x_k,
//     whose state (x_k and the D + 1 commands in flight) evolves by one matrix; the critical
//     delay is the smallest tau where its spectral radius reaches 1 (scanned in steps of h/10,
//     refined by bisection to 1 us), and critical_steps the largest whole number of steps that
//     is still stable. Where the delay sits (sensor or actuator) does not matter: the loop gain
//     is the same and the sampling grids differ only by a shift.
#include <Eigen/Dense>

namespace cosim {

struct ContinuousDelayMargin {
  double delay_margin_s = 0;   // +inf when no crossover exists
  double crossover_rad_s = 0;  // the w of the crossover that sets the margin
};

struct SampledCriticalDelay {
  double critical_delay_s = 0;  // smallest unstable total loop delay
  int critical_steps = 0;       // largest stable delay in whole steps
};

ContinuousDelayMargin continuous_delay_margin(const Eigen::Matrix<double, 6, 6>& A,
                                              const Eigen::Matrix<double, 6, 4>& B,
                                              const Eigen::Matrix<double, 4, 6>& G);

// Spectral radius of the sampled-data loop with step h and total delay tau.
double sampled_spectral_radius(const Eigen::Matrix<double, 6, 6>& A,
                               const Eigen::Matrix<double, 6, 4>& B,
                               const Eigen::Matrix<double, 4, 6>& G, double h, double tau);

// Throws std::runtime_error when the loop is unstable even without delay or stays stable up to
// max_delay_s.
SampledCriticalDelay sampled_critical_delay(const Eigen::Matrix<double, 6, 6>& A,
                                            const Eigen::Matrix<double, 6, 4>& B,
                                            const Eigen::Matrix<double, 4, 6>& G, double h,
                                            double max_delay_s = 1.0);

}  // namespace cosim

#include "delay_margin.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

namespace cosim {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat64 = Eigen::Matrix<double, 6, 4>;
using Mat46 = Eigen::Matrix<double, 4, 6>;

// Eigenvalues of L(jw) = G (jw I - A)^{-1} B.
Eigen::Vector4cd loop_eigenvalues(const Mat6& A, const Mat64& B, const Mat46& G, double w) {
  const Eigen::Matrix<std::complex<double>, 6, 6> M =
      std::complex<double>(0, w) * Eigen::Matrix<std::complex<double>, 6, 6>::Identity() -
      A.cast<std::complex<double>>();
  const Eigen::Matrix<std::complex<double>, 4, 4> L =
      G.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>());
  return Eigen::ComplexEigenSolver<Eigen::Matrix<std::complex<double>, 4, 4>>(L, false)
      .eigenvalues();
}

std::array<double, 4> sorted_magnitudes(const Eigen::Vector4cd& ev) {
  std::array<double, 4> m{};
  for (int i = 0; i < 4; ++i) m[static_cast<std::size_t>(i)] = std::abs(ev(i));
  std::sort(m.begin(), m.end());
  return m;
}

// exp([[A, B], [0, 0]] t) = [[e^{At}, Gamma(t)], [0, I]].
Eigen::Matrix<double, 10, 10> expm_aug(const Mat6& A, const Mat64& B, double t) {
  Eigen::Matrix<double, 10, 10> M = Eigen::Matrix<double, 10, 10>::Zero();
  M.topLeftCorner<6, 6>() = A * t;
  M.topRightCorner<6, 4>() = B * t;
  return M.exp();
}

}  // namespace

ContinuousDelayMargin continuous_delay_margin(const Mat6& A, const Mat64& B, const Mat46& G) {
  ContinuousDelayMargin best{std::numeric_limits<double>::infinity(), 0};
  const int n = 4000;
  const double w_lo = 1e-3, w_hi = 1e4;
  auto w_at = [&](int i) { return w_lo * std::pow(w_hi / w_lo, static_cast<double>(i) / n); };
  auto prev = sorted_magnitudes(loop_eigenvalues(A, B, G, w_at(0)));
  for (int i = 1; i <= n; ++i) {
    const auto cur = sorted_magnitudes(loop_eigenvalues(A, B, G, w_at(i)));
    for (std::size_t b = 0; b < 4; ++b) {
      if ((prev[b] - 1) * (cur[b] - 1) > 0) continue;
      // The b-th smallest magnitude crosses 1 in (w_{i-1}, w_i): bisect on it.
      double lo = w_at(i - 1), hi = w_at(i);
      const bool rising = prev[b] < 1;
      for (int it = 0; it < 60; ++it) {
        const double mid = std::sqrt(lo * hi);
        const bool above = sorted_magnitudes(loop_eigenvalues(A, B, G, mid))[b] > 1;
        ((above == rising) ? hi : lo) = mid;
      }
      const double w = std::sqrt(lo * hi);
      const auto ev = loop_eigenvalues(A, B, G, w);
      int k = 0;
      for (int j = 1; j < 4; ++j)
        if (std::abs(std::abs(ev(j)) - 1) < std::abs(std::abs(ev(k)) - 1)) k = j;
      double phase = std::arg(ev(k)) - std::numbers::pi;  // w tau = arg(lambda) - pi (mod 2 pi)
      phase = std::fmod(phase, 2 * std::numbers::pi);
      if (phase < 0) phase += 2 * std::numbers::pi;
      const double tau = phase / w;
      if (tau < best.delay_margin_s) best = {tau, w};
    }
    prev = cur;
  }
  return best;
}

double sampled_spectral_radius(const Mat6& A, const Mat64& B, const Mat46& G, double h,
                               double tau) {
  const int D = static_cast<int>(std::floor(tau / h + 1e-12));
  const double f = std::max(0.0, tau - D * h);
  const auto Eh = expm_aug(A, B, h), Ehf = expm_aug(A, B, h - f), Ef = expm_aug(A, B, f);
  const Mat6 Phi = Eh.topLeftCorner<6, 6>();
  const Mat64 Gam_a = Ehf.topLeftCorner<6, 6>() * Ef.topRightCorner<6, 4>();  // u_{k-D-1}
  const Mat64 Gam_b = Ehf.topRightCorner<6, 4>();                             // u_{k-D}
  // z_k = [x_k; u_{k-1}; ...; u_{k-D-1}] (D + 1 commands in flight), u_k = -G x_k.
  const int n = 6 + 4 * (D + 1);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  auto u_block = [](int lag) { return 6 + 4 * (lag - 1); };  // where u_{k-lag} sits, lag >= 1
  M.topLeftCorner(6, 6) = Phi;
  M.block(0, u_block(D + 1), 6, 4) += Gam_a;
  if (D == 0)
    M.topLeftCorner(6, 6) += -Gam_b * G;
  else
    M.block(0, u_block(D), 6, 4) += Gam_b;
  M.block(u_block(1), 0, 4, 6) = -G;  // the new u_{k}, which is u_{(k+1)-1}
  for (int lag = 2; lag <= D + 1; ++lag)
    M.block(u_block(lag), u_block(lag - 1), 4, 4).setIdentity();
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

SampledCriticalDelay sampled_critical_delay(const Mat6& A, const Mat64& B, const Mat46& G, double h,
                                            double max_delay_s) {
  if (!(h > 0)) throw std::invalid_argument("sampled_critical_delay: h must be > 0");
  if (sampled_spectral_radius(A, B, G, h, 0) >= 1)
    throw std::runtime_error(
        "the sampled-data loop is unstable even without delay at h = " + std::to_string(h) + " s");
  SampledCriticalDelay out;
  while ((out.critical_steps + 1) * h <= max_delay_s &&
         sampled_spectral_radius(A, B, G, h, (out.critical_steps + 1) * h) < 1)
    ++out.critical_steps;
  const double dt = h / 10;
  double lo = 0, hi = -1;
  for (double tau = dt; tau <= max_delay_s; tau += dt) {
    if (sampled_spectral_radius(A, B, G, h, tau) >= 1) {
      hi = tau;
      break;
    }
    lo = tau;
  }
  if (hi < 0)
    throw std::runtime_error("the sampled-data loop stays stable up to a delay of " +
                             std::to_string(max_delay_s) + " s");
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (sampled_spectral_radius(A, B, G, h, mid) >= 1 ? hi : lo) = mid;
  }
  out.critical_delay_s = 0.5 * (lo + hi);
  return out;
}

}  // namespace cosim

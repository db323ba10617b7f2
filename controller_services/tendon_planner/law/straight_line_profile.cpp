#include "straight_line_profile.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner_trajectory.hpp"
#include "time_optimal_planner.hpp"

namespace cosim {
namespace {

// The figure 6-3 basis at cell time s: w = h1 a(s) + h2 b(s) (header).
void basis(int t1, int t2, int t3, int tf, double s, double& a, double& b) {
  a = 0.0, b = 0.0;
  if (s < 0.0 || s >= tf) return;
  if (s < t1) {
    a = 1.0;
  } else if (s < t2) {
    const double f = (s - t1) / (t2 - t1);
    a = 1.0 - f, b = f;
  } else if (s < t3) {
    b = 1.0;
  } else {
    b = (tf - s) / (tf - t3);
  }
}

std::array<double, 2> split(double w, double u_max) {
  return {std::clamp(w, 0.0, u_max), std::clamp(-w, 0.0, u_max)};
}

}  // namespace

double pair_signed_current(const StraightLinePairProfile& p, int t_f, double s) {
  double a = 0.0, b = 0.0;
  basis(p.t1, p.t2, p.t3, t_f, s, a, b);
  return p.h1 * a + p.h2 * b;
}

PlanVec profile_currents(const TrajectoryProfile& p, double t) {
  PlanVec u{};
  if (!(t >= 0.0) || !(t < p.t_f) || p.steps <= 0) return u;
  const double s = t / p.dt;
  const auto a = split(pair_signed_current(p.pair12, p.steps, s), p.u_max);
  const auto b = split(pair_signed_current(p.pair34, p.steps, s), p.u_max);
  return {a[0], a[1], b[0], b[1]};
}

PlanVec profile_cell_currents(const TrajectoryProfile& p, int cell) {
  PlanVec u{};
  if (cell < 0 || cell >= p.steps) return u;
  const double s = cell;
  const auto a = split(pair_signed_current(p.pair12, p.steps, s), p.u_max);
  const auto b = split(pair_signed_current(p.pair34, p.steps, s), p.u_max);
  return {a[0], a[1], b[0], b[1]};
}

ControlSequence sample_profile(const TrajectoryProfile& p) {
  ControlSequence u(static_cast<std::size_t>(std::max(0, p.steps)));
  for (int k = 0; k < p.steps; ++k) u[static_cast<std::size_t>(k)] = profile_cell_currents(p, k);
  return u;
}

StraightLinePairProfile fit_pair_profile(const ControlSequence& controls, TendonPair pair,
                                         double u_max) {
  const int n = static_cast<int>(controls.size());
  const std::size_t ia = pair == TendonPair::k12 ? 0 : 2, ib = ia + 1;
  std::vector<double> w(controls.size());
  for (std::size_t k = 0; k < controls.size(); ++k) w[k] = controls[k][ia] - controls[k][ib];
  StraightLinePairProfile best;
  best.t1 = best.t2 = best.t3 = n;
  double best_err = std::numeric_limits<double>::infinity();
  std::vector<double> a(controls.size()), b(controls.size());
  // Fewest segments first (t1 = t2, t3 = n), so a tie keeps the simpler form.
  for (int pass = 0; pass < 2; ++pass) {
    for (int t1 = 0; t1 <= n; ++t1) {
      for (int t2 = t1; t2 <= n; ++t2) {
        for (int t3 = t2; t3 <= n; ++t3) {
          const bool simple = t1 == t2 && t3 == n;
          if ((pass == 0) != simple) continue;
          double saa = 0, sab = 0, sbb = 0, saw = 0, sbw = 0;
          for (int k = 0; k < n; ++k) {
            double ak = 0, bk = 0;
            basis(t1, t2, t3, n, k, ak, bk);
            const auto ku = static_cast<std::size_t>(k);
            a[ku] = ak, b[ku] = bk;
            saa += ak * ak, sab += ak * bk, sbb += bk * bk;
            saw += ak * w[ku], sbw += bk * w[ku];
          }
          double h1 = 0.0, h2 = 0.0;
          const double det = saa * sbb - sab * sab;
          if (det > 1e-12 * (saa * sbb + 1e-300)) {
            h1 = (saw * sbb - sbw * sab) / det;
            h2 = (sbw * saa - saw * sab) / det;
          } else if (saa > 0.0) {
            h1 = saw / saa;
          } else if (sbb > 0.0) {
            h2 = sbw / sbb;
          }
          h1 = std::clamp(h1, -u_max, u_max);
          h2 = std::clamp(h2, -u_max, u_max);
          double err = 0.0;
          for (std::size_t k = 0; k < controls.size() && err < best_err; ++k) {
            const auto c = split(h1 * a[k] + h2 * b[k], u_max);
            const double da = c[0] - controls[k][ia], db = c[1] - controls[k][ib];
            err += da * da + db * db;
          }
          if (err < best_err * (1.0 - 1e-12)) {
            best_err = err;
            best = {h1, h2, t1, t2, t3};
          }
        }
      }
    }
  }
  return best;
}

TrajectoryProfile fit_straight_line_profile(const PlanResult& plan) {
  if (plan.controls.empty()) {
    throw std::invalid_argument("fit_straight_line_profile: the plan has no controls");
  }
  TrajectoryProfile p;
  p.steps = static_cast<int>(plan.controls.size());
  p.dt = plan.dt;
  p.t_f = p.steps * p.dt;
  p.u_max = plan.u_max;
  p.theta_f = plan.theta_f;
  p.phi_f = plan.phi_f;
  p.pair12 = fit_pair_profile(plan.controls, TendonPair::k12, plan.u_max);
  p.pair34 = fit_pair_profile(plan.controls, TendonPair::k34, plan.u_max);
  return p;
}

ProfileFitError profile_fit_error(const TrajectoryProfile& p, const ControlSequence& controls) {
  if (static_cast<int>(controls.size()) != p.steps) {
    throw std::invalid_argument("profile_fit_error: controls.size() != profile steps");
  }
  ProfileFitError e;
  double all = 0.0;
  for (int k = 0; k < p.steps; ++k) {
    const PlanVec f = profile_cell_currents(p, k);
    for (std::size_t j = 0; j < 4; ++j) {
      const double d = f[j] - controls[static_cast<std::size_t>(k)][j];
      e.rms[j] += d * d;
      all += d * d;
      e.max_abs[j] = std::max(e.max_abs[j], std::abs(d));
      e.max_abs_all = std::max(e.max_abs_all, std::abs(d));
    }
  }
  if (p.steps > 0) {
    for (double& r : e.rms) r = std::sqrt(r / p.steps);
    e.rms_all = std::sqrt(all / (4.0 * p.steps));
  }
  return e;
}

PlanVec profile_terminal_error(const TrajectoryProfile& p, const TendonParameters& parameters,
                               int substeps) {
  const PlannerDynamics dyn(parameters);
  const std::vector<PlanVec> xs =
      integrate_states(dyn, PlanVec{}, sample_profile(p), PlannerGrid{p.dt, substeps});
  return {xs.back()[0] - p.theta_f, xs.back()[1] - p.phi_f, xs.back()[2], xs.back()[3]};
}

TrajectoryProfile refine_profile_levels(const TrajectoryProfile& p,
                                        const TendonParameters& parameters, int substeps) {
  if (p.steps <= 0) return p;
  using V4 = Eigen::Vector4d;
  auto set = [&](const V4& h) {
    TrajectoryProfile q = p;
    q.pair12.h1 = std::clamp(h[0], -p.u_max, p.u_max);
    q.pair12.h2 = std::clamp(h[1], -p.u_max, p.u_max);
    q.pair34.h1 = std::clamp(h[2], -p.u_max, p.u_max);
    q.pair34.h2 = std::clamp(h[3], -p.u_max, p.u_max);
    return q;
  };
  auto err = [&](const V4& h) {
    const PlanVec e = profile_terminal_error(set(h), parameters, substeps);
    return V4(e[0], e[1], e[2], e[3]);
  };
  V4 h(p.pair12.h1, p.pair12.h2, p.pair34.h1, p.pair34.h2);
  V4 e = err(h);
  if (!e.allFinite()) return p;
  double mu = 1e-6;
  for (int it = 0; it < 30 && e.norm() > 1e-9; ++it) {
    Eigen::Matrix4d jac;
    for (int j = 0; j < 4; ++j) {
      V4 hp = h;
      // Toward zero, to stay inside |h| <= u_max; signbit keeps the section 6.2 mirror images
      // (h -> -h, also for h = +-0) on mirrored paths.
      const double step = std::signbit(hp[j]) ? 1e-4 : -1e-4;
      hp[j] += step;
      jac.col(j) = (err(hp) - e) / step;
    }
    bool accepted = false;
    for (int tries = 0; tries < 12 && !accepted; ++tries, mu *= 10.0) {
      const Eigen::Matrix4d a = jac.transpose() * jac + mu * Eigen::Matrix4d::Identity();
      V4 hn = h + a.ldlt().solve(-jac.transpose() * e);
      for (int j = 0; j < 4; ++j) hn[j] = std::clamp(hn[j], -p.u_max, p.u_max);
      const V4 en = err(hn);
      if (en.allFinite() && en.squaredNorm() < e.squaredNorm()) {
        h = hn, e = en, accepted = true;
        mu = std::max(mu / 100.0, 1e-9);
      }
    }
    if (!accepted) break;
  }
  return set(h);
}

TrajectoryProfile mirror_profile(const TrajectoryProfile& p, bool negate_theta, bool negate_phi) {
  TrajectoryProfile m = p;
  if (negate_theta) {  // exchange u1 and u2: w12 -> -w12
    m.pair12.h1 = -p.pair12.h1, m.pair12.h2 = -p.pair12.h2;
    m.theta_f = -p.theta_f;
  }
  if (negate_phi) {  // exchange u3 and u4
    m.pair34.h1 = -p.pair34.h1, m.pair34.h2 = -p.pair34.h2;
    m.phi_f = -p.phi_f;
  }
  return m;
}

}  // namespace cosim

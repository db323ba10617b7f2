#pragma once
// The straight-line approximation of the open-loop time-optimal controls, AI Memo 617 section
// 4.4 (figure 4-2) and section 6.2 (figures 6-1 to 6-3): each tendon pair (1-2 and 3-4) is
// represented by the numbers h1, h2, t1, t2, t3 and the common t_f, "4 real numbers and 7
// integer numbers" per final position (section 6.2, method 1), the t's being cell counts on
// the 5 ms grid.
//
// Figures 6-1 to 6-3 did not survive the OCR. Decision (from the text and the physics): the
// two tendons of a pair are antagonists (one pulls theta or phi one way, the other the other
// way, eqs. 3.24/3.25), and two reals per pair can describe both currents only as one SIGNED
// pair current w(t): w > 0 is the pair's first tendon (1 or 3) carrying w and the second off,
// w < 0 the second tendon (2 or 4) carrying -w and the first off. Figure 6-3's general form,
// in cells s = t / dt:
//
//   w(s) = h1                                  0  <= s <  t1
//          h1 + (h2 - h1) (s - t1) / (t2 - t1)  t1 <= s <  t2   (a ramp; t1 == t2: a jump)
//          h2                                  t2 <= s <  t3
//          h2 (t_f - s) / (t_f - t3)            t3 <= s <  t_f  (a ramp to zero; t3 == t_f: none)
//
// with 0 <= t1 <= t2 <= t3 <= t_f and |h1|, |h2| <= u_max. The bang-bang pair of figure 6-2
// (one switch, eqs. 3.24/3.25) is h1 = -+u_max, h2 = +-u_max, t1 = t2 = the switch cell, t3 =
// t_f; the non-bang-bang pair of figure 6-1 (full one way, a ramp through zero, full the other
// way, a tail towards the hold currents, figure 4-1) uses all of them. The currents are
// u_first = clamp(w, 0, u_max), u_second = clamp(-w, 0, u_max).
//
// The symmetries of section 6.2 ("exchange u1(t) and u2(t)", "exchange u3(t) and u4(t)") are
// sign changes of h1, h2 of that pair in this form: mirror_profile().
//
// Applied on the control grid with a zero-order hold, cell k carries currents(k dt) (the value
// at the cell's start); fit_straight_line_profile() fits exactly that sampled sequence.
//
// Units: SI (A, s, rad).

#include <array>

#include "planner_types.hpp"
#include "tendon_types.hpp"

namespace cosim {

struct PlanResult;

// One pair in figure 6-3's form (the pair's t_f is the profile's `steps`).
struct StraightLinePairProfile {
  double h1 = 0.0;  // A, signed (see above)
  double h2 = 0.0;  // A, signed
  int t1 = 0;       // cells
  int t2 = 0;       // cells
  int t3 = 0;       // cells
};

// The open-loop phase-1 control for one target (section 6.4): both pairs, t_f, and the target
// it was planned for.
struct TrajectoryProfile {
  StraightLinePairProfile pair12;  // u1 (w > 0), u2 (w < 0)
  StraightLinePairProfile pair34;  // u3 (w > 0), u4 (w < 0)
  int steps = 0;                   // t_f in cells (T_min of the plan)
  double dt = 0.005;               // s, the cell
  double t_f = 0.0;                // s, steps * dt
  double u_max = 4.4;              // A, the clamp
  double theta_f = 0.0;            // rad, the target the profile drives to (from upright rest)
  double phi_f = 0.0;              // rad
};

// w(s) of the pair at cell time s (a real number of cells) for a pair ending at t_f cells; 0
// for s < 0 or s >= t_f.
double pair_signed_current(const StraightLinePairProfile& p, int t_f, double s);

// The 4 currents (I1..I4, A) at time t (s), clamped to [0, u_max]; all zero for t < 0 and for
// t >= t_f (phase 1 is over, section 6.4: the regulator takes over).
PlanVec profile_currents(const TrajectoryProfile& p, double t);
// The currents held over cell k: profile_currents(p, k dt).
PlanVec profile_cell_currents(const TrajectoryProfile& p, int cell);
// All cells 0 .. steps - 1 (an N x 4 ControlSequence, as a PlanResult's controls).
ControlSequence sample_profile(const TrajectoryProfile& p);

// Least-squares fit of one pair of an N x 4 control sequence (N = controls.size()): every
// 0 <= t1 <= t2 <= t3 <= N is tried, h1 and h2 solved by linear least squares on the sampled
// w(k), k = 0 .. N - 1, against u_first - u_second, then clamped to [-u_max, u_max]; the best
// (least squared error of the clamped currents) wins, ties to the fewest segments.
StraightLinePairProfile fit_pair_profile(const ControlSequence& controls, TendonPair pair,
                                         double u_max);
// Both pairs of a plan; steps, dt, t_f, u_max and the target from the plan. Throws
// std::invalid_argument for a plan with no controls.
TrajectoryProfile fit_straight_line_profile(const PlanResult& plan);

// The fitted form reproduces the currents, not the end state: a least-squares fit can drop a
// short brake at the end and leave a rate error of some tenths of a rad/s. This keeps the
// integer times and adjusts the 4 reals (h1, h2 of both pairs, |h| <= u_max) by damped
// Gauss-Newton so that the reduced model (eq. 2.60, the planner's RK4 grid with `substeps`),
// driven by sample_profile() from upright rest, ends as close as it can to (theta_f, phi_f) at
// rest (J = 1/2 |x(t_f) - x_f|^2, rad and rad/s alike). Returns p unchanged when it has no
// steps. TrajectoryTable::build() stores refined profiles.
TrajectoryProfile refine_profile_levels(const TrajectoryProfile& p,
                                        const TendonParameters& parameters = {}, int substeps = 2);
// x(t_f) - x_f of the reduced model driven by sample_profile(p) from upright rest.
PlanVec profile_terminal_error(const TrajectoryProfile& p, const TendonParameters& parameters = {},
                               int substeps = 2);

// How well a profile reproduces controls (cell by cell, A): per tendon RMS and max abs error,
// and over all four.
struct ProfileFitError {
  PlanVec rms{};
  PlanVec max_abs{};
  double rms_all = 0.0;
  double max_abs_all = 0.0;
};
// controls.size() must equal p.steps (std::invalid_argument).
ProfileFitError profile_fit_error(const TrajectoryProfile& p, const ControlSequence& controls);

// Section 6.2: the profile for (-theta_f, phi_f) exchanges u1 and u2, for (theta_f, -phi_f)
// exchanges u3 and u4, for (-theta_f, -phi_f) both. Returns the profile with those exchanges
// and theta_f / phi_f negated accordingly.
TrajectoryProfile mirror_profile(const TrajectoryProfile& p, bool negate_theta, bool negate_phi);

}  // namespace cosim

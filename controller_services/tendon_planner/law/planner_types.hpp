#pragma once
// Value types of the time-optimal planner (AI Memo 617, chapters 3-4) on the reduced 4-state
// tendon-arm model x = (theta, phi, theta_dot, phi_dot) of eq. (2.60) and the control
// u = (I1, I2, I3, I4) of eq. (2.47).
//
// Units: SI (rad, rad/s, A, s).

#include <array>
#include <vector>

namespace cosim {

// A 4-vector: a reduced state (theta, phi, theta_dot, phi_dot), a costate, or four currents.
using PlanVec = std::array<double, 4>;
// Row i, column j: d f_i / d (x or u)_j.
using PlanMat = std::array<PlanVec, 4>;

// Piecewise-constant controls: cell k holds u_k on [k dt, (k+1) dt) (the memo's 5 ms grid).
using ControlSequence = std::vector<PlanVec>;

// The two antagonistic pairs of section 3.4 (eqs. 3.24, 3.25): 1-2 mainly drives theta, 3-4
// mainly drives phi (section 4.3).
enum class TendonPair { k12 = 0, k34 = 1 };

inline const char* to_string(TendonPair p) noexcept { return p == TendonPair::k12 ? "12" : "34"; }

}  // namespace cosim

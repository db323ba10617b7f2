#pragma once
// The `target` setting of the tendon-arm controllers, shared by the tendon_two_phase service and
// the run metrics (orchestrator/src/tendon_run_metrics.cpp), so both read the same set-point:
// {alpha, beta, psi} in degrees (figure 2-4, the memo's chapter 6 description) or
// {theta, phi, psi} in radians (figure 2-3). Missing components are 0.
#include "cosim/core/settings.hpp"
#include "tendon_setpoint.hpp"

namespace cosim {

// `target` is the settings node of the target mapping (settings.child("target")). Fails through
// Settings::fail (file:line) when both angle sets are given.
TendonJointSetpoint tendon_target_from(const Settings& target);

}  // namespace cosim

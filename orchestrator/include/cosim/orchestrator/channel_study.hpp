#pragma once
// `cosim study channels`: what the impairment channels do to the two reports' loops, from real
// co-simulation runs: the tendon arm's LQR at upright with a fractional delay in the actuator or
// in the sensor (deploy/scenarios/tendon_delay.yaml), and the CMG time-optimal law with a jittery,
// lossy sensor (cmg_jitter.yaml) beside the ideal sensor. Tables and PNGs.
#include "cosim/orchestrator/cmg_studies.hpp"  // StudyOptions

namespace cosim {

int channel_study(const StudyOptions& o);

}  // namespace cosim

#pragma once
// The delay studies of both reports as presets over `cosim sweep` (sweep_command.hpp): each runs
// its sweeps or bisections as real, isolated co-simulations, prints its table, and writes it
// (Markdown and gnuplot data) and a PNG into the study directory. Return an exit code.
#include "cosim/orchestrator/cmg_studies.hpp"  // StudyOptions

namespace cosim {

// `cosim study limit_cycle`: the CMG time-optimal law's limit cycle against the sensor delay
// (0-50 ms), actuator limits off and on, with jitter of the same mean and with 5 % loss, beside
// the alpha_bar tau^2 scaling (NASA CR-66904 section IV-F's open question).
int cmg_limit_cycle_study(const StudyOptions& o);

// `cosim study delay_margin`: the tendon arm LQR's co-simulated delay boundary (bisection) beside
// the analytic continuous and sampled-data margins: at upright (actuator and sensor, h = 5 and
// 1 ms), at five workspace positions, and what a uniform jitter costs (AI Memo 617 eq. 6.3).
int tendon_delay_margin_study(const StudyOptions& o);

}  // namespace cosim

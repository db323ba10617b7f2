#pragma once
// Tendon-arm studies from real co-simulation runs (`cosim study NAME`), like cmg_studies.hpp.
#include "cosim/orchestrator/cmg_studies.hpp"  // StudyOptions

namespace cosim {

// AI Memo 617 figure 6-8: the two-phase controller (chapter 6) from upright to three targets,
// in table and online mode: a PNG of the angles against time and a comparison table.
int tendon_move_study(const StudyOptions& o);

}  // namespace cosim

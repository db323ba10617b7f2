#pragma once
// The memo's tables (AI Memo 617 sections 6.2-6.3) as the services that plan from them read
// them (tendon_two_phase in table mode, tendon_planner with `planner: table`), with the same
// settings and the same one-line errors:
//
//   table       a trajectory table file made by `tendon_design table` (absent: built now)
//   gain_table  its gain table file (absent: built now)
//
// Tables built at start use the partition of figure 6-4 (workspace_partition.hpp) and take a
// few seconds.
#include <memory>
#include <string>

#include "cosim/core/settings.hpp"
#include "table_plan_source.hpp"

namespace cosim {

// Loads or builds both tables; `note` gets one line for the run's events ("; tables (...)
// loaded in 3.1 ms"). Fails the setting that gave a file that cannot be used.
std::shared_ptr<const TablePlanSource> table_plan_source_from(const Settings& s,
                                                              const PlannerOptions& planner,
                                                              const TendonLqrOptions& lqr,
                                                              std::string& note);

}  // namespace cosim

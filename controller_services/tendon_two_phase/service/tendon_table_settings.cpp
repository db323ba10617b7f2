#include "tendon_table_settings.hpp"

#include <chrono>
#include <cstdio>

#include "full_tendon_model.hpp"

namespace cosim {

std::shared_ptr<const TablePlanSource> table_plan_source_from(const Settings& s,
                                                              const PlannerOptions& planner,
                                                              const TendonLqrOptions& lqr,
                                                              std::string& note) {
  GainTableOptions go;
  go.lqr = lqr;
  const std::string traj_path = s.get_string("table", "");
  const std::string gain_path = s.get_string("gain_table", "");
  const auto partition = WorkspacePartition::memo_figure_6_4();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    TrajectoryTable traj = traj_path.empty() ? TrajectoryTable::build(partition, planner)
                                             : TrajectoryTable::load(traj_path);
    GainTable gains = gain_path.empty() ? GainTable::build(FullTendonModel{}, traj.partition(), go)
                                        : GainTable::load(gain_path);
    char n[200];
    std::snprintf(
        n, sizeof(n), "; tables (%s, %d regions) %s in %.1f ms",
        traj.partition().to_string().c_str(), traj.partition().region_count(),
        traj_path.empty() && gain_path.empty()   ? "built at start"
        : traj_path.empty() || gain_path.empty() ? "built / loaded"
                                                 : "loaded",
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    note = n;
    return std::make_shared<TablePlanSource>(std::move(traj), std::move(gains));
  } catch (const std::exception& e) {
    s.fail(traj_path.empty() && !gain_path.empty() ? "gain_table" : "table",
           std::string("cannot use the tables: ") + e.what());
  }
}

}  // namespace cosim

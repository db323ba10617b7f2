#include "table_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include "full_tendon_model.hpp"
#include "gain_table.hpp"
#include "trajectory_table.hpp"

namespace cosim {
namespace {

struct TableArgs {
  std::string out;
  std::string partition = "15:1,45:8";
  double u_max = 4.4, k = 7.0, rho = 0.2;
  std::string method = "fast";
};

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

void register_table_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<TableArgs>();
  auto* cmd = app.add_subcommand(
      "table", "chapter 6 tables: trajectory_table.json and gain_table.json in --out DIR");
  cmd->add_option("--out", args->out, "output directory (created if missing)")->required();
  cmd->add_option("--partition", args->partition,
                  "rings OUTER_DEG:SECTORS,... [;edges] (default: the figure 6-4 reading)")
      ->capture_default_str();
  cmd->add_option("--umax", args->u_max, "current bound u_max (A)")->capture_default_str();
  cmd->add_option("--k", args->k, "sum of the steady-state currents (A, eq. 5.14)")
      ->capture_default_str();
  cmd->add_option("--rho", args->rho, "R = rho I (section 5.3)")->capture_default_str();
  cmd->add_option("--method", args->method, "planner: fast or memo")
      ->check(CLI::IsMember({"fast", "memo"}))
      ->capture_default_str();
  cmd->callback([args, exit_code] {
    WorkspacePartition partition;
    try {
      partition = WorkspacePartition::parse(args->partition);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tendon_design table: --partition: %s\n", e.what());
      *exit_code = 2;
      return;
    }
    try {
      std::filesystem::create_directories(args->out);
      PlannerOptions po;
      po.u_max = args->u_max;
      po.method =
          args->method == "memo" ? PlannerMethod::kMemoConjugateGradient : PlannerMethod::kFast;
      std::printf("partition %s: %d regions, %zu planned (first quadrant)\n",
                  partition.to_string().c_str(), partition.region_count(),
                  TrajectoryTable::planned_regions(partition).size());
      std::printf(
          "region  alpha   beta   theta_f   phi_f  steps  t_f(s)  "
          "pair12 (h1 h2 t1 t2 t3)         pair34 (h1 h2 t1 t2 t3)        fit rms/max (A)\n");
      const auto t0 = std::chrono::steady_clock::now();
      const TrajectoryTable traj =
          TrajectoryTable::build(partition, po, [&](int, int, const TrajectoryTableEntry& e) {
            const WorkspaceRegion g = partition.region(e.region);
            const TrajectoryProfile& p = e.profile;
            std::printf(
                "%5d %6.1f %6.1f %8.4f %8.4f %5d %7.3f  %+5.2f %+5.2f %2d %2d %2d  "
                "%+5.2f %+5.2f %2d %2d %2d  %.3f/%.3f%s\n",
                e.region, g.center.alpha / kDeg, g.center.beta / kDeg, p.theta_f, p.phi_f, p.steps,
                p.t_f, p.pair12.h1, p.pair12.h2, p.pair12.t1, p.pair12.t2, p.pair12.t3, p.pair34.h1,
                p.pair34.h2, p.pair34.t1, p.pair34.t2, p.pair34.t3, e.fit.rms_all,
                e.fit.max_abs_all, e.reached ? "" : "  (NOT reached)");
          });
      const double traj_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string traj_path = (std::filesystem::path(args->out) / "trajectory_table.json");
      traj.save(traj_path);

      GainTableOptions go;
      go.lqr.k = args->k;
      go.lqr.rho = args->rho;
      const auto t1 = std::chrono::steady_clock::now();
      const FullTendonModel model;
      const GainTable gains = GainTable::build(model, partition, go);
      const double gain_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      const std::string gain_path = (std::filesystem::path(args->out) / "gain_table.json");
      gains.save(gain_path);
      std::printf(
          "gains: upright main components + cross components of %zu regions "
          "(quadrants 1-2; 3-4 by the section 6.3 rule), k = %g A, rho = %g\n",
          gains.entries().size(), args->k, args->rho);
      std::printf("wrote %s (%.2f s planning, %s method)\n", traj_path.c_str(), traj_s,
                  args->method.c_str());
      std::printf("wrote %s (%.2f s)\n", gain_path.c_str(), gain_s);
      *exit_code = 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tendon_design table: %s\n", e.what());
      *exit_code = 1;
    }
  });
}

}  // namespace cosim

#include "cosim/orchestrator/sweep_command.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "cosim/core/duration.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/signal_flag.hpp"
#include "cosim/core/step_graph.hpp"
#include "cosim/orchestrator/gnuplot.hpp"
#include "cosim/orchestrator/placement_flags.hpp"
#include "cosim/orchestrator/run_directory.hpp"
#include "cosim/orchestrator/run_metrics.hpp"
#include "cosim/orchestrator/shell_command.hpp"
#include "cosim/orchestrator/sweep_plan.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

std::string quoted(const std::string& s) { return shell_quoted(s); }

std::vector<Override> point_overrides(const SweepRequest& rq,
                                      const std::vector<std::string>& point_sets) {
  std::vector<Override> ov;
  for (const auto& s : rq.sets) ov.push_back(parse_override(s));
  for (const auto& s : point_sets) ov.push_back(parse_override(s));
  return ov;
}

// Checks a point's scenario before anything runs: its keys, values, wiring and types. What a
// participant's own set-up refuses (an initial state outside the arm's domain, a model it does
// not know) is that point's outcome, a failed row: a sweep may well cross such a boundary.
void validate_point(const SweepRequest& rq, const std::vector<std::string>& point_sets) {
  StepGraph::build(load_scenario_file(rq.scenario_path, point_overrides(rq, point_sets)));
}

// A grid of at least this many runs says that it checks them (and every this many, how far).
constexpr std::size_t kPointsToTellChecking = 500;

// Refuses, before any run, a metric (--plot, --until) that no run of the point could report:
// a results.csv column of every run (steps_per_s, wall_s, the grid keys) or a metric of the
// scenario's plant (metric_columns).
void check_metric(const SweepRequest& rq, const std::vector<std::string>& point_sets,
                  const std::vector<std::string>& grid_keys, const std::string& option,
                  const std::string& metric) {
  std::vector<std::string> known = {"steps_per_s", "wall_s"};
  known.insert(known.end(), grid_keys.begin(), grid_keys.end());
  const Scenario sc = load_scenario_file(rq.scenario_path, point_overrides(rq, point_sets));
  if (std::find(known.begin(), known.end(), metric) != known.end() || is_metric_column(sc, metric))
    return;
  const auto plant = metric_columns(sc);
  known.insert(known.end(), plant.begin(), plant.end());
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument(option + ": no run of " + rq.scenario_path + " reports '" + metric +
                              "' (its results.csv columns: " + list + ")");
}

// The resolved scenario the point's run writes as its scenario.yaml (the run's own sc.to_yaml()).
std::string resolved_scenario(const SweepRequest& rq, const SweepPoint& p) {
  return load_scenario_file(rq.scenario_path, point_overrides(rq, p.overrides())).to_yaml();
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs points, `jobs` at a time, skipping those completed in an earlier sweep of the same DIR.
class SweepExecutor {
 public:
  SweepExecutor(const SweepRequest& rq, std::vector<std::string> grid_keys)
      : rq_(rq), grid_keys_(std::move(grid_keys)), bin_(executable_dir()) {}

  // The results rows of `points`, in their order.
  std::vector<nlohmann::json> run(const std::vector<SweepPoint>& points) {
    rows_.assign(points.size(), nlohmann::json());
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto m = read_json_file(run_dir(points[i]) / "manifest.json");
      // Done before only if it ran this point: the same resolved scenario (the --set values, the
      // scenario file's contents) on the same placement; anything else runs again.
      const bool same =
          m && m->value("status", "") == "completed" && m->value("dds", "") == rq_.dds &&
          read_text(run_dir(points[i]) / "scenario.yaml") == resolved_scenario(rq_, points[i]);
      if (same) {
        rows_[i] = result_row(points[i], m, "");
        ++skipped_;
      } else {
        if (m && m->value("status", "") == "completed" && !rq_.quiet)
          std::fprintf(stderr,
                       "[sweep] %s: its run in %s was of another scenario or --dds: again\n",
                       points[i].name.c_str(), run_dir(points[i]).c_str());
        todo.push_back(i);
      }
    }
    total_ += points.size();
    done_ += points.size() - todo.size();
    const int jobs = std::max(1, rq_.jobs);
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> workers;
    for (int w = 0; w < std::min<int>(jobs, static_cast<int>(todo.size())); ++w)
      workers.emplace_back([&] {
        for (std::size_t t; !signal_flag().raised() && (t = next++) < todo.size();) {
          const std::size_t i = todo[t];
          nlohmann::json row = run_one(points[i]);
          std::lock_guard<std::mutex> lock(mu_);
          rows_[i] = std::move(row);
          ++done_;
          if (rows_[i]["status"] != "completed") ++failed_;
          write_results_locked();
          progress_locked();
        }
      });
    // Until the workers are done: a signal to the sweep is passed on to the runs going on.
    std::atomic<bool> joined{false};
    std::thread forwarder([&] {
      bool forwarded = false;
      while (!joined.load()) {
        if (signal_flag().raised() && !forwarded) {
          forward_signal();
          forwarded = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
    for (auto& w : workers) w.join();
    joined = true;
    forwarder.join();
    write_results_locked();
    history_.insert(history_.end(), rows_.begin(), rows_.end());
    return rows_;
  }

  int failed() const { return failed_; }
  int skipped() const { return skipped_; }

  // A SIGINT or SIGTERM the sweep got (signal_flag) passed on to every run going on: each ends
  // as `cosim run` does on it (aborted, its completed steps on disk, a manifest), its row is
  // written, and no further point starts. A signal to the sweep's pid alone left them running.
  void forward_signal() {
    std::lock_guard<std::mutex> lock(children_mu_);
    for (const pid_t pid : children_) ::kill(pid, signal_flag().signal_number());
  }

 private:
  // `sh -c COMMAND` (which execs cosim run, so the child's pid is the run's) as a child of ours
  // whose pid forward_signal() knows while it runs.
  ShellResult run_tracked(const std::string& command) const {
    const pid_t pid = ::fork();
    if (pid < 0) return {127, std::string("fork failed: ") + std::strerror(errno)};
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    {
      std::lock_guard<std::mutex> lock(children_mu_);
      children_.insert(pid);
    }
    int st = 0;
    while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    {
      std::lock_guard<std::mutex> lock(children_mu_);
      children_.erase(pid);
    }
    return {WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st), ""};
  }

  fs::path run_dir(const SweepPoint& p) const { return fs::path(rq_.out_dir) / "runs" / p.name; }

  nlohmann::json run_one(const SweepPoint& p) const {
    const fs::path dir = run_dir(p);
    fs::create_directories(dir.parent_path());
    std::string cmd = quoted(bin_ + "/cosim") + " run " + quoted(rq_.scenario_path) + " --quiet " +
                      placement_flags(rq_.dds) + " --out " + quoted(dir.string());
    for (const auto& s : rq_.sets) cmd += " --set " + quoted(s);
    for (const auto& s : p.overrides()) cmd += " --set " + quoted(s);
    const ShellResult r =
        run_tracked("exec " + cmd + " > " + quoted(dir.string() + ".out") + " 2>&1");
    std::string failure;
    if (r.exit_code != 0) {
      std::ifstream in(dir.string() + ".out");
      std::string line, last;
      while (std::getline(in, line))
        if (line.rfind("error: ", 0) == 0) last = line.substr(7);
      failure = "exit " + std::to_string(r.exit_code) + (last.empty() ? "" : ": " + last);
    }
    return result_row(p, read_json_file(dir / "manifest.json"), failure);
  }

  // Every row known so far: earlier batches (a bisection's steps), then this batch's in point
  // order; rewritten after each run, so an interrupted sweep leaves its completed rows.
  void write_results_locked() const {
    std::vector<nlohmann::json> rows = history_;
    for (const auto& r : rows_)
      if (!r.is_null()) rows.push_back(r);
    std::ofstream(fs::path(rq_.out_dir) / "results.csv") << results_csv(grid_keys_, rows);
  }

  void progress_locked() const {
    if (rq_.quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t ran = done_ - static_cast<std::size_t>(skipped_);
    const double eta =
        ran ? elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_) : 0.0;
    std::fprintf(stderr, "[sweep] %zu/%zu runs done, %d failed, elapsed %.0f s, ETA %.0f s\n",
                 done_, total_, failed_, elapsed, eta);
  }

  const SweepRequest& rq_;
  std::vector<std::string> grid_keys_;
  std::string bin_;
  std::vector<nlohmann::json> rows_;
  std::vector<nlohmann::json> history_;  // rows of earlier batches
  std::mutex mu_;
  mutable std::mutex children_mu_;
  mutable std::set<pid_t> children_;  // runs going on (run_tracked)
  std::size_t done_ = 0, total_ = 0;
  int failed_ = 0, skipped_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// A grid value as an x coordinate: a duration in seconds, a number as is; NAN otherwise.
double as_x(const std::string& v) {
  try {
    return static_cast<double>(parse_user_duration(v)) * 1e-9;  // 2ms; a bare 2 is a number
  } catch (const std::invalid_argument&) {
  }
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if (used == v.size()) return d;
  } catch (const std::exception&) {
  }
  return NAN;
}

// The summary table (mean and spread of `metric` over seeds per grid point) and, with --plot,
// a PNG of the metric against one key, one curve per value of the other keys.
void summarize(const SweepRequest& rq, const std::vector<GridAxis>& axes,
               const std::vector<SweepPoint>& points, const std::vector<nlohmann::json>& rows,
               const std::string& metric, const std::string& plot_key) {
  struct Cell {
    std::vector<double> values;
    int runs = 0, completed = 0;
  };
  std::map<std::vector<std::string>, Cell> cells;  // grid values -> cell, in grid order
  std::vector<std::vector<std::string>> order;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::string> key;
    for (const auto& kv : points[i].values) key.push_back(kv.second);
    if (!cells.count(key)) order.push_back(key);
    Cell& c = cells[key];
    ++c.runs;
    if (rows[i].value("status", "") == "completed") ++c.completed;
    if (const auto v = Predicate::lookup(rows[i], metric)) c.values.push_back(*v);
  }
  std::printf("\n");
  for (const auto& a : axes) std::printf("%-18s ", a.key.c_str());
  std::printf("%5s %9s %14s %12s\n", "runs", "completed", (metric + " mean").c_str(), "sd");
  for (const auto& key : order) {
    const Cell& c = cells[key];
    for (const auto& v : key) std::printf("%-18s ", v.c_str());
    std::printf("%5d %9d %14.6g %12.3g", c.runs, c.completed, mean_of(c.values), sd_of(c.values));
    // A run whose metric is null (never settled) or absent is not in the mean: say so.
    if (static_cast<int>(c.values.size()) < c.runs)
      std::printf("  (over %zu of %d runs)", c.values.size(), c.runs);
    std::printf("\n");
  }
  if (rq.plot.empty() || axes.empty()) return;
  std::size_t xi = 0;
  for (std::size_t i = 0; i < axes.size(); ++i)
    if (axes[i].key == plot_key) xi = i;
  // One data block per combination of the other keys.
  std::map<std::vector<std::string>, std::vector<std::vector<std::string>>> curves;
  for (const auto& key : order) {
    std::vector<std::string> other = key;
    other.erase(other.begin() + static_cast<std::ptrdiff_t>(xi));
    curves[other].push_back(key);
  }
  std::string dat, plot;
  int block = 0;
  for (const auto& [other, keys] : curves) {
    std::string title;
    for (std::size_t i = 0, j = 0; i < axes.size(); ++i)
      if (i != xi) title += (title.empty() ? "" : ", ") + axes[i].key + "=" + other[j++];
    dat += "# " + (title.empty() ? metric : title) + "\n";
    std::size_t n = 0;
    for (const auto& key : keys) {
      const Cell& c = cells[key];
      double x = as_x(key[xi]);
      if (std::isnan(x)) x = static_cast<double>(n);
      ++n;
      char line[160];
      std::snprintf(line, sizeof(line), "%.10g %.10g %.10g\n", x, mean_of(c.values),
                    sd_of(c.values));
      dat += line;
    }
    dat += "\n\n";
    plot += std::string(block ? ", " : "") +
            gnuplot_string((fs::path(rq.out_dir) / "plot.dat").string()) + " index " +
            std::to_string(block) + " using 1:2:3 with yerrorlines title " +
            gnuplot_string(title.empty() ? metric : title);
    ++block;
  }
  std::ofstream(fs::path(rq.out_dir) / "plot.dat") << dat;
  const fs::path png = fs::path(rq.out_dir) / (metric + "_vs_" + axes[xi].key + ".png");
  // Every text through gnuplot_string: an --out or a grid value with a quote stays one string.
  const std::string script =
      "set terminal pngcairo size 900,600 noenhanced\nset output " + gnuplot_string(png.string()) +
      "\nset title " +
      gnuplot_string(metric + " against " + axes[xi].key + " (mean and sd over seeds)") +
      "\nset xlabel " + gnuplot_string(axes[xi].key) + "\nset ylabel " + gnuplot_string(metric) +
      "\nset grid\nset key outside right\nplot " + plot + "\n";
  run_gnuplot((fs::path(rq.out_dir) / "plot.gp").string(), script);
  std::printf("plot: %s\n", png.c_str());
}

std::vector<std::uint64_t> seeds_of(const SweepRequest& rq) {
  if (!rq.seed_list.empty()) return parse_seed_list(rq.seed_list);
  if (rq.seeds > 0) {
    std::vector<std::uint64_t> s;
    for (int i = 1; i <= rq.seeds; ++i) s.push_back(static_cast<std::uint64_t>(i));
    return s;
  }
  std::vector<Override> ov;
  for (const auto& s : rq.sets) ov.push_back(parse_override(s));
  return {load_scenario_file(rq.scenario_path, ov).seed};
}

SweepOutcome grid_sweep(const SweepRequest& rq) {
  std::vector<GridAxis> axes;
  std::set<std::string> keys;
  for (const auto& g : rq.grids) {
    axes.push_back(parse_grid(g));
    if (!keys.insert(axes.back().key).second)
      throw std::invalid_argument("--grid " + axes.back().key + " is given twice");
  }
  const auto seeds = seeds_of(rq);
  const auto points = expand_grid(axes, seeds);
  // Every point, before anything runs (the error names the point's --set that caused it).
  // A large grid takes a while: say so, and how far it is.
  const bool tell = !rq.quiet && points.size() >= kPointsToTellChecking;
  if (tell) std::fprintf(stderr, "[sweep] checking %zu runs before any starts\n", points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    validate_point(rq, points[i].overrides());
    if (tell && (i + 1) % kPointsToTellChecking == 0 && i + 1 < points.size())
      std::fprintf(stderr, "[sweep] checked %zu of %zu\n", i + 1, points.size());
  }
  std::string metric, plot_key = axes.empty() ? "" : axes.front().key;
  if (!rq.plot.empty()) {
    const auto colon = rq.plot.find(':');
    metric = rq.plot.substr(0, colon);
    if (colon != std::string::npos) plot_key = rq.plot.substr(colon + 1);
    if (!keys.count(plot_key))
      throw std::invalid_argument("--plot " + rq.plot + ": '" + plot_key + "' is not a --grid key");
  }
  std::vector<std::string> grid_keys;
  for (const auto& a : axes) grid_keys.push_back(a.key);
  if (!metric.empty()) check_metric(rq, points.front().overrides(), grid_keys, "--plot", metric);
  if (!rq.quiet)
    std::fprintf(stderr, "[sweep] %zu runs (%zu grid points x %zu seeds), %d at a time, into %s\n",
                 points.size(), points.size() / seeds.size(), seeds.size(), rq.jobs,
                 rq.out_dir.c_str());
  SweepExecutor ex(rq, grid_keys);
  const auto rows = ex.run(points);
  // Interrupted: the points never started have no row; results.csv has the others.
  if (signal_flag().raised()) return {130, rows, nullptr};
  if (!metric.empty()) {
    bool reported = false;
    for (const auto& r : rows) reported |= Predicate::lookup(r, metric).has_value();
    if (!reported)
      throw std::invalid_argument("--plot: no run reports '" + metric +
                                  "' (see the columns of results.csv)");
  }
  if (rq.summary) {
    summarize(rq, axes, points, rows, metric.empty() ? "steps_per_s" : metric, plot_key);
    std::printf(
        "%zu runs: %zu completed, %d not (%d already done before this sweep); results: %s\n",
        rows.size(), rows.size() - static_cast<std::size_t>(ex.failed()), ex.failed(), ex.skipped(),
        (fs::path(rq.out_dir) / "results.csv").c_str());
  }
  return {ex.failed() ? 1 : 0, rows, nullptr};
}

SweepOutcome bisect_sweep(const SweepRequest& rq) {
  const BisectRange range = parse_bisect(rq.bisect);
  if (rq.tol.empty()) throw std::invalid_argument("--bisect needs --tol");
  if (rq.until.empty()) throw std::invalid_argument("--bisect needs --until 'METRIC OP VALUE'");
  const BisectValue tol = parse_tolerance(rq.tol, range);
  const Predicate pred = parse_predicate(rq.until);
  const auto seeds = seeds_of(rq);
  if (seeds.size() != 1)
    throw std::invalid_argument(
        "--bisect runs one seed (--seed-list S, or the scenario's): its "
        "boundary is one run's; got " +
        std::to_string(seeds.size()) + " seeds");
  const std::uint64_t seed = seeds.front();
  auto point = [&](const BisectValue& v) {
    SweepPoint p{{{range.key, v.text()}}, seed, ""};
    p.name = point_name(p.values, seed);
    return p;
  };
  validate_point(rq, point(range.lo).overrides());
  validate_point(rq, point(range.hi).overrides());
  check_metric(rq, point(range.lo).overrides(), {range.key}, "--until", pred.metric);
  SweepExecutor ex(rq, {range.key});
  nlohmann::json tried = nlohmann::json::array();
  auto holds_at = [&](const std::vector<BisectValue>& values) {
    std::vector<SweepPoint> pts;
    for (const auto& v : values) pts.push_back(point(v));
    const auto rows = ex.run(pts);
    std::vector<bool> out;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto x = Predicate::lookup(rows[i], pred.metric);
      if (!x)
        throw std::invalid_argument("--until: run " + pts[i].name + " reports no '" + pred.metric +
                                    "' (status " + rows[i].value("status", "?") +
                                    "; see the columns of results.csv)");
      out.push_back(pred.holds(*x));
      tried.push_back({{"value", values[i].text()},
                       {"seconds_or_number", values[i].as_double()},
                       {"run", pts[i].name},
                       {"status", rows[i]["status"]},
                       {"metric", *x},
                       {"holds", out.back()}});
      if (!rq.quiet)
        std::fprintf(stderr, "[bisect] %s = %s: %s = %.6g -> %s\n", range.key.c_str(),
                     values[i].text().c_str(), pred.metric.c_str(), *x,
                     out.back() ? "holds" : "does not hold");
    }
    return out;
  };
  const auto ends = holds_at({range.lo, range.hi});
  if (ends[0] || !ends[1]) {
    std::fprintf(stderr,
                 "error: --bisect %s: '%s' %s at LO = %s and %s at HI = %s; the boundary is "
                 "not inside the range\n",
                 rq.bisect.c_str(), pred.text().c_str(), ends[0] ? "holds" : "does not hold",
                 range.lo.text().c_str(), ends[1] ? "holds" : "does not hold",
                 range.hi.text().c_str());
    return {1, {}, nullptr};
  }
  BisectValue below = range.lo, above = range.hi;
  while (!within(below, above, tol) && !signal_flag().raised()) {
    const BisectValue mid = midpoint(below, above);
    // A --tol finer than the values can resolve (a double's spacing, a nanosecond): no value
    // lies between the two any more.
    if (mid.text() == below.text() || mid.text() == above.text()) break;
    (holds_at({mid})[0] ? above : below) = mid;
  }
  if (signal_flag().raised()) return {130, {}, nullptr};  // not converged: no bisect.json
  nlohmann::json out = {{"key", range.key},
                        {"until", pred.text()},
                        {"below", below.text()},
                        {"above", above.text()},
                        {"below_value", below.as_double()},
                        {"above_value", above.as_double()},
                        {"tol", tol.text()},
                        {"runs", tried}};
  std::ofstream(fs::path(rq.out_dir) / "bisect.json") << out.dump(2) << "\n";
  auto shown = [](const BisectValue& v) {
    return v.duration ? format_seconds(v.ns) + " s" : v.text();
  };
  std::printf("%s: '%s' holds from %s on, not at %s (%zu runs); %s\n", range.key.c_str(),
              pred.text().c_str(), shown(above).c_str(), shown(below).c_str(), tried.size(),
              (fs::path(rq.out_dir) / "bisect.json").c_str());
  return {0, {}, out};
}

}  // namespace

namespace {

// A refused sweep leaves no directory behind: the --out it created, if its lock is all there
// is in it (a refusal after runs started keeps everything).
void remove_if_only_its_lock(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != "sweep.lock") return;
  if (ec) return;
  fs::remove(dir / "sweep.lock", ec);
  fs::remove(dir, ec);
}

}  // namespace

SweepOutcome sweep(const SweepRequest& rq_in) {
  SweepRequest rq = rq_in;
  bool created_out = false;
  if (rq.jobs <= 0) rq.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  try {
    if (rq.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
    if (rq.bisect.empty() && rq.grids.empty())
      throw std::invalid_argument("give --grid KEY=V1,V2,... (a sweep) or --bisect KEY=LO:HI");
    if (!rq.bisect.empty() && !rq.grids.empty())
      throw std::invalid_argument("--bisect and --grid cannot be combined");
    if (rq.seeds > 0 && !rq.seed_list.empty())
      throw std::invalid_argument("give --seeds or --seed-list, not both");
    std::error_code ec;
    created_out = !fs::exists(rq.out_dir, ec);
    fs::create_directories(rq.out_dir, ec);
    if (ec || !fs::is_directory(rq.out_dir))
      throw std::invalid_argument("--out " + rq.out_dir + ": cannot be the sweep's directory (" +
                                  (ec ? ec.message() : "not a directory") + ")");
    // One sweep at a time in a directory: two would run the same points twice and each rewrite
    // results.csv with its own rows only. The lock goes with the process.
    const fs::path lock_path = fs::path(rq.out_dir) / "sweep.lock";
    const int lock_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd < 0)
      throw std::invalid_argument("--out " + rq.out_dir + ": cannot create " + lock_path.string() +
                                  ": " + std::strerror(errno));
    struct Closer {
      int fd;
      ~Closer() { ::close(fd); }
    } closer{lock_fd};
    if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0)
      throw std::invalid_argument("--out " + rq.out_dir +
                                  " is in use by another cosim sweep (its sweep.lock is held): "
                                  "wait for it or choose another --out");
    // Ctrl-C, or a SIGINT/SIGTERM to this pid alone (with run_sweep's handler): the runs going
    // on get it too (see SweepExecutor::forward_signal), the rows so far are kept, and a rerun
    // resumes.
    SweepOutcome outcome = rq.bisect.empty() ? grid_sweep(rq) : bisect_sweep(rq);
    if (signal_flag().raised()) {
      std::fprintf(stderr,
                   "[sweep] interrupted by signal %d: the rows so far are in %s; the same "
                   "command resumes\n",
                   signal_flag().signal_number(), (fs::path(rq.out_dir) / "results.csv").c_str());
      outcome.exit_code = 130;
    }
    return outcome;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    if (created_out) remove_if_only_its_lock(rq.out_dir);
    return {2, {}, nullptr};
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    if (created_out) remove_if_only_its_lock(rq.out_dir);
    return {2, {}, nullptr};
  }
}

int run_sweep(const SweepRequest& rq) {
  signal_flag().install();  // `cosim sweep` itself: a signal is passed on to its runs
  return sweep(rq).exit_code;
}

}  // namespace cosim

#pragma once
// What `cosim sweep` runs and how it reads the results, with no process in it: the grid (KEY=V1,
// V2,... for each --grid, crossed, times the seeds), one run name per point (readable and
// stable, so a second `cosim sweep` on the same DIR finds the runs already done), the predicate
// of --until, bisection on a number or a duration, and results.csv from the runs' manifests.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct GridAxis {
  std::string key;
  std::vector<std::string> values;  // as written: YAML scalars, e.g. 12.5ms, 0.2, bernoulli
};

struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> values;  // key -> value, in grid order
  std::uint64_t seed = 0;
  std::string name;  // the run's directory under DIR/runs
  // The --set overrides of this point (grid values, then seed).
  std::vector<std::string> overrides() const;
};

// "KEY=V1,V2,..." -> axis; throws std::invalid_argument with a one-line message.
GridAxis parse_grid(const std::string& spec);
// "1,5,9" -> seeds; throws std::invalid_argument.
std::vector<std::uint64_t> parse_seed_list(const std::string& spec);
// The cross product of the axes, times the seeds (seed varies fastest).
std::vector<SweepPoint> expand_grid(const std::vector<GridAxis>& axes,
                                    const std::vector<std::uint64_t>& seeds);
// A directory name for a point: KEY=VALUE pairs and the seed, characters outside [A-Za-z0-9._=-]
// replaced by '_'.
std::string point_name(const std::vector<std::pair<std::string, std::string>>& values,
                       std::uint64_t seed);

// `METRIC OP VALUE`, e.g. `metrics.envelope_ratio > 1`.
struct Predicate {
  std::string metric;  // a results.csv column: metrics.NAME, steps_per_s, wall_s
  std::string op;      // > >= < <=
  double value = 0;
  // The metric's value in a run's row (nullopt when the run does not report it, or not as a
  // number; a boolean counts as 0 or 1).
  static std::optional<double> lookup(const nlohmann::json& row, const std::string& metric);
  bool holds(double x) const;
  std::string text() const;
};
Predicate parse_predicate(const std::string& spec);  // throws std::invalid_argument

// A bisection bound: a number, or a duration kept in integer nanoseconds (so 12.5ms stays exact
// and is written back as a duration).
struct BisectValue {
  bool duration = false;
  double number = 0;
  std::int64_t ns = 0;
  std::string text() const;  // as a --set value: "0.25" or "12500000ns"
  double as_double() const { return duration ? static_cast<double>(ns) * 1e-9 : number; }
};
struct BisectRange {
  std::string key;
  BisectValue lo, hi;
};
BisectRange parse_bisect(const std::string& spec);  // "KEY=LO:HI"; throws
BisectValue parse_tolerance(const std::string& text, const BisectRange& range);  // throws
BisectValue midpoint(const BisectValue& a, const BisectValue& b);
bool within(const BisectValue& lo, const BisectValue& hi, const BisectValue& tol);

// The mean (NAN when empty) and sample standard deviation (0 below two values) of a metric
// over seeds, as the summary, the plots and the studies report them.
double mean_of(const std::vector<double>& v);
double sd_of(const std::vector<double>& v);

// One row of results.csv from a run's manifest (or from a run that left none: status "failed"
// and the reason). Columns: run, status, one per grid key, seed, every metrics.NAME,
// steps_per_s, wall_s, failure.
nlohmann::json result_row(const SweepPoint& point, const std::optional<nlohmann::json>& manifest,
                          const std::string& failure);
// results.csv for rows in point order; the metric columns are the union over the rows, sorted.
std::string results_csv(const std::vector<std::string>& grid_keys,
                        const std::vector<nlohmann::json>& rows);

}  // namespace cosim

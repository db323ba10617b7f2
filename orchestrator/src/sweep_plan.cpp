#include "cosim/orchestrator/sweep_plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cosim/core/duration.hpp"

namespace cosim {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, sep);) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  return s;
}

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());  // seeds >= 2^63
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  if (v.is_number()) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.17g", v.get<double>());
    return buf;
  }
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n") != std::string::npos) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    return q + "\"";
  }
  return s;
}

}  // namespace

std::vector<std::string> SweepPoint::overrides() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values) out.push_back(k + "=" + v);
  out.push_back("seed=" + std::to_string(seed));
  return out;
}

GridAxis parse_grid(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--grid '" + spec + "': expected KEY=V1,V2,...");
  GridAxis a{trim(spec.substr(0, eq)), {}};
  // Each point's seed is set last (SweepPoint::overrides): a grid over it would be overridden.
  if (a.key == "seed")
    throw std::invalid_argument(
        "--grid seed=...: a sweep's seeds are --seeds N or --seed-list "
        "S1,S2,...");
  for (auto& v : split(spec.substr(eq + 1), ',')) {
    v = trim(v);
    if (v.empty())
      throw std::invalid_argument("--grid " + a.key + ": an empty value in '" + spec + "'");
    if (std::find(a.values.begin(), a.values.end(), v) != a.values.end())
      throw std::invalid_argument("--grid " + a.key + ": '" + v + "' is given twice");
    a.values.push_back(v);
  }
  if (a.values.empty()) throw std::invalid_argument("--grid " + a.key + ": no values");
  return a;
}

std::vector<std::uint64_t> parse_seed_list(const std::string& spec) {
  std::vector<std::uint64_t> out;
  for (auto& v : split(spec, ',')) {
    v = trim(v);
    std::size_t used = 0;
    try {
      out.push_back(std::stoull(v, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (v.empty() || used != v.size() || v[0] == '-')
      throw std::invalid_argument("--seed-list: '" + v + "' is not a seed (a whole number >= 0)");
    if (std::find(out.begin(), out.end() - 1, out.back()) != out.end() - 1)
      throw std::invalid_argument("--seed-list: seed " + v + " is given twice");
  }
  if (out.empty()) throw std::invalid_argument("--seed-list: no seeds");
  return out;
}

std::string point_name(const std::vector<std::pair<std::string, std::string>>& values,
                       std::uint64_t seed) {
  std::string name;
  for (const auto& [k, v] : values) name += k + "=" + v + "__";
  name += "seed=" + std::to_string(seed);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '=' &&
        c != '-')
      c = '_';
  return name;
}

std::vector<SweepPoint> expand_grid(const std::vector<GridAxis>& axes,
                                    const std::vector<std::uint64_t>& seeds) {
  std::vector<std::vector<std::pair<std::string, std::string>>> combos{{}};
  for (const auto& a : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& c : combos)
      for (const auto& v : a.values) {
        auto n = c;
        n.emplace_back(a.key, v);
        next.push_back(std::move(n));
      }
    combos = std::move(next);
  }
  std::vector<SweepPoint> out;
  std::map<std::string, std::size_t> by_name;  // run directory name -> its point
  for (const auto& c : combos)
    for (std::uint64_t s : seeds) {
      out.push_back({c, s, point_name(c, s)});
      // point_name maps every character it cannot keep to '_': two values may meet.
      const auto [it, fresh] = by_name.emplace(out.back().name, out.size() - 1);
      if (!fresh) {
        std::string a, b;
        for (const auto& o : out[it->second].overrides()) a += (a.empty() ? "" : " ") + o;
        for (const auto& o : out.back().overrides()) b += (b.empty() ? "" : " ") + o;
        throw std::invalid_argument("two points of the grid would share the run directory " +
                                    out.back().name + " (" + a + "; " + b +
                                    "): give values that differ in letters, digits or . = -");
      }
    }
  return out;
}

std::optional<double> Predicate::lookup(const nlohmann::json& row, const std::string& metric) {
  if (!row.contains(metric)) return std::nullopt;
  const auto& v = row[metric];
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  if (v.is_number()) return v.get<double>();
  return std::nullopt;
}

bool Predicate::holds(double x) const {
  if (op == ">") return x > value;
  if (op == ">=") return x >= value;
  if (op == "<") return x < value;
  return x <= value;
}

std::string Predicate::text() const {
  std::ostringstream os;
  os << metric << " " << op << " " << value;
  return os.str();
}

Predicate parse_predicate(const std::string& spec) {
  std::istringstream in(spec);
  Predicate p;
  std::string value, extra;
  in >> p.metric >> p.op >> value;
  if (p.metric.empty() || value.empty() || (in >> extra))
    throw std::invalid_argument("--until '" + spec +
                                "': expected 'METRIC OP VALUE', e.g. "
                                "'metrics.envelope_ratio > 1'");
  if (p.op != ">" && p.op != ">=" && p.op != "<" && p.op != "<=")
    throw std::invalid_argument("--until '" + spec + "': OP must be one of > >= < <=");
  std::size_t used = 0;
  try {
    p.value = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !std::isfinite(p.value))
    throw std::invalid_argument("--until '" + spec + "': '" + value + "' is not a number");
  return p;
}

namespace {

BisectValue parse_bound(const std::string& text, const std::string& what) {
  BisectValue v;
  // A duration has its unit (2ms); a bare number (2, 0.5) is a number, not nanoseconds.
  if (std::any_of(text.begin(), text.end(), [](unsigned char c) { return std::isalpha(c); })) {
    try {
      v.ns = parse_user_duration(text);
      v.duration = true;
      return v;
    } catch (const std::invalid_argument&) {
    }
  }
  std::size_t used = 0;
  try {
    v.number = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v.number))
    throw std::invalid_argument(what + ": '" + text + "' is neither a number nor a duration");
  return v;
}

}  // namespace

std::string BisectValue::text() const {
  // What the run is given: exact seconds for a duration; for a number the shortest text that
  // reads back as the same double, so that bisect.json's values are the runs' own.
  if (duration) return format_seconds(ns) + "s";
  char buf[40];
  for (int digits = 10; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, number);
    if (std::strtod(buf, nullptr) == number) break;
  }
  return buf;
}

BisectRange parse_bisect(const std::string& spec) {
  const auto eq = spec.find('='), colon = spec.rfind(':');
  if (eq == std::string::npos || colon == std::string::npos || colon < eq)
    throw std::invalid_argument("--bisect '" + spec + "': expected KEY=LO:HI");
  BisectRange r{trim(spec.substr(0, eq)),
                parse_bound(trim(spec.substr(eq + 1, colon - eq - 1)), "--bisect LO"),
                parse_bound(trim(spec.substr(colon + 1)), "--bisect HI")};
  if (r.lo.duration != r.hi.duration)
    throw std::invalid_argument("--bisect '" + spec +
                                "': LO and HI must both be durations or both numbers");
  if (!(r.lo.as_double() < r.hi.as_double()))
    throw std::invalid_argument("--bisect '" + spec + "': LO must be smaller than HI");
  return r;
}

BisectValue parse_tolerance(const std::string& text, const BisectRange& range) {
  const BisectValue t = parse_bound(text, "--tol");
  if (t.duration != range.lo.duration)
    throw std::invalid_argument(
        "--tol '" + text + "': must be a " +
        (range.lo.duration ? "duration, like the range" : "number, like the range"));
  if (!(t.as_double() > 0)) throw std::invalid_argument("--tol must be > 0");
  return t;
}

BisectValue midpoint(const BisectValue& a, const BisectValue& b) {
  BisectValue m = a;
  if (a.duration)
    m.ns = a.ns + (b.ns - a.ns) / 2;
  else
    m.number = 0.5 * (a.number + b.number);
  return m;
}

bool within(const BisectValue& lo, const BisectValue& hi, const BisectValue& tol) {
  return lo.duration ? hi.ns - lo.ns <= tol.ns : hi.number - lo.number <= tol.number;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

nlohmann::json result_row(const SweepPoint& point, const std::optional<nlohmann::json>& manifest,
                          const std::string& failure) {
  nlohmann::json row;
  row["run"] = point.name;
  for (const auto& [k, v] : point.values) row[k] = v;
  row["seed"] = point.seed;
  if (!manifest) {
    row["status"] = "failed";
    row["failure"] = failure;
    return row;
  }
  const auto& m = *manifest;
  row["status"] = m.value("status", "failed");
  if (m.contains("failure"))
    row["failure"] = m["failure"];
  else if (!failure.empty())
    row["failure"] = failure;
  if (m.contains("metrics") && m["metrics"].is_object())
    for (const auto& [name, v] : m["metrics"].items())
      if (v.is_number() || v.is_boolean() || v.is_null()) row["metrics." + name] = v;
  for (const char* k : {"steps_per_s", "wall_s"})
    if (m.contains(k)) row[k] = m[k];
  return row;
}

std::string results_csv(const std::vector<std::string>& grid_keys,
                        const std::vector<nlohmann::json>& rows) {
  std::set<std::string> metrics;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.items())
      if (k.rfind("metrics.", 0) == 0) metrics.insert(k);
  std::vector<std::string> cols = {"run", "status"};
  cols.insert(cols.end(), grid_keys.begin(), grid_keys.end());
  cols.push_back("seed");
  cols.insert(cols.end(), metrics.begin(), metrics.end());
  for (const char* k : {"steps_per_s", "wall_s", "failure"}) cols.push_back(k);
  std::string out;
  for (std::size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + cols[i];
  out += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      out += (i ? "," : "") + (r.contains(cols[i]) ? csv_cell(r[cols[i]]) : std::string());
    out += "\n";
  }
  return out;
}

}  // namespace cosim

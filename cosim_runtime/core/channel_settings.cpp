#include "cosim/core/channel_settings.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cosim/core/duration.hpp"
#include "cosim/core/settings_keys.hpp"

namespace cosim {
namespace {

constexpr std::int64_t kDefaultBufferSteps = 1024;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt_s(double seconds) {
  std::ostringstream os;
  os << seconds << " s";
  return os.str();
}

// A key that is present and not null (`--set sensor.jitter=null` removes an impairment).
bool set(const Settings& s, const std::string& key) {
  return s.has(key) && !s.node()[key].IsNull();
}

// A time in seconds: a duration with its unit (2ms, 250us) or a plain number of seconds. A
// plain number is always seconds (2 and 2.5 alike), never parse_duration's bare nanoseconds.
double seconds_of(const Settings& s, const std::string& key) {
  if (!s.has(key)) s.fail(key, "is missing");
  const std::string text = s.get_string(key, "");
  const bool has_unit = std::any_of(text.begin(), text.end(),
                                    [](unsigned char ch) { return std::isalpha(ch) && ch != 'e'; });
  const bool negative = text.find_first_not_of(" \t") != std::string::npos &&
                        text[text.find_first_not_of(" \t")] == '-';
  if (negative) s.fail(key, "must be >= 0 (a duration such as 2ms, or seconds), got " + text);
  if (has_unit) return static_cast<double>(s.get_duration(key, 0)) * 1e-9;
  return s.get_double(key, 0.0);
}

// `count` steps of h ns, refused when it does not fit a time in ns (about 292 years).
SimTimeNs steps_ns(const Settings& s, const std::string& key, std::int64_t count, SimTimeNs h) {
  SimTimeNs ns = 0;
  if (__builtin_mul_overflow(count, h, &ns))
    s.fail(key, "= " + std::to_string(count) + " steps of " + format_seconds(h) +
                    " s is longer than any run (more than 2^63 ns)");
  return ns;
}

double probability(const Settings& s, const std::string& key, double fallback) {
  const double p = s.get_double(key, fallback);
  if (!(p >= 0.0 && p <= 1.0))
    s.fail(key, "must be a probability in [0, 1], got " + s.get_string(key, ""));
  return p;
}

// Numbers of a file, one row per line: either one number per line, or a CSV whose header names
// a `delay` column (seconds; a draws log qualifies) or `delay_us`, with an optional `count`
// column that makes it a histogram. '#' starts a comment.
void read_empirical(const Settings& s, const std::string& key, const std::string& path,
                    JitterSpec& j) {
  std::ifstream in(path);
  if (!in) s.fail(key, "empirical delay file '" + path + "' cannot be read");
  std::string line;
  int line_no = 0;
  int value_col = -1, count_col = -1;
  double scale = 1.0;
  bool header_seen = false;
  auto bad = [&](const std::string& why) {
    s.fail(key, "empirical delay file " + path + ":" + std::to_string(line_no) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) {
      c.erase(0, c.find_first_not_of(" \t\r"));
      c.erase(c.find_last_not_of(" \t\r") + 1);
      cells.push_back(c);
    }
    // A CSV (or a one-column file with a header, as `cosim latency` writes): find the columns.
    if (!header_seen && (cells.size() > 1 || cells[0] == "delay" || cells[0] == "delay_us")) {
      header_seen = true;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "delay") value_col = static_cast<int>(i);
        if (cells[i] == "delay_us") value_col = static_cast<int>(i), scale = 1e-6;
        if (cells[i] == "count") count_col = static_cast<int>(i);
      }
      if (value_col < 0) bad("a CSV needs a `delay` (s) or `delay_us` column");
      continue;
    }
    header_seen = true;
    const std::size_t vc = value_col < 0 ? 0 : static_cast<std::size_t>(value_col);
    if (vc >= cells.size()) bad("has no value in column " + std::to_string(vc + 1));
    double v = 0, w = 1;
    try {
      std::size_t used = 0;
      v = std::stod(cells[vc], &used) * scale;
      if (used != cells[vc].size()) throw std::invalid_argument("trailing");
      if (count_col >= 0) w = std::stod(cells.at(static_cast<std::size_t>(count_col)));
    } catch (const std::exception&) {
      bad("'" + line + "' is not a number");
    }
    if (!std::isfinite(v) || v < 0) bad("holds a negative or non-finite delay (" + cells[vc] + ")");
    if (!(w >= 0) || !std::isfinite(w)) bad("holds a negative count");
    j.values.push_back(v);
    if (count_col >= 0) j.weights.push_back(w);
  }
  if (j.values.empty()) s.fail(key, "empirical delay file '" + path + "' holds no delay");
  if (!j.weights.empty() &&
      std::all_of(j.weights.begin(), j.weights.end(), [](double w) { return w == 0; }))
    s.fail(key, "empirical delay file '" + path + "': every count is 0");
}

JitterSpec parse_jitter(const Settings& s, const Scenario& sc) {
  JitterSpec j;
  if (!set(s, "jitter")) return j;
  const Settings js = s.child("jitter");
  const std::string dist = js.get_string("distribution", "");
  auto key = [](const std::string& k) { return k; };
  if (dist == "uniform") {
    only_keys(js, "jitter (uniform)", {"distribution", "min", "max"});
    j.kind = JitterKind::uniform;
    j.min = seconds_of(js, key("min"));
    j.max = seconds_of(js, key("max"));
    if (j.max < j.min) js.fail("max", "must be >= min (" + fmt_s(j.min) + ")");
  } else if (dist == "normal") {
    only_keys(js, "jitter (normal)", {"distribution", "mean", "std"});
    j.kind = JitterKind::normal;
    j.mean = seconds_of(js, "mean");
    j.std = seconds_of(js, "std");
  } else if (dist == "exponential") {
    only_keys(js, "jitter (exponential)", {"distribution", "mean", "offset"});
    j.kind = JitterKind::exponential;
    j.mean = seconds_of(js, "mean");
    if (!(j.mean > 0)) js.fail("mean", "must be > 0");
    j.offset = js.has("offset") ? seconds_of(js, "offset") : 0.0;
  } else if (dist == "empirical") {
    only_keys(js, "jitter (empirical)", {"distribution", "file"});
    j.kind = JitterKind::empirical;
    if (!js.has("file")) js.fail("file", "is missing: a file of measured delays");
    j.file = resolve_scenario_path(sc, js.get_string("file", ""));
    read_empirical(js, "file", j.file, j);
  } else if (dist.empty()) {
    s.fail("jitter", "needs a distribution: uniform, normal, exponential or empirical");
  } else {
    js.fail("distribution",
            "unknown distribution '" + dist + "' (known: uniform, normal, exponential, empirical)");
  }
  return j;
}

LossSpec parse_loss(const Settings& s) {
  LossSpec l;
  if (!set(s, "loss")) return l;
  const Settings ls = s.child("loss");
  const std::string model = ls.get_string("model", "");
  if (model == "bernoulli") {
    only_keys(ls, "loss (bernoulli)", {"model", "p"});
    if (!ls.has("p")) ls.fail("p", "is missing: the loss probability");
    l.kind = LossKind::bernoulli;
    l.p = probability(ls, "p", 0);
  } else if (model == "gilbert_elliott") {
    only_keys(ls, "loss (gilbert_elliott)",
              {"model", "p_good_to_bad", "p_bad_to_good", "loss_good", "loss_bad"});
    for (const char* k : {"p_good_to_bad", "p_bad_to_good"})
      if (!ls.has(k)) ls.fail(k, "is missing");
    l.kind = LossKind::gilbert_elliott;
    l.p_good_to_bad = probability(ls, "p_good_to_bad", 0);
    l.p_bad_to_good = probability(ls, "p_bad_to_good", 1);
    l.loss_good = probability(ls, "loss_good", 0);
    l.loss_bad = probability(ls, "loss_bad", 1);
    if (l.p_good_to_bad + l.p_bad_to_good == 0)
      ls.fail("p_bad_to_good", "and p_good_to_bad cannot both be 0 (the chain never mixes)");
  } else if (model.empty()) {
    s.fail("loss", "needs a model: bernoulli or gilbert_elliott");
  } else {
    ls.fail("model", "unknown loss model '" + model + "' (known: bernoulli, gilbert_elliott)");
  }
  return l;
}

std::size_t field_index(const Settings& s, const std::string& key, const ChannelFields& f,
                        const std::string& name) {
  const auto it = std::find(f.names.begin(), f.names.end(), name);
  if (it == f.names.end()) {
    std::string list;
    for (const auto& n : f.names) list += (list.empty() ? "" : ", ") + n;
    s.fail(key + "." + name, "is not a field of this channel's value (fields: " + list + ")");
  }
  return static_cast<std::size_t>(it - f.names.begin());
}

// `key: number` (for every field of `scalar_fields`) or `key: {FIELD: number}`.
std::vector<double> per_field(const Settings& s, const std::string& key, const ChannelFields& f,
                              const std::vector<std::string>& scalar_fields, bool positive) {
  std::vector<double> out(f.names.size(), 0.0);
  if (!s.has(key)) return out;
  auto check = [&](const std::string& k, double v) {
    if (positive ? !(v > 0) : !(v >= 0)) s.fail(k, positive ? "must be > 0" : "must be >= 0");
  };
  if (s.node()[key].IsMap()) {
    const Settings m = s.child(key);
    for (const auto& name : m.keys()) {
      const double v = m.get_double(name, 0.0);
      if (key != "bias") check(key + "." + name, v);
      out[field_index(s, key, f, name)] = v;
    }
  } else {
    const double v = s.get_double(key, 0.0);
    if (key != "bias") check(key, v);
    for (const auto& name : scalar_fields) out[field_index(s, key, f, name)] = v;
  }
  return out;
}

void parse_saturation(const Settings& s, const ChannelFields& f, ChannelSettings& c) {
  c.lo.assign(f.names.size(), -kInf);
  c.hi.assign(f.names.size(), kInf);
  if (!s.has("saturation")) return;
  auto limits = [&](const std::string& key, std::size_t i) {
    const auto v = s.get_double_list(key);
    if (v.size() != 2 || !(v[0] <= v[1])) s.fail(key, "must be [lo, hi] with lo <= hi");
    c.lo[i] = v[0];
    c.hi[i] = v[1];
  };
  if (s.node()["saturation"].IsMap()) {
    for (const auto& name : s.child("saturation").keys())
      limits("saturation." + name, field_index(s, "saturation", f, name));
  } else {
    for (std::size_t i = 0; i < f.names.size(); ++i) limits("saturation", i);
  }
}

// A draws log written by a channel (SOURCE.draws.csv): the jitter and loss of every sample, and
// the fixed delay (delay - jitter, the same on every row).
void read_replay(const Settings& s, const Scenario& sc, const std::string& path,
                 ChannelSettings& c) {
  std::ifstream in(path);
  if (!in) s.fail("delay", "replayed draws file '" + path + "' cannot be read");
  std::string line;
  if (!std::getline(in, line)) s.fail("delay", "replayed draws file '" + path + "' is empty");
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    for (std::string h; std::getline(ss, h, ',');) head.push_back(h);
  }
  auto col = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end())
      s.fail("delay", "replayed draws file '" + path + "' has no column '" + name +
                          "' (expected a channel's draws log, e.g. sensor.draws.csv)");
    return static_cast<std::size_t>(it - head.begin());
  };
  const std::size_t step_c = col("step"), delay_c = col("delay"), jitter_c = col("jitter"),
                    lost_c = col("lost");
  int line_no = 1;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string v; std::getline(ss, v, ',');) cells.push_back(v);
    auto bad = [&](const std::string& why) {
      s.fail("delay", "replayed draws file " + path + ":" + std::to_string(line_no) + ": " + why);
    };
    if (cells.size() != head.size()) bad("has " + std::to_string(cells.size()) + " cells");
    double step = 0, delay = 0, jitter = 0, lost = 0;
    try {
      step = std::stod(cells[step_c]);
      delay = std::stod(cells[delay_c]);
      jitter = std::stod(cells[jitter_c]);
      lost = std::stod(cells[lost_c]);
    } catch (const std::exception&) {
      bad("a cell is not a number");
    }
    if (step != static_cast<double>(c.replayed.size()))
      bad("rows must be steps 0, 1, 2, ... in order");
    if (jitter < 0) bad("holds a negative jitter");
    const SimTimeNs fixed = std::llround((delay - jitter) * 1e9);
    if (first) {
      c.delay_ns = fixed;
      first = false;
    } else if (std::llabs(fixed - c.delay_ns) > 1) {
      bad("delay - jitter differs from the first row's (a draws log of one channel has one fixed "
          "delay)");
    }
    c.replayed.push_back({jitter, lost != 0});
  }
  if (c.delay_ns < 0) s.fail("delay", "replayed draws file '" + path + "' has a negative delay");
  if (static_cast<StepIndex>(c.replayed.size()) < sc.steps)
    s.fail("delay", "replayed draws file '" + path + "' has " + std::to_string(c.replayed.size()) +
                        " rows, fewer than the run's " + std::to_string(sc.steps) + " steps");
}

}  // namespace

double JitterSpec::upper_bound() const {
  switch (kind) {
    case JitterKind::none:
      return 0;
    case JitterKind::uniform:
      return max;
    case JitterKind::empirical:
      return *std::max_element(values.begin(), values.end());
    case JitterKind::normal:
      return std == 0 ? mean : -1;
    case JitterKind::exponential:
      return -1;
  }
  return -1;
}

double JitterSpec::lower_bound() const {
  switch (kind) {
    case JitterKind::uniform:
      return min;
    case JitterKind::empirical:
      return *std::min_element(values.begin(), values.end());
    case JitterKind::exponential:
      return offset;
    case JitterKind::normal:
      return std == 0 ? mean : 0;
    case JitterKind::none:
      return 0;
  }
  return 0;
}

bool ChannelSettings::has_noise() const {
  return std::any_of(noise_std.begin(), noise_std.end(), [](double v) { return v > 0; });
}

bool ChannelSettings::shapes_values() const {
  auto any = [](const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return x != 0; });
  };
  auto finite = [](const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  return any(bias) || any(noise_std) || any(lsb) || finite(lo) || finite(hi);
}

bool ChannelSettings::ideal() const {
  return delay_ns == 0 && jitter.kind == JitterKind::none && loss.kind == LossKind::none &&
         replay_file.empty() && !shapes_values();
}

std::string resolve_scenario_path(const Scenario& sc, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  if (sc.origin.empty() || sc.origin.front() == '<') return path;
  const fs::path dir = fs::path(sc.origin).parent_path();
  return (dir / path).lexically_normal().string();
}

ChannelSettings parse_channel_settings(const Settings& s, const Scenario& sc,
                                       const ChannelFields& fields, ChannelKind kind) {
  ChannelSettings c;
  const SimTimeNs h = sc.step_ns > 0 ? sc.step_ns : 1;
  if (set(s, "buffer") && set(s, "buffer_steps"))
    s.fail("buffer_steps", "and 'buffer' are both set: give one");
  if (set(s, "delay_steps")) {
    const std::int64_t d = s.get_int("delay_steps", 0);
    if (d < 0) s.fail("delay_steps", "must be >= 0, got " + std::to_string(d));
    c.delay_ns = steps_ns(s, "delay_steps", d, h);
  }
  if (set(s, "delay")) {
    const std::string text = s.get_string("delay", "");
    if (text.rfind("replay ", 0) == 0) {
      c.replay_file = resolve_scenario_path(sc, text.substr(7));
      if (set(s, "jitter") || set(s, "loss"))
        s.fail("delay",
               "replays the jitter and losses of a draws log: remove 'jitter' and 'loss' (or set "
               "them to null)");
      read_replay(s, sc, c.replay_file, c);
    } else {
      // delay_steps is a shorthand: a scenario's `delay_steps: 0` does not stand in the way of
      // `--set sensor.delay=2.5ms`, but two different non-zero delays are a contradiction.
      const SimTimeNs d = s.get_duration("delay", 0);
      if (c.delay_ns != 0 && d != 0 && c.delay_ns != d)
        s.fail("delay", "= " + format_seconds(d) + " s contradicts delay_steps = " +
                            format_seconds(c.delay_ns) + " s: give one of them");
      c.delay_ns = std::max(c.delay_ns, d);
    }
  }
  if (set(s, "buffer_steps")) {
    const std::int64_t b = s.get_int("buffer_steps", kDefaultBufferSteps);
    if (b < 1) s.fail("buffer_steps", "must be >= 1, got " + std::to_string(b));
    c.buffer_ns = steps_ns(s, "buffer_steps", b, h);
  } else {
    const SimTimeNs fallback = kDefaultBufferSteps * h;
    c.buffer_ns = set(s, "buffer") ? s.get_duration("buffer", fallback) : fallback;
    if (c.buffer_ns < h)
      s.fail("buffer", "must be at least one step (" + format_seconds(h) + " s)");
  }
  const std::string delay_key = set(s, "delay") ? "delay" : "delay_steps";
  if (c.delay_ns > c.buffer_ns)
    s.fail(delay_key, "= " + format_seconds(c.delay_ns) +
                          " s is longer than the channel's buffer of " +
                          format_seconds(c.buffer_ns) +
                          " s (raise buffer / buffer_steps or shorten the delay)");
  c.jitter = parse_jitter(s, sc);
  const double upper = c.jitter.upper_bound();
  if (upper >= 0 &&
      static_cast<double>(c.delay_ns) + upper * 1e9 > static_cast<double>(c.buffer_ns))
    s.fail("jitter", "can reach a delay of " +
                         fmt_s(static_cast<double>(c.delay_ns) * 1e-9 + upper) +
                         ", longer than the channel's buffer of " + format_seconds(c.buffer_ns) +
                         " s (raise buffer)");
  c.loss = parse_loss(s);
  const std::string on_loss = s.get_string("on_loss", "hold");
  if (on_loss == "zero")
    c.on_loss = OnLoss::zero;
  else if (on_loss != "hold")
    s.fail("on_loss", "must be 'hold' (keep the last value) or 'zero', got '" + on_loss + "'");
  c.bias = per_field(s, "bias", fields, fields.names, false);
  c.noise_std = per_field(s, "noise_std", fields, fields.noise_fields, false);
  c.lsb = per_field(s, "quantization", fields, fields.names, true);
  parse_saturation(s, fields, c);
  if (kind == ChannelKind::actuator) {
    const int parts = max_switches_per_step(c, h);
    if (parts > 16)
      s.fail("jitter", "spreads delays over " + std::to_string(parts - 2) +
                           " steps: a step could hold more than the 15 command switches a sample "
                           "carries (narrow the jitter or lengthen the step)");
  }
  return c;
}

int max_switches_per_step(const ChannelSettings& c, SimTimeNs step_ns) {
  if (!c.replay_file.empty()) return -1;
  const double upper = c.jitter.upper_bound();
  if (upper < 0) return -1;
  // Samples arriving inside one step were sent within (spread + one step) of each other; with
  // newest-wins each can switch the command once.
  const double spread = (upper - c.jitter.lower_bound()) * 1e9;
  return static_cast<int>(std::ceil(spread / static_cast<double>(step_ns))) + 2;
}

SimTimeNs sensor_sampling_lag(const ChannelSettings& c, SimTimeNs step_ns) {
  return step_ns > 0 ? c.delay_ns % step_ns : 0;
}

}  // namespace cosim

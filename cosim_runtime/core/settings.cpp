#include "cosim/core/settings.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <sstream>

#include "cosim/core/duration.hpp"

namespace cosim {

std::string SourceLocation::str() const {
  std::string s = origin;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

ScenarioError::ScenarioError(const SourceLocation& where, const std::string& message)
    : std::runtime_error(where.str() + ": " + message), where_(where), message_(message) {}

namespace {

// Values that came from `--set KEY=VALUE` carry yaml-cpp marks of their own one-line document;
// they are remembered here (by node identity) so errors point at "--set KEY" instead.
struct OverrideNodes {
  std::mutex mu;
  std::vector<std::pair<YAML::Node, std::string>> nodes;
};
OverrideNodes& override_nodes() {
  static OverrideNodes o;
  return o;
}

void remember(const YAML::Node& node, const std::string& where, OverrideNodes& o) {
  o.nodes.emplace_back(node, where);
  if (node.IsSequence() || node.IsMap())
    for (const auto& child : node) remember(node.IsMap() ? child.second : child, where, o);
}

}  // namespace

void register_override_node(const YAML::Node& node, const std::string& where) {
  auto& o = override_nodes();
  std::lock_guard<std::mutex> lock(o.mu);
  remember(node, where, o);
}

SourceLocation location_of(const YAML::Node& node, const std::string& origin) {
  SourceLocation loc{origin, 0, 0};
  {
    auto& o = override_nodes();
    std::lock_guard<std::mutex> lock(o.mu);
    for (const auto& [n, where] : o.nodes)
      if (node.is(n)) return SourceLocation{where, 0, 0};
  }
  if (node.IsDefined()) {
    const YAML::Mark m = node.Mark();
    if (m.line >= 0 && m.pos >= 0) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  }
  return loc;
}

Settings::Settings(YAML::Node node, std::string origin, std::string owner)
    : node_(std::move(node)), origin_(std::move(origin)), owner_(std::move(owner)) {}

std::optional<YAML::Node> Settings::find(const std::string& key) const {
  if (!node_.IsDefined() || node_.IsNull()) return std::nullopt;
  // Const nodes and reset(): assigning one yaml-cpp Node to another overwrites the content it
  // refers to, and a non-const operator[] inserts missing keys.
  YAML::Node cur;
  cur.reset(node_);
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!cur.IsMap()) return std::nullopt;
    const YAML::Node& ccur = cur;
    const YAML::Node next = ccur[part];
    if (!next.IsDefined()) return std::nullopt;
    cur.reset(next);
  }
  return cur;
}

SourceLocation Settings::where(const std::string& key) const {
  if (!key.empty()) {
    if (auto n = find(key)) return location_of(*n, origin_);
  }
  return location_of(node_, origin_);
}

void Settings::fail(const std::string& key, const std::string& message) const {
  std::string prefix = owner_.empty() ? "" : owner_ + ": ";
  if (!key.empty()) prefix += "'" + key + "' ";
  throw ScenarioError(where(key), prefix + message);
}

bool Settings::has(const std::string& key) const { return find(key).has_value(); }

namespace {

// What a value that is not of the wanted kind is, for "must be ..., got X".
std::string what_it_is(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsNull()) return "no value";
  if (n.IsSequence()) return "a list";
  return "a mapping";
}

// A number too large for its type (1e400 for a double): yaml-cpp refuses it like text.
bool out_of_range(const YAML::Node& n, bool integer) {
  if (!n.IsScalar()) return false;
  const char* text = n.Scalar().c_str();
  char* end = nullptr;
  errno = 0;
  if (integer)
    (void)std::strtoll(text, &end, 10);
  else
    (void)std::strtod(text, &end);
  return end != text && *end == '\0' && errno == ERANGE;
}

}  // namespace

double Settings::get_double(const std::string& key, double fallback) const {
  auto n = find(key);
  if (!n) return fallback;
  return number(key, *n);
}

double Settings::number(const std::string& key, const YAML::Node& value) const {
  try {
    const double v = value.as<double>();
    if (!std::isfinite(v)) fail(key, "must be a finite number, got '" + value.Scalar() + "'");
    return v;
  } catch (const YAML::Exception&) {
    if (out_of_range(value, false))
      fail(key, "is out of the range of a double (about 1.8e308), got '" + value.Scalar() + "'");
    fail(key, "must be a number, got " + what_it_is(value));
  }
}

std::int64_t Settings::get_int(const std::string& key, std::int64_t fallback) const {
  auto n = find(key);
  if (!n) return fallback;
  try {
    return n->as<std::int64_t>();
  } catch (const YAML::Exception&) {
    if (out_of_range(*n, true))
      fail(key, "is out of the range of a 64-bit integer, got '" + n->Scalar() + "'");
    fail(key, "must be an integer, got " + what_it_is(*n));
  }
}

bool Settings::get_bool(const std::string& key, bool fallback) const {
  auto n = find(key);
  if (!n) return fallback;
  try {
    return n->as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "must be true or false, got " + what_it_is(*n));
  }
}

std::string Settings::get_string(const std::string& key, const std::string& fallback) const {
  auto n = find(key);
  if (!n) return fallback;
  if (!n->IsScalar()) fail(key, "must be a string");
  return n->Scalar();
}

std::vector<std::string> Settings::get_string_list(const std::string& key) const {
  auto n = find(key);
  std::vector<std::string> out;
  if (!n || n->IsNull()) return out;
  if (!n->IsSequence()) fail(key, "must be a list, e.g. [a, b]");
  for (const auto& item : *n) {
    if (!item.IsScalar()) fail(key, "must be a list of strings");
    out.push_back(item.Scalar());
  }
  return out;
}

std::vector<double> Settings::get_double_list(const std::string& key) const {
  auto n = find(key);
  std::vector<double> out;
  if (!n || n->IsNull()) return out;
  if (!n->IsSequence()) fail(key, "must be a list of numbers, e.g. [0, 4, 0, 4]");
  for (const auto& item : *n) {
    double v = 0;
    try {
      v = item.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a list of numbers, got '" + (item.IsScalar() ? item.Scalar() : "?") + "'");
    }
    // As get_double: a NaN or an infinity is no setting (it would reach the wire as one).
    if (!std::isfinite(v))
      fail(key, "must be a list of finite numbers, got '" + item.Scalar() + "'");
    out.push_back(v);
  }
  return out;
}

SimTimeNs Settings::get_duration(const std::string& key, SimTimeNs fallback) const {
  auto n = find(key);
  if (!n) return fallback;
  if (!n->IsScalar()) fail(key, "must be a duration such as 5ms or 2s");
  try {
    return parse_user_duration(n->Scalar());
  } catch (const std::invalid_argument& e) {
    fail(key, e.what());
  }
}

Settings Settings::child(const std::string& key) const {
  auto n = find(key);
  if (!n) return Settings(YAML::Node(), origin_, owner_);
  if (!n->IsMap() && !n->IsNull()) fail(key, "must be a mapping of key: value");
  return Settings(*n, origin_, owner_);
}

std::vector<Settings> Settings::child_list(const std::string& key) const {
  std::vector<Settings> out;
  auto n = find(key);
  if (!n || n->IsNull()) return out;
  if (!n->IsSequence()) fail(key, "must be a list of mappings, e.g. [{at: 0s, ...}, ...]");
  for (std::size_t i = 0; i < n->size(); ++i) {
    const YAML::Node& cn = *n;
    YAML::Node item;
    item.reset(cn[i]);
    Settings s(item, origin_, owner_ + " " + key + "[" + std::to_string(i) + "]");
    if (!item.IsMap()) s.fail("", "must be a mapping of key: value");
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> Settings::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap())
    for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

}  // namespace cosim

#include "cosim/core/duration.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace cosim {
namespace {

[[noreturn]] void bad(const std::string& text, const std::string& why) {
  throw std::invalid_argument("invalid duration '" + text + "': " + why +
                              " (expected e.g. 5ms, 30s, 1.5s, 250us, 100ns)");
}

}  // namespace

SimTimeNs parse_duration(const std::string& text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i < n && (text[i] == '-' || text[i] == '+')) {
    if (text[i] == '-') bad(text, "a duration cannot be negative");
    ++i;
  }
  // Integer and fractional digits, kept as decimal strings for an exact conversion.
  std::string whole, frac;
  while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) whole += text[i++];
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) frac += text[i++];
  }
  if (whole.empty() && frac.empty()) bad(text, "no number");
  // Exact decimal digits only: an exponent (1e-3s) is named as such, not as a unit.
  if (i + 1 < n && (text[i] == 'e' || text[i] == 'E') &&
      (std::isdigit(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '-' ||
       text[i + 1] == '+'))
    bad(text, "no exponents: write the digits and a unit (1e-3s is 1ms, 2.5e2s is 250s)");
  std::string unit;
  while (i < n && std::isalpha(static_cast<unsigned char>(text[i]))) unit += text[i++];
  while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i != n) bad(text, "unexpected characters after the unit");

  int exponent = 0;  // ns = number * 10^exponent
  if (unit.empty() || unit == "ns") {
    exponent = 0;
  } else if (unit == "us") {
    exponent = 3;
  } else if (unit == "ms") {
    exponent = 6;
  } else if (unit == "s") {
    exponent = 9;
  } else if (unit == "min") {
    // minutes are not a power of ten: handled below
    exponent = 9;
  } else {
    bad(text, "unknown unit '" + unit + "'");
  }
  if (static_cast<int>(frac.size()) > exponent) {
    // Digits beyond nanosecond resolution must be zeros.
    for (std::size_t j = static_cast<std::size_t>(exponent); j < frac.size(); ++j)
      if (frac[j] != '0') bad(text, "finer than one nanosecond");
    frac.resize(static_cast<std::size_t>(exponent));
  }
  std::string digits = whole + frac + std::string(exponent - frac.size(), '0');
  constexpr SimTimeNs kMax = std::numeric_limits<SimTimeNs>::max();
  SimTimeNs ns = 0;
  for (char c : digits) {
    const int d = c - '0';
    if (ns > (kMax - d) / 10) bad(text, "too large");
    ns = ns * 10 + d;
  }
  if (unit == "min") {
    if (ns > kMax / 60) bad(text, "too large");
    ns *= 60;
  }
  return ns;
}

std::string format_seconds(SimTimeNs ns) {
  const bool negative = ns < 0;
  const std::uint64_t v =
      negative ? static_cast<std::uint64_t>(-(ns + 1)) + 1u : static_cast<std::uint64_t>(ns);
  std::string out = std::to_string(v / 1'000'000'000u);
  std::string frac = std::to_string(v % 1'000'000'000u);
  frac.insert(0, 9 - frac.size(), '0');
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  if (!frac.empty()) out += "." + frac;
  return negative ? "-" + out : out;
}

SimTimeNs parse_user_duration(const std::string& text) {
  const SimTimeNs ns = parse_duration(text);
  const bool has_unit =
      std::any_of(text.begin(), text.end(), [](unsigned char ch) { return std::isalpha(ch) != 0; });
  if (!has_unit && ns != 0) bad(text, "a number needs its unit: ns, us, ms, s or min");
  return ns;
}

}  // namespace cosim

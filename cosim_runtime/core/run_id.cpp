#include "cosim/core/run_id.hpp"

#include <cstdio>

namespace cosim {

std::optional<std::string> run_id_problem(const std::string& id) {
  const std::string quoted = "run id '" + id + "'";
  if (id.empty()) return std::string("run id is empty");
  if (id.size() > kRunIdBound)
    return quoted + " has " + std::to_string(id.size()) + " characters (at most " +
           std::to_string(kRunIdBound) + ")";
  for (const char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok)
      return quoted + " has the character '" + std::string(1, c) +
             "' (only letters, digits, _, - and . are allowed: a DDS partition treats * ? [ ] \\ "
             "as patterns)";
  }
  if (id.front() == '-') return quoted + " starts with '-'";
  return std::nullopt;
}

bool check_run_id(const std::string& id) {
  const auto problem = run_id_problem(id);
  if (problem) std::fprintf(stderr, "error: %s\n", problem->c_str());
  return !problem;
}

}  // namespace cosim

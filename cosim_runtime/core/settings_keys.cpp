#include "cosim/core/settings_keys.hpp"

#include <algorithm>

namespace cosim {

void only_keys(const Settings& s, const std::string& what, const std::vector<std::string>& known) {
  for (const auto& k : s.keys())
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      s.fail(k, "is not a key of " + what + " (known: " + list + ")");
    }
}

}  // namespace cosim

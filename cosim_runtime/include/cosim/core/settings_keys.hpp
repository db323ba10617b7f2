#pragma once
// A mapping that allows only some keys (a channel's jitter or loss, a service file's entries):
// the first other key fails, naming it and listing the known ones.
#include <string>
#include <vector>

#include "cosim/core/settings.hpp"

namespace cosim {

// Throws ScenarioError: "'KEY' is not a key of WHAT (known: a, b)".
void only_keys(const Settings& s, const std::string& what, const std::vector<std::string>& known);

}  // namespace cosim

#pragma once
// How a participant's process is started, before the arguments every participant takes
// (--name, --run, --dds, --domain, ...): a C++ service is <bin>/EXECUTABLE; a python participant
// (service: python) is the interpreter the `cosim` module was built for, running its script
// with PYTHONPATH at the module (<build>/python).
#include <string>
#include <vector>

#include "cosim/core/scenario.hpp"

namespace cosim {

struct ParticipantCommand {
  std::string program;                   // absolute path
  std::vector<std::string> args;         // before the common arguments (the script)
  std::vector<std::string> environment;  // "VAR=VALUE", over the inherited environment
  // For the line a hand-started host is shown: a service's executable by its name (the host's
  // own bin/), a python participant as "VAR=VALUE ... PYTHON SCRIPT" (no quoting).
  std::string shell_line() const;
  bool in_bin = true;
};

ParticipantCommand participant_command(const ParticipantSpec& participant, const Scenario& scenario,
                                       const std::string& bin_dir);

}  // namespace cosim

#pragma once
// What a participant's own start would refuse, found before anything starts: each service's
// set-up (ServiceEntry::configure) runs on a check-only runtime (ParticipantRuntime::CheckOnly),
// so an unknown model, a delay that does not parse or a noise level that is no number is named
// by `cosim validate` and `cosim run` with the line the participant would print, and the ports
// the set-up creates are checked against the catalog entry.
#include "cosim/core/scenario.hpp"

namespace cosim {

// Throws ScenarioError naming the participant and the key. A service linked into this program
// is set up here; any other (a service brought in by its own service file) by its executable,
// `EXE --name P --run check --check FILE [--set K=V]...`, which re-reads the scenario from its
// file and `overrides` exactly as a participant does. Set-ups with effects outside the process
// (ServiceEntry::check_by_set_up) and services without an executable in the build are left to
// their catalog entry's check_settings. `cosim run` checks only the participants of its own
// host: another host's files (a replay CSV, a table) are that host's.
enum class SetUpCheckScope { every_participant, this_host };
void check_participant_set_ups(const Scenario& scenario, const std::vector<Override>& overrides,
                               SetUpCheckScope scope = SetUpCheckScope::every_participant);

}  // namespace cosim

#pragma once
// `cosim kill RUN_DIR_OR_RUN_ID --participant NAME [--signal SIG]`: signals exactly one
// participant process of one run. The pid comes from the run directory (run.json, which
// `cosim run` completes with the launched participants' pids, or manifest.json), or, for a run
// id or a participant started by hand, from the processes whose command line holds the words
// `--name NAME` and `--run RUN_ID`. Either way the process's /proc/PID/cmdline must hold
// those two words before it is signalled: a pid that has been reused, or any other program,
// is refused.
#include <string>
#include <vector>

namespace cosim {

struct KillCommand {
  std::string run;  // a run directory or a run id
  std::string participant;
  std::string signal = "TERM";  // a name (TERM, KILL, STOP, CONT, INT, HUP, USR1, USR2) or number
};

// The words of /proc/PID/cmdline; empty when there is no such process.
std::vector<std::string> process_command_line(int pid);
// Whether `words` hold `--name NAME` and `--run RUN_ID` (each option followed by exactly that).
bool command_line_is_participant(const std::vector<std::string>& words, const std::string& name,
                                 const std::string& run_id);

// Prints what it signalled; 0 signalled, 1 refused or not running, 2 bad input.
int run_kill_command(const KillCommand& cmd);

}  // namespace cosim

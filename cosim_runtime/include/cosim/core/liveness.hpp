#pragma once
// Liveliness is a hint, not a verdict (issue 17, items 4 and 5).
//
// A DDS liveliness lapse says only that nothing was heard from a writer for a lease: on a loaded
// machine a live process misses its lease (3 runs and 2 CPU burners on 2 cores made 7 of 85
// runs abort on the default 1 s lease, 12 of 18 on 200 ms). And the opposite happens too: under
// Fast DDS 2.9 a frozen process (SIGSTOP) never lapses, because a reader there treats any alive
// AUTOMATIC writer of the same kind, from any process, as asserting the liveliness of all of
// them (eProsima/Fast-DDS#4373, fixed by PR #4501 in 2.10.x and later, not in 2.9).
//
// So a lapse is only a reason to look. LivenessJudge turns lapses, regains, other samples and
// process probes into verdicts; it holds no DDS and no clock of its own (times are passed in),
// so it is unit-tested alone (tests/runtime/liveness_test.cpp):
//   - a watched process on this host is probed (/proc/PID/stat) on every tick, lapse or not:
//     running (R, S, D, ...) is alive whatever liveliness says (a lapse becomes an event);
//     gone (no such pid, a zombie, or a pid reused by another program) is lost; stopped (T, t)
//     for longer than `stop_limit` is lost as frozen, a shorter STOP/CONT is harmless;
//   - a watched process on another host cannot be probed: a lapse opens a confirmation window
//     (`confirm_window`) in which any sample from it (a done, an announcement, liveliness
//     regained) clears it; when the window closes with nothing heard, it is lost. With
//     `silence_is_lapse` (heartbeating watched ones), silence alone for the window is lost too.
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

enum class ProcessState {
  running,  // R, S, D, I, W, ...: scheduled or waiting, alive
  stopped,  // T or t: SIGSTOP/SIGTSTP or a tracer; alive but frozen
  gone,     // no such pid, a zombie (Z), dead (X), or a pid now running another program
};

struct ProcessProbe {
  ProcessState state = ProcessState::gone;
  char code = '?';  // the state letter of /proc/PID/stat ('?' when there is none)
};

// Reads /proc/PID/stat. When `cmdline_must_contain` is not empty, a process whose command line
// does not contain it is reported gone (its pid was reused after the one we knew exited).
ProcessProbe probe_process(pid_t pid, const std::string& cmdline_must_contain = "");
const char* to_string(ProcessState s);
// This host's name (gethostname), "unknown" when it has none: a watched process is probed only
// when its announced host equals this.
const std::string& this_host_name();

class LivenessJudge {
 public:
  using Clock = std::chrono::steady_clock;
  struct Options {
    std::chrono::milliseconds lease{1000};           // the watched writers' lease (for messages)
    std::chrono::milliseconds stop_limit{1000};      // a stopped process longer than this is lost
    std::chrono::milliseconds confirm_window{5000};  // unprobeable: how long a lapse may last
    // Unprobeable ones that send heartbeats: silence for confirm_window is a loss even without
    // a lapse (Fast DDS 2.9 may never report one, see above). Needs on_sample() at the start.
    bool silence_is_lapse = false;
  };
  enum class Kind {
    lapsed,    // liveliness lapsed but the process is alive: an event, never a loss
    regained,  // liveliness back after a lapse: an event
    lost,      // a verdict: gone, frozen, or silent past the confirmation window
  };
  struct Finding {
    std::size_t who = 0;
    Kind kind = Kind::lapsed;
    std::string detail;  // why, in words, for the event or the loss
  };
  // probe(who): the process's state when it can be probed from here, nullopt when it cannot
  // (another host, no pid known yet).
  using Probe = std::function<std::optional<ProcessProbe>(std::size_t who)>;

  LivenessJudge(std::size_t count, Options options);

  // Exits of this one are reported by someone who knows more (the launcher: the exit code and
  // the log), so a probe finding it gone is not turned into a verdict here.
  void set_exit_watched(std::size_t who, bool watched);
  void on_lapse(std::size_t who, Clock::time_point now);
  void on_regain(std::size_t who, Clock::time_point now);
  // Any other sample from it (a done, an announcement): proof of life for an unprobeable one.
  void on_sample(std::size_t who, Clock::time_point now);
  // No more verdicts about it (lost, swapped out): findings stop.
  void forget(std::size_t who);
  bool lapsed(std::size_t who) const { return state_.at(who).lapsed_since.has_value(); }

  // Probes and decides; call every fraction of a lease. Each loss is reported once.
  std::vector<Finding> tick(Clock::time_point now, const Probe& probe);

  const Options& options() const { return options_; }

 private:
  struct State {
    bool exit_watched = false;
    bool forgotten = false;
    std::optional<Clock::time_point> lapsed_since;  // liveliness currently lapsed
    bool lapse_reported = false;                    // the `lapsed` event is out for this lapse
    std::optional<Clock::time_point> stopped_since;
    std::optional<Clock::time_point> heard_since_lapse;       // the last sample since the lapse
    std::optional<std::chrono::milliseconds> regained_after;  // a lapse ended; not told yet
    char stopped_code = 'T';
    std::optional<std::chrono::milliseconds> stopped_in_lapse;  // a stop seen during the lapse
    std::optional<Clock::time_point> last_heard;                // the last sample of any kind
  };
  Options options_;
  std::vector<State> state_;
};

}  // namespace cosim

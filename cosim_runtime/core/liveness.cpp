#include "cosim/core/liveness.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace cosim {
namespace {

std::string ms(std::chrono::milliseconds d) { return std::to_string(d.count()) + " ms"; }

std::string ms_since(LivenessJudge::Clock::time_point from, LivenessJudge::Clock::time_point to) {
  return ms(std::chrono::duration_cast<std::chrono::milliseconds>(to - from));
}

}  // namespace

ProcessProbe probe_process(pid_t pid, const std::string& cmdline_must_contain) {
  ProcessProbe p;
  if (pid <= 0) return p;
  const std::string dir = "/proc/" + std::to_string(pid);
  std::ifstream stat(dir + "/stat");
  std::string line;
  if (!stat || !std::getline(stat, line)) return p;  // no such process
  // "PID (COMM) S ...": COMM may hold spaces and parentheses, the state follows the last ')'.
  const auto close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return p;
  p.code = line[close + 2];
  switch (p.code) {
    case 'Z':
    case 'X':
    case 'x':
      p.state = ProcessState::gone;
      return p;
    case 'T':
    case 't':
      p.state = ProcessState::stopped;
      break;
    default:
      p.state = ProcessState::running;
  }
  if (!cmdline_must_contain.empty()) {
    std::ifstream in(dir + "/cmdline");
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    if (cmd.find(cmdline_must_contain) == std::string::npos) p.state = ProcessState::gone;
  }
  return p;
}

const char* to_string(ProcessState s) {
  switch (s) {
    case ProcessState::running:
      return "running";
    case ProcessState::stopped:
      return "stopped";
    case ProcessState::gone:
      return "gone";
  }
  return "?";
}

const std::string& this_host_name() {
  static const std::string name = [] {
    char buf[256] = {0};
    if (gethostname(buf, sizeof(buf) - 1) != 0 || buf[0] == '\0') return std::string("unknown");
    return std::string(buf);
  }();
  return name;
}

LivenessJudge::LivenessJudge(std::size_t count, Options options)
    : options_(options), state_(count) {}

void LivenessJudge::set_exit_watched(std::size_t who, bool watched) {
  state_.at(who).exit_watched = watched;
}

void LivenessJudge::on_lapse(std::size_t who, Clock::time_point now) {
  State& s = state_.at(who);
  if (s.forgotten || s.lapsed_since) return;
  s.lapsed_since = now;
  s.lapse_reported = false;
  s.heard_since_lapse.reset();
  s.stopped_in_lapse.reset();
}

void LivenessJudge::on_regain(std::size_t who, Clock::time_point now) {
  State& s = state_.at(who);
  if (s.forgotten || !s.lapsed_since) return;
  s.regained_after = std::chrono::duration_cast<std::chrono::milliseconds>(now - *s.lapsed_since);
  s.lapsed_since.reset();
  s.heard_since_lapse.reset();
}

void LivenessJudge::on_sample(std::size_t who, Clock::time_point now) {
  State& s = state_.at(who);
  s.last_heard = now;
  if (s.lapsed_since) s.heard_since_lapse = now;
}

void LivenessJudge::forget(std::size_t who) { state_.at(who).forgotten = true; }

std::vector<LivenessJudge::Finding> LivenessJudge::tick(Clock::time_point now, const Probe& probe) {
  std::vector<Finding> out;
  const std::string lapse = "its DDS liveliness lapsed (lease " + ms(options_.lease) + ")";
  for (std::size_t i = 0; i < state_.size(); ++i) {
    State& s = state_[i];
    if (s.forgotten) continue;
    if (s.regained_after) {
      // Reported before the loss checks: a lapse that ended is history whatever happens next.
      out.push_back({i, Kind::regained,
                     "DDS liveliness regained after " + ms(*s.regained_after) +
                         (s.lapse_reported ? "" : " (the lapse ended before it was confirmed)")});
      s.regained_after.reset();
    }
    const std::optional<ProcessProbe> p = probe ? probe(i) : std::nullopt;
    if (p) {
      if (p->state == ProcessState::gone) {
        if (s.exit_watched) continue;  // whoever watches its exit says how it ended
        s.forgotten = true;
        out.push_back({i, Kind::lost,
                       std::string("its process is gone (") +
                           (p->code == '?' ? "no such pid" : std::string("state ") + p->code) +
                           ")" + (s.lapsed_since ? " after " + lapse : "")});
        continue;
      }
      if (p->state == ProcessState::stopped) {
        if (!s.stopped_since) {
          s.stopped_since = now;
          s.stopped_code = p->code;
        }
        if (now - *s.stopped_since > options_.stop_limit) {
          s.forgotten = true;
          out.push_back({i, Kind::lost,
                         std::string("its process is frozen: stopped (state ") + s.stopped_code +
                             ", SIGSTOP or a debugger) for more than " + ms(options_.stop_limit)});
        }
        continue;
      }
      if (s.stopped_since) {
        // Running again: a STOP/CONT shorter than the limit is harmless.
        if (s.lapsed_since)
          s.stopped_in_lapse =
              std::chrono::duration_cast<std::chrono::milliseconds>(now - *s.stopped_since);
        s.stopped_since.reset();
      }
      if (s.lapsed_since && !s.lapse_reported) {
        s.lapse_reported = true;
        const std::string state = "(state " + std::string(1, p->code) + ")";
        out.push_back(
            {i, Kind::lapsed,
             lapse + " but its process " +
                 (s.stopped_in_lapse ? "was stopped for about " + ms(*s.stopped_in_lapse) +
                                           " and runs again " + state
                                     : "is running " + state) +
                 ": not a loss"});
      }
      continue;
    }
    if (!s.lapsed_since) {
      if (options_.silence_is_lapse && s.last_heard &&
          now - *s.last_heard > options_.confirm_window) {
        s.forgotten = true;
        out.push_back({i, Kind::lost,
                       "nothing arrived from it (not even its heartbeat) for " +
                           ms(options_.confirm_window) +
                           " (its process cannot be probed from this host)"});
      }
      continue;
    }
    // Cannot be probed from here: only what arrives from it tells.
    if (s.heard_since_lapse && !s.lapse_reported) {
      s.lapse_reported = true;
      out.push_back({i, Kind::lapsed,
                     lapse + " but samples from it still arrive (" +
                         ms_since(*s.lapsed_since, *s.heard_since_lapse) +
                         " after the lapse): not a loss"});
    }
    const Clock::time_point silent_since = s.heard_since_lapse.value_or(*s.lapsed_since);
    if (now - silent_since > options_.confirm_window) {
      s.forgotten = true;
      out.push_back({i, Kind::lost,
                     lapse + " and nothing arrived from it for " + ms(options_.confirm_window) +
                         " (its process cannot be probed from this host)"});
    }
  }
  return out;
}

}  // namespace cosim

// LivenessJudge (a lapse is a hint, a probe or silence past the window is the verdict) and the
// /proc probe, on child processes this test forks and always reaps.
#include "cosim/core/liveness.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

using namespace cosim;
using namespace std::chrono_literals;
using Clock = LivenessJudge::Clock;

namespace {

LivenessJudge::Options options() {
  LivenessJudge::Options o;
  o.lease = 200ms;
  o.stop_limit = 200ms;
  o.confirm_window = 1000ms;
  return o;
}

ProcessProbe probe(char code) {
  ProcessProbe p;
  p.code = code;
  p.state = code == 'T' ? ProcessState::stopped
                        : (code == 'Z' || code == '?' ? ProcessState::gone : ProcessState::running);
  return p;
}

// A probe that answers `code` for participant 0 and "cannot be probed" for the others.
LivenessJudge::Probe local(const char& code) {
  return [&code](std::size_t who) -> std::optional<ProcessProbe> {
    if (who != 0) return std::nullopt;
    return probe(code);
  };
}

// A child that sleeps until killed; the guard kills and reaps it whatever the test does.
struct Child {
  pid_t pid = -1;
  Child() {
    pid = fork();
    if (pid == 0) {
      while (true) pause();
    }
  }
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

ProcessState wait_state(pid_t pid, ProcessState want) {
  for (int i = 0; i < 2000; ++i) {
    const ProcessState s = probe_process(pid).state;
    if (s == want) return s;
    std::this_thread::sleep_for(1ms);
  }
  return probe_process(pid).state;
}

}  // namespace

TEST(LivenessJudge, ALapseOfARunningProcessIsAnEventNeverALoss) {
  LivenessJudge j(2, options());
  char code = 'R';
  const auto t0 = Clock::now();
  j.on_lapse(0, t0);
  auto f = j.tick(t0 + 10ms, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::lapsed);
  EXPECT_NE(f[0].detail.find("its process is running (state R)"), std::string::npos) << f[0].detail;
  // However long the lapse lasts, a running process is not lost.
  EXPECT_TRUE(j.tick(t0 + 60s, local(code)).empty());
  j.on_regain(0, t0 + 61s);
  f = j.tick(t0 + 61s, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::regained);
  EXPECT_NE(f[0].detail.find("61000 ms"), std::string::npos) << f[0].detail;
}

TEST(LivenessJudge, AGoneProcessIsLostOnceWithItsCause) {
  LivenessJudge j(1, options());
  char code = 'Z';
  const auto t0 = Clock::now();
  j.on_lapse(0, t0);
  auto f = j.tick(t0, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::lost);
  EXPECT_NE(f[0].detail.find("its process is gone (state Z) after its DDS liveliness lapsed"),
            std::string::npos)
      << f[0].detail;
  EXPECT_TRUE(j.tick(t0 + 1s, local(code)).empty());  // reported once
  // Without a lapse (Fast DDS may never report one) the probe alone finds it.
  LivenessJudge k(1, options());
  code = '?';
  f = k.tick(t0, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].detail, "its process is gone (no such pid)");
}

TEST(LivenessJudge, AnExitWatchedElsewhereIsLeftToTheWatcher) {
  LivenessJudge j(1, options());
  j.set_exit_watched(0, true);
  char code = 'Z';
  EXPECT_TRUE(j.tick(Clock::now(), local(code)).empty());
  code = 'T';  // but a stop is still ours to see
  const auto t0 = Clock::now();
  EXPECT_TRUE(j.tick(t0, local(code)).empty());
  EXPECT_EQ(j.tick(t0 + 201ms, local(code)).size(), 1u);
}

TEST(LivenessJudge, StopShorterThanTheLimitIsHarmlessLongerIsFrozen) {
  LivenessJudge j(1, options());
  char code = 'T';
  const auto t0 = Clock::now();
  EXPECT_TRUE(j.tick(t0, local(code)).empty());
  EXPECT_TRUE(j.tick(t0 + 150ms, local(code)).empty());
  code = 'S';  // SIGCONT
  EXPECT_TRUE(j.tick(t0 + 190ms, local(code)).empty());
  code = 'T';  // a new stop counts from its own start
  EXPECT_TRUE(j.tick(t0 + 300ms, local(code)).empty());
  EXPECT_TRUE(j.tick(t0 + 500ms, local(code)).empty());
  const auto f = j.tick(t0 + 501ms, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::lost);
  EXPECT_NE(f[0].detail.find("frozen: stopped (state T"), std::string::npos) << f[0].detail;
  EXPECT_NE(f[0].detail.find("200 ms"), std::string::npos) << f[0].detail;
}

TEST(LivenessJudge, AnUnprobeableLapseIsClearedByAnySampleAndLostAfterTheWindow) {
  LivenessJudge j(2, options());
  char code = 'R';
  const auto t0 = Clock::now();
  j.on_lapse(1, t0);
  EXPECT_TRUE(j.tick(t0 + 900ms, local(code)).empty());
  j.on_sample(1, t0 + 950ms);  // a done: it lives
  auto f = j.tick(t0 + 960ms, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].who, 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::lapsed);
  // The window runs again from the last sample.
  EXPECT_TRUE(j.tick(t0 + 1900ms, local(code)).empty());
  f = j.tick(t0 + 1951ms, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::lost);
  EXPECT_NE(f[0].detail.find("nothing arrived from it for 1000 ms"), std::string::npos);
  // Regained in time: no loss.
  LivenessJudge k(2, options());
  k.on_lapse(1, t0);
  k.on_regain(1, t0 + 500ms);
  f = k.tick(t0 + 2s, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::regained);
  EXPECT_TRUE(k.tick(t0 + 10s, local(code)).empty());
}

TEST(LivenessJudge, SilenceOfAHeartbeatingUnprobeableOneIsALossWithoutAnyLapse) {
  auto o = options();
  o.silence_is_lapse = true;
  LivenessJudge j(2, o);
  char code = 'R';
  const auto t0 = Clock::now();
  j.on_sample(1, t0);
  EXPECT_TRUE(j.tick(t0 + 600ms, local(code)).empty());
  j.on_sample(1, t0 + 700ms);  // a heartbeat
  EXPECT_TRUE(j.tick(t0 + 1500ms, local(code)).empty());
  const auto f = j.tick(t0 + 1701ms, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].who, 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::lost);
  EXPECT_NE(f[0].detail.find("not even its heartbeat"), std::string::npos) << f[0].detail;
  // Without the option, silence alone is no verdict (the orchestrator does not heartbeat
  // while it waits for participants to join).
  LivenessJudge k(2, options());
  k.on_sample(1, t0);
  EXPECT_TRUE(k.tick(t0 + 10s, local(code)).empty());
}

TEST(LivenessJudge, ALapseDuringAShortStopSaysSo) {
  LivenessJudge j(1, options());
  char code = 'T';
  const auto t0 = Clock::now();
  j.on_lapse(0, t0);
  EXPECT_TRUE(j.tick(t0 + 10ms, local(code)).empty());
  code = 'S';
  const auto f = j.tick(t0 + 150ms, local(code));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, LivenessJudge::Kind::lapsed);
  EXPECT_NE(f[0].detail.find("was stopped for about 140 ms and runs again (state S)"),
            std::string::npos)
      << f[0].detail;
}

TEST(LivenessJudge, ForgottenParticipantsGetNoVerdicts) {
  LivenessJudge j(1, options());
  char code = '?';
  j.forget(0);
  EXPECT_TRUE(j.tick(Clock::now(), local(code)).empty());
}

TEST(ProcessProbe, ReadsRunningStoppedZombieAndGoneFromProc) {
  EXPECT_EQ(probe_process(getpid()).state, ProcessState::running);
  pid_t reaped = -1;
  {
    Child c;
    ASSERT_GT(c.pid, 0);
    EXPECT_EQ(wait_state(c.pid, ProcessState::running), ProcessState::running);
    kill(c.pid, SIGSTOP);
    EXPECT_EQ(wait_state(c.pid, ProcessState::stopped), ProcessState::stopped);
    EXPECT_EQ(probe_process(c.pid).code, 'T');
    kill(c.pid, SIGCONT);
    EXPECT_EQ(wait_state(c.pid, ProcessState::running), ProcessState::running);
    // A live pid whose command line lacks the expected text is someone else's: gone.
    EXPECT_EQ(probe_process(c.pid, "--run no_such_run_id").state, ProcessState::gone);
    kill(c.pid, SIGKILL);
    EXPECT_EQ(wait_state(c.pid, ProcessState::gone), ProcessState::gone);  // a zombie
    EXPECT_EQ(probe_process(c.pid).code, 'Z');
    reaped = c.pid;
  }
  EXPECT_EQ(probe_process(reaped).state, ProcessState::gone);
  EXPECT_EQ(probe_process(reaped).code, '?');
  EXPECT_EQ(probe_process(-1).state, ProcessState::gone);
}

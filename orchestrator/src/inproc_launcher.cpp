#include "cosim/orchestrator/inproc_launcher.hpp"

#include <csignal>
#include <cstdio>

#include "cosim/core/run_service.hpp"
#include "cosim/core/signal_flag.hpp"

namespace cosim {

InprocLauncher::~InprocLauncher() {
  for (auto& p : participants_)
    if (p->thread.joinable()) p->thread.join();
}

void InprocLauncher::start(const ServiceEntry& service, const ParticipantOptions& options) {
  auto p = std::make_shared<Participant>();
  p->state.name = options.name;
  {
    std::lock_guard lock(board_->mu);
    participants_.push_back(p);
  }
  // The entry is a function-local static of its service: it outlives every thread.
  p->thread = std::thread([board = board_, p, &service, options] {
    const ServiceOutcome out = run_service(service, options, "cosim run --inproc");
    std::lock_guard lock(board->mu);
    p->state.exited = true;
    p->state.exit_code = out.exit_code;
    p->message = out.message;
    board->ended.notify_all();
  });
}

std::vector<ChildProcess> InprocLauncher::poll() {
  std::lock_guard lock(board_->mu);
  std::vector<ChildProcess> out;
  for (auto& p : participants_)
    if (p->state.exited && !p->reported) {
      p->reported = true;
      out.push_back(p->state);
    }
  return out;
}

void InprocLauncher::stop_all(std::chrono::milliseconds grace) {
  std::unique_lock lock(board_->mu);
  auto all_ended = [&] {
    for (const auto& p : participants_)
      if (!p->state.exited) return false;
    return true;
  };
  // A process would get SIGTERM after the first grace; what its handler does is raise the
  // signal flag that every wait of the runtime checks, so that is what a thread gets. Only
  // `cosim run` runs participants in-process, once per process: nothing else runs after it.
  if (!board_->ended.wait_for(lock, grace, all_ended)) {
    signal_flag().raise_from_handler(SIGTERM);
    board_->ended.wait_for(lock, grace, all_ended);
  }
  if (!all_ended()) {
    for (auto& p : participants_) {
      if (p->state.exited || !p->thread.joinable()) continue;
      std::fprintf(stderr,
                   "[cosim] participant '%s' (a thread) did not end within %lld ms of the "
                   "shutdown and the stop; it is left running until this process exits\n",
                   p->state.name.c_str(), static_cast<long long>(2 * grace.count()));
      p->thread.detach();
    }
  }
  lock.unlock();
  for (auto& p : participants_)
    if (p->thread.joinable()) p->thread.join();
}

std::vector<ChildProcess> InprocLauncher::snapshot() const {
  std::lock_guard lock(board_->mu);
  std::vector<ChildProcess> out;
  for (const auto& p : participants_) out.push_back(p->state);
  return out;
}

std::string InprocLauncher::last_words(const ChildProcess& c) const {
  std::lock_guard lock(board_->mu);
  for (const auto& p : participants_)
    if (p->state.name == c.name && !p->message.empty()) return "it said: " + p->message;
  return "";
}

}  // namespace cosim

#include "cosim/orchestrator/inproc_launcher.hpp"

#include <cstdio>

#include "cosim/core/run_service.hpp"

namespace cosim {

InprocLauncher::~InprocLauncher() {
  for (auto& p : participants_)
    if (p->thread.joinable()) p->thread.join();
}

void InprocLauncher::start(const ServiceEntry& service, const ParticipantOptions& options) {
  auto p = std::make_unique<Participant>();
  p->state.name = options.name;
  Participant* raw = p.get();
  {
    std::lock_guard lock(mu_);
    participants_.push_back(std::move(p));
  }
  raw->thread = std::thread([this, raw, &service, options] {
    const ServiceOutcome out = run_service(service, options, "cosim run --inproc");
    std::lock_guard lock(mu_);
    raw->state.exited = true;
    raw->state.exit_code = out.exit_code;
    raw->message = out.message;
    ended_.notify_all();
  });
}

std::vector<ChildProcess> InprocLauncher::poll() {
  std::lock_guard lock(mu_);
  std::vector<ChildProcess> out;
  for (auto& p : participants_)
    if (p->state.exited && !p->reported) {
      p->reported = true;
      out.push_back(p->state);
    }
  return out;
}

void InprocLauncher::stop_all(std::chrono::milliseconds grace) {
  std::unique_lock lock(mu_);
  auto all_ended = [&] {
    for (const auto& p : participants_)
      if (!p->state.exited) return false;
    return true;
  };
  // Both graces of a process launcher's stop: nothing can be sent to a thread in between.
  if (!ended_.wait_for(lock, 2 * grace, all_ended)) {
    for (auto& p : participants_) {
      if (p->state.exited || !p->thread.joinable()) continue;
      std::fprintf(stderr,
                   "[cosim] participant '%s' (a thread) did not end within %lld ms of the "
                   "shutdown; it is left running until this process exits\n",
                   p->state.name.c_str(), static_cast<long long>(2 * grace.count()));
      p->thread.detach();
    }
  }
  lock.unlock();
  for (auto& p : participants_)
    if (p->thread.joinable()) p->thread.join();
}

std::vector<ChildProcess> InprocLauncher::snapshot() const {
  std::lock_guard lock(mu_);
  std::vector<ChildProcess> out;
  for (const auto& p : participants_) out.push_back(p->state);
  return out;
}

std::string InprocLauncher::last_words(const ChildProcess& c) const {
  std::lock_guard lock(mu_);
  for (const auto& p : participants_)
    if (p->state.name == c.name && !p->message.empty()) return "it said: " + p->message;
  return "";
}

}  // namespace cosim

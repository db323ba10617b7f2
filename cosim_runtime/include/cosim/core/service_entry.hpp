#pragma once
// What a service is to the runtime: its name (the catalog's), a one-line description for its
// --help, and its set-up, which creates the ports and sets the step handlers on a runtime that
// has its RunConfig. One entry per service, defined in the service's own *_service.cpp; its
// executable (service_main) and `cosim run --inproc` (a thread per participant) run the same
// entry.
#include <functional>
#include <string>

namespace cosim {

class ParticipantRuntime;

struct ServiceEntry {
  std::string name;
  std::string about;
  std::function<void(ParticipantRuntime&)> configure;
  // Whether `cosim validate` may run the set-up to check the settings (on a check-only runtime,
  // ParticipantRuntime::CheckOnly): false for a set-up with effects outside the process (the
  // recorder creates the run's files).
  bool check_by_set_up = true;
};

}  // namespace cosim

#pragma once
// What the orchestrator's protocol core asks its transport adapter to send (see
// step_coordinator.hpp). The core decides; the adapter only writes, in this order: admissions,
// rosters, grants, swap replies. A replacement is admitted before it is granted, and rosters
// come before grants because a participant runs a granted step only once it holds the roster
// the grant names.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cosim/types/protocol_types.hpp"

namespace cosim::protocol {

struct GrantMessage {
  std::size_t to = 0;  // index of the expected participant
  StepGrant grant;
};

struct CoordinatorActions {
  std::vector<Roster> rosters;  // every version published, oldest first
  std::vector<GrantMessage> grants;
  std::vector<SwapReply> swap_replies;
  std::vector<Announcement> admissions;  // answers to announcements (admitted or refused)
  // Every participant reported this step done (the adapter times it, and paces the next).
  std::optional<StepIndex> completed_step;
  // A participant whose liveness verdict is made (lost): its judge forgets it.
  std::vector<std::size_t> verdicts;

  void clear() {
    rosters.clear();
    grants.clear();
    swap_replies.clear();
    admissions.clear();
    completed_step.reset();
    verdicts.clear();
  }
  bool empty() const {
    return rosters.empty() && grants.empty() && swap_replies.empty() && admissions.empty() &&
           !completed_step && verdicts.empty();
  }
};

}  // namespace cosim::protocol

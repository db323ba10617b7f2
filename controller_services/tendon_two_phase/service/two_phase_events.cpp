#include "two_phase_events.hpp"

#include <cstdio>

namespace cosim {

void TwoPhaseEvents::after_step(ParticipantRuntime& rt, const StepContext& ctx,
                                const TwoPhaseOutput& out, const TwoPhaseSupervisor& supervisor,
                                const TendonArmState& m) {
  if (out.switched) {
    const TendonJointSetpoint& t = supervisor.plan()->target;
    char d[200];
    std::snprintf(d, sizeof(d),
                  "phase 2 (LQR, eq. 6.3) takes over at t = %.3f s; error (theta, phi, psi) = "
                  "(%.4f, %.4f, %.4f) rad",
                  ctx.t(), m.theta - t.theta, m.phi - t.phi, m.psi - t.psi);
    rt.report_event(ctx.step, "phase", d);
  }
  for (std::size_t i = 0; i < 4; ++i)
    if (out.saturated[i] != TendonSaturation::kNone && !saturated_once_[i]) {
      saturated_once_[i] = true;
      rt.report_event(ctx.step, "saturation",
                      "motor " + std::to_string(i + 1) + " current clamped to " +
                          (out.saturated[i] == TendonSaturation::kLow
                               ? std::string("0 A")
                               : std::to_string(supervisor.u_max()) + " A") +
                          " in phase 2 (" + first_time_ + ")");
    }
}

}  // namespace cosim

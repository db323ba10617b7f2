// cmg_pd: the PD law of cmg_pd_law.hpp as a lock-step participant, in an executable of its own.
// Its catalog entry is cmg_pd.service.yaml beside it: the two must agree (the runtime refuses a
// port the entry does not declare, or a declared one the set-up never creates).
#include "cmg_pd_law.hpp"
#include "cosim/core/participant_runtime.hpp"
#include "cosim/core/require_finite.hpp"
#include "cosim/core/service_main.hpp"

namespace {

void configure(cosim::ParticipantRuntime& rt) {
  const cosim::Settings& s = rt.settings();
  cosim::CmgPdLawParameters p;
  p.kp = s.get_double("kp", p.kp);
  p.kd = s.get_double("kd", p.kd);
  if (p.kp <= 0) s.fail("kp", "must be > 0 (1/s^2)");
  if (p.kd < 0) s.fail("kd", "must be >= 0 (1/s)");
  const cosim::CmgPdLaw law(p);
  auto& meas = rt.input<cosim::CmgMeasurement>("measurement");
  auto& cmd = rt.output<cosim::CmgCommand>("command");
  rt.declare_memoryless();  // the command of step k depends on the measurement of step k only
  rt.on_outputs([law, &meas, &cmd](const cosim::StepContext& ctx) {
    const cosim::CmgMeasurement& m = meas.at(ctx.step);
    cosim::require_finite(m, "measurement", ctx.step);
    cmd.publish(ctx, law(m));
  });
}

}  // namespace

int main(int argc, char** argv) {
  static const cosim::ServiceEntry entry{
      "cmg_pd", "cmg_pd: a PD law on the CMG platform (SDK example)", configure};
  return cosim::service_main(argc, argv, entry);
}

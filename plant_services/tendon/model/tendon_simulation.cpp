#include "tendon_simulation.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim {

std::vector<TendonSample> simulate_constant(const TendonModel& model, TendonState x0,
                                            TendonCommand u, double duration, double sample_dt,
                                            CvodeSettings settings, TendonDomainPolicy policy) {
  if (!(sample_dt > 0.0)) throw std::invalid_argument("simulate_constant: sample_dt must be > 0");
  if (!(duration >= 0.0)) throw std::invalid_argument("simulate_constant: duration must be >= 0");
  const long n = std::lround(duration / sample_dt);
  // The stepper applies the policy itself only as kContinue; this function decides.
  TendonPlantStepper stepper(model, settings, TendonDomainPolicy::kContinue);

  std::vector<TendonSample> table;
  table.reserve(static_cast<std::size_t>(n) + 1);
  TendonSample first;
  first.t = 0.0;
  first.state = x0;
  const TendonEvaluation e0 = model.evaluate(x0, u);
  if (e0.violation && e0.violation->kind == TendonDomainViolation::Kind::kSingularAngle) {
    throw TendonDomainError(*e0.violation);
  }
  first.outputs = e0.outputs;
  first.violation = e0.violation;
  table.push_back(first);
  if (first.violation && policy == TendonDomainPolicy::kStop) return table;

  TendonState x = x0;
  for (long k = 1; k <= n; ++k) {
    // t_k from k, not by accumulation, so the sample times are exact multiples of sample_dt.
    const double t0 = static_cast<double>(k - 1) * sample_dt;
    const double t1 = static_cast<double>(k) * sample_dt;
    const TendonStepResult r = stepper.step(x, u, t0, t1 - t0);
    x = r.state;
    TendonSample s;
    s.t = t1;
    s.state = r.state;
    s.outputs = r.outputs;
    // The start-of-step check repeats the previous sample's end check; report only the end.
    const TendonEvaluation end = model.evaluate(r.state, u);
    s.violation = end.violation;
    table.push_back(s);
    if (s.violation && policy == TendonDomainPolicy::kStop) break;
  }
  return table;
}

}  // namespace cosim

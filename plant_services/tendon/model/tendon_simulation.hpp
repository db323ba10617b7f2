#pragma once
// A response table of a tendon-arm model under constant motor currents: the basis of Table 2-1
// and of `tendon_plant --simulate`.
//
// Units: SI (s, rad, rad/s, A, N).

#include <optional>
#include <vector>

#include "tendon_model.hpp"
#include "tendon_plant_stepper.hpp"

namespace cosim {

struct TendonSample {
  double t = 0.0;         // s
  TendonState state;      // x(t)
  TendonOutputs outputs;  // tensions, motor angles, lengths, wrapping case at x(t)
  std::optional<TendonDomainViolation> violation;  // domain violation at this sample
};

// Samples at t_k = k sample_dt, k = 0..round(duration / sample_dt), starting from x0 with u held
// throughout (each interval is one TendonPlantStepper step, so the table is what a co-simulation
// with step sample_dt would see). policy kStop: the table ends at the first sample with a
// violation (that sample is included, violation set); kContinue: every sample carries its own
// violation, if any. A singular angle reached inside an interval throws TendonDomainError (there
// is no state to report). Throws std::invalid_argument for sample_dt <= 0 or duration < 0.
std::vector<TendonSample> simulate_constant(
    const TendonModel& model, TendonState x0, TendonCommand u, double duration, double sample_dt,
    CvodeSettings settings = default_tendon_cvode_settings(),
    TendonDomainPolicy policy = TendonDomainPolicy::kStop);

}  // namespace cosim

#pragma once
// The settings of an impairment channel (plant_services/channels), parsed and checked in one
// place: the channel services build their models from a ChannelSettings, and `cosim validate`
// runs the same parse (ServiceSpec::check_settings), so whatever a channel would refuse at start
// is refused before anything starts, with the key and the file named.
//
// Keys (all optional; no key = an ideal channel that passes its input on in the same step):
//   delay: DURATION | "replay FILE"   transport delay, any duration (delay_steps: N shorthand)
//   buffer: DURATION                  longest delay the channel holds (buffer_steps: N; 1024
//                                     steps by default); a sample whose drawn delay is longer
//                                     is dropped on arrival (`late`)
//   jitter: {distribution: uniform, min, max} | {distribution: normal, mean, std} (truncated at
//           0) | {distribution: exponential, mean, offset} | {distribution: empirical, file}
//   loss: {model: bernoulli, p} | {model: gilbert_elliott, p_good_to_bad, p_bad_to_good,
//         loss_good (0), loss_bad (1)}
//   on_loss: hold | zero
//   bias, noise_std, quantization: a number for every field, or {FIELD: number}
//   saturation: [lo, hi] for every field, or {FIELD: [lo, hi]}
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cosim/core/record_fields.hpp"
#include "cosim/core/scenario.hpp"
#include "cosim/core/settings.hpp"
#include "cosim/sim_time.hpp"

namespace cosim {

enum class JitterKind { none, uniform, normal, exponential, empirical };
enum class LossKind { none, bernoulli, gilbert_elliott };
enum class OnLoss { hold, zero };

// Extra delay per sample, in seconds.
struct JitterSpec {
  JitterKind kind = JitterKind::none;
  double min = 0, max = 0;      // uniform
  double mean = 0, std = 0;     // normal (before truncation at 0); exponential: mean
  double offset = 0;            // exponential: added to every draw
  std::vector<double> values;   // empirical: the measured delays (s)
  std::vector<double> weights;  // empirical: a count per value (a histogram), or empty
  std::string file;             // empirical: where the values came from
  // The largest draw possible (s), or a negative number when unbounded.
  double upper_bound() const;
  double lower_bound() const;
};

struct LossSpec {
  LossKind kind = LossKind::none;
  double p = 0;                                                              // bernoulli
  double p_good_to_bad = 0, p_bad_to_good = 1, loss_good = 0, loss_bad = 1;  // gilbert_elliott
};

// One row of a recorded draws log, replayed by `delay: replay FILE`.
struct ReplayedDraw {
  double jitter = 0;  // s
  bool lost = false;
};

struct ChannelSettings {
  SimTimeNs delay_ns = 0;  // fixed part of every sample's delay
  SimTimeNs buffer_ns = 0;
  JitterSpec jitter;
  LossSpec loss;
  OnLoss on_loss = OnLoss::hold;
  std::string replay_file;             // non-empty: jitter and losses come from this draws log
  std::vector<ReplayedDraw> replayed;  // its rows, step 0 first
  // Value shaping, one entry per field of the channel's value type (0 / none where unset).
  std::vector<double> bias, noise_std, lsb;
  std::vector<double> lo, hi;  // saturation limits (-inf / +inf where unset)

  bool has_noise() const;
  bool shapes_values() const;  // any bias, noise, quantization or saturation
  bool ideal() const;          // no delay, jitter, loss or shaping: y[k] = u[k]
};

// What kind of channel: a sensor samples a continuous signal (its delay shifts the sampling
// instant, see plant_services/channels/model/impaired_link.hpp), an actuator a piecewise-constant
// one (its delay shifts the switching instants).
enum class ChannelKind { sensor, actuator };

struct ChannelFields {
  std::vector<std::string> names;         // the value type's fields, in order
  std::vector<std::string> noise_fields;  // which fields a scalar noise_std applies to
};

// The fields of a channel whose values are of type Out.
template <class Out>
ChannelFields channel_fields(std::vector<std::string> noise_fields) {
  return {RecordFields<Out>::names(), std::move(noise_fields)};
}

// Parses and checks a channel participant's settings; throws ScenarioError naming the key (and
// the file, for empirical and replayed delays). Relative file names are taken from the
// scenario file's directory.
ChannelSettings parse_channel_settings(const Settings& s, const Scenario& sc,
                                       const ChannelFields& fields, ChannelKind kind);

// The most parts (1 + switches) an actuator channel's sample of one step can need with a
// bounded jitter, or -1 when the jitter is unbounded (then a step that needs more fails).
int max_switches_per_step(const ChannelSettings& c, SimTimeNs step_ns);

// The lag a sensor channel needs from its producer (ServiceSpec::sample_lags): the fractional
// part of its delay, delay mod step, or 0 for a whole number of steps.
SimTimeNs sensor_sampling_lag(const ChannelSettings& c, SimTimeNs step_ns);

// A file name from a setting, relative to the scenario file's directory unless absolute.
std::string resolve_scenario_path(const Scenario& sc, const std::string& path);

}  // namespace cosim

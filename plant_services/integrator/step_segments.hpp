#pragma once
// How a plant integrates one step [t_k, t_k + h] when its input changes inside the step or a
// delayed sensor samples it between steps: the step is cut at every command switch (the offsets
// of the command's sub-step parts, see SampleHeader) and at every sampling instant h - lag that
// a consumer asked for, and CVODE is run segment by segment (stopped exactly at each cut, then
// restarted with the new held input), so each switch acts at its exact instant and each sample
// is the state at its exact instant. No cut: one segment, the plain zero-order-hold step.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "cosim/sim_time.hpp"
#include "cosim/types/sample_header.hpp"

namespace cosim {

struct StepSegment {
  SimTimeNs begin_ns = 0;  // offsets from t_k
  SimTimeNs end_ns = 0;
  std::size_t input = 0;  // which input part holds over the segment (0 = the step's own)
  int sample = -1;        // index into `lags` of the sample taken at end_ns, or -1
};

// switch_offsets: increasing, each in (0, h): input part i + 1 takes effect at switch_offsets[i].
// lags: each in (0, h): the state at h - lag is wanted (the sample of step k + 1 at offset -lag).
inline std::vector<StepSegment> split_step(SimTimeNs h,
                                           const std::vector<SimTimeNs>& switch_offsets,
                                           const std::vector<SimTimeNs>& lags) {
  std::vector<SimTimeNs> cuts;
  for (SimTimeNs s : switch_offsets)
    if (s > 0 && s < h) cuts.push_back(s);
  for (SimTimeNs lag : lags)
    if (lag > 0 && lag < h) cuts.push_back(h - lag);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  cuts.push_back(h);
  std::vector<StepSegment> out;
  SimTimeNs begin = 0;
  std::size_t input = 0;
  for (SimTimeNs end : cuts) {
    while (input < switch_offsets.size() && switch_offsets[input] <= begin) ++input;
    StepSegment seg{begin, end, input, -1};
    for (std::size_t i = 0; i < lags.size(); ++i)
      if (h - lags[i] == end) seg.sample = static_cast<int>(i);
    out.push_back(seg);
    begin = end;
  }
  return out;
}

// The switch offsets of a command sample's parts (part 0 acts from t_k, part i from its offset).
template <class T>
std::vector<SimTimeNs> switch_offsets(const std::vector<Stamped<T>>& parts) {
  std::vector<SimTimeNs> out;
  for (const auto& p : parts)
    if (p.header.part > 0) out.push_back(p.header.offset_ns);
  return out;
}

// The states a plant sends with its sample of step k at t_k - lag, one per lag the consumers
// asked for, as sub-step parts (largest lag first, so offsets increase). x(t) = x(0) for t < 0.
template <class T>
class LaggedStates {
 public:
  LaggedStates(std::vector<SimTimeNs> lags, const T& x0) : lags_(std::move(lags)) {
    for (auto it = lags_.rbegin(); it != lags_.rend(); ++it) parts_.push_back({-*it, x0});
  }
  const std::vector<SimTimeNs>& lags() const { return lags_; }
  // The state at the end of a segment that split_step marked with `sample` (an index into lags).
  void record(int sample, const T& x) {
    if (sample >= 0) parts_[lags_.size() - 1 - static_cast<std::size_t>(sample)].value = x;
  }
  const std::vector<OffsetValue<T>>& parts() const { return parts_; }

 private:
  std::vector<SimTimeNs> lags_;  // ascending
  std::vector<OffsetValue<T>> parts_;
};

}  // namespace cosim

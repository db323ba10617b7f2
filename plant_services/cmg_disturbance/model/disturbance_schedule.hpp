#pragma once
// External torques on the platform, section IV-D of NASA CR-66904: the report tests its laws
// against a 25 ft-lb step, a 5t ft-lb ramp and 10 sin(pi t), 10 sin(4 pi t), 10 sin(10 pi t)
// ft-lb about x (Table I). Units: ft-lb, seconds. The value at t_k is held over the step
// (zero-order hold), like every other sample of a lock-step run.
#include <string>

#include "cosim/types/cmg_types.hpp"

namespace cosim {

struct DisturbanceSchedule {
  enum class Kind { none, step, ramp, sine };
  enum class Axis { x, y, z };
  Kind kind = Kind::none;
  Axis axis = Axis::x;
  double magnitude = 0.0;  // step: ft-lb
  double slope = 0.0;      // ramp: ft-lb/s
  double amplitude = 0.0;  // sine: ft-lb
  double omega = 0.0;      // sine: rad/s
  double start = 0.0;      // s: zero before

  CmgDisturbance at(double t) const;

  // The report's cases by name: step25, ramp5t, sin_pi, sin_4pi, sin_10pi.
  // Throws std::invalid_argument listing the known names.
  static DisturbanceSchedule preset(const std::string& name);
  static Kind parse_kind(const std::string& s);  // throws std::invalid_argument
  static Axis parse_axis(const std::string& s);  // throws std::invalid_argument
};

}  // namespace cosim

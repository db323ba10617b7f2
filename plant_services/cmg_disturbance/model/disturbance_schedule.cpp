#include "disturbance_schedule.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cosim {

CmgDisturbance DisturbanceSchedule::at(double t) const {
  double m = 0.0;
  if (t >= start) {
    const double tau = t - start;
    switch (kind) {
      case Kind::none:
        m = 0.0;
        break;
      case Kind::step:
        m = magnitude;
        break;
      case Kind::ramp:
        m = slope * tau;
        break;
      case Kind::sine:
        m = amplitude * std::sin(omega * tau);
        break;
    }
  }
  CmgDisturbance d;
  switch (axis) {
    case Axis::x:
      d.m_x = m;
      break;
    case Axis::y:
      d.m_y = m;
      break;
    case Axis::z:
      d.m_z = m;
      break;
  }
  return d;
}

DisturbanceSchedule DisturbanceSchedule::preset(const std::string& name) {
  DisturbanceSchedule s;
  s.axis = Axis::x;
  constexpr double pi = std::numbers::pi;
  if (name == "step25") {
    s.kind = Kind::step;
    s.magnitude = 25.0;  // Table I, "Step Input M_x = 25 ft-lb"
  } else if (name == "ramp5t") {
    s.kind = Kind::ramp;
    s.slope = 5.0;  // Table I, "Ramp Input M_x = 5t ft-lb"
  } else if (name == "sin_pi" || name == "sin_4pi" || name == "sin_10pi") {
    s.kind = Kind::sine;
    s.amplitude = 10.0;  // Table I: 10 sin(pi t), 10 sin(4 pi t), 10 sin(10 pi t) ft-lb
    s.omega = name == "sin_pi" ? pi : name == "sin_4pi" ? 4 * pi : 10 * pi;
  } else {
    throw std::invalid_argument("unknown disturbance preset '" + name +
                                "' (known: step25, ramp5t, sin_pi, sin_4pi, sin_10pi)");
  }
  return s;
}

DisturbanceSchedule::Kind DisturbanceSchedule::parse_kind(const std::string& s) {
  if (s == "none") return Kind::none;
  if (s == "step") return Kind::step;
  if (s == "ramp") return Kind::ramp;
  if (s == "sine") return Kind::sine;
  throw std::invalid_argument("unknown disturbance kind '" + s +
                              "' (known: none, step, ramp, sine)");
}

DisturbanceSchedule::Axis DisturbanceSchedule::parse_axis(const std::string& s) {
  if (s == "x") return Axis::x;
  if (s == "y") return Axis::y;
  if (s == "z") return Axis::z;
  throw std::invalid_argument("unknown axis '" + s + "' (known: x, y, z)");
}

}  // namespace cosim

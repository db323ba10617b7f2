#pragma once
// Where the tendon-arm models stop being valid, and how that is reported.
//
// Two conditions (SI units in every field):
//  * kSingularAngle: |theta| >= pi/2 or |phi| >= pi/2. N of eq. (2.58) (reduced) and the
//    Euler-angle rate map of eq. (2.41) (full) are singular there; the full model also needs the
//    tendon anchors outside the rod (a cos(theta) > rho in eq. 2.8, s (cos^2 phi + sin^2 phi
//    sin^2 theta)^(1/2) > rho in eq. 2.22). Derivatives cannot be computed at all.
//  * kSlackTendon: some F_i < -tension_tolerance, i.e. the motion requires a tendon to push.
//    The equations (built on the "taut tendon" constraint of eq. 2.43) can still be evaluated,
//    but they no longer describe the arm. The caller chooses to stop or to continue.

#include <array>
#include <optional>
#include <stdexcept>
#include <string>

namespace cosim {

struct TendonDomainViolation {
  enum class Kind { kSingularAngle, kSlackTendon };
  Kind kind = Kind::kSingularAngle;
  double theta = 0.0;         // rad, of the offending state
  double phi = 0.0;           // rad
  double psi = 0.0;           // rad
  std::array<double, 4> F{};  // N, tensions (NaN when they could not be computed)
  int tendon = 0;             // 1..4: the most negative tension for kSlackTendon, else 0
  std::string description;    // human-readable, with the values
};

// What to do when a violation is found.
enum class TendonDomainPolicy {
  kStop,      // throw TendonDomainError
  kContinue,  // report it (returned / recorded) and go on; a singular angle always stops
};

class TendonDomainError : public std::runtime_error {
 public:
  explicit TendonDomainError(TendonDomainViolation v);
  const TendonDomainViolation& violation() const noexcept { return violation_; }

 private:
  TendonDomainViolation violation_;
};

// Builders that fill the description with the values.
TendonDomainViolation make_singular_angle_violation(double theta, double phi, double psi,
                                                    const std::string& why);
// Returns a kSlackTendon violation when min_i F_i < -tolerance, nothing otherwise.
std::optional<TendonDomainViolation> check_tensions(double theta, double phi, double psi,
                                                    const std::array<double, 4>& F,
                                                    double tolerance);

}  // namespace cosim

#include "tendon_domain.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace cosim {

namespace {
std::string angles_text(double theta, double phi, double psi) {
  std::ostringstream os;
  os.precision(9);
  os << "theta = " << theta << " rad, phi = " << phi << " rad, psi = " << psi << " rad";
  return os.str();
}
}  // namespace

TendonDomainError::TendonDomainError(TendonDomainViolation v)
    : std::runtime_error(v.description), violation_(std::move(v)) {}

TendonDomainViolation make_singular_angle_violation(double theta, double phi, double psi,
                                                    const std::string& why) {
  TendonDomainViolation v;
  v.kind = TendonDomainViolation::Kind::kSingularAngle;
  v.theta = theta;
  v.phi = phi;
  v.psi = psi;
  v.F.fill(std::numeric_limits<double>::quiet_NaN());
  v.description = "tendon arm outside its domain (" + why + "): " + angles_text(theta, phi, psi);
  return v;
}

std::optional<TendonDomainViolation> check_tensions(double theta, double phi, double psi,
                                                    const std::array<double, 4>& F,
                                                    double tolerance) {
  int worst = -1;
  for (int i = 0; i < 4; ++i) {
    const double f = F[static_cast<std::size_t>(i)];
    // !(f >= -tol) also catches NaN.
    if (!(f >= -tolerance) && (worst < 0 || f < F[static_cast<std::size_t>(worst)])) worst = i;
  }
  if (worst < 0) return std::nullopt;
  TendonDomainViolation v;
  v.kind = TendonDomainViolation::Kind::kSlackTendon;
  v.theta = theta;
  v.phi = phi;
  v.psi = psi;
  v.F = F;
  v.tendon = worst + 1;
  std::ostringstream os;
  os.precision(9);
  os << "tendon " << v.tendon << " would have to push (F" << v.tendon << " = "
     << F[static_cast<std::size_t>(worst)] << " N < 0; F = [" << F[0] << ", " << F[1] << ", "
     << F[2] << ", " << F[3] << "] N) at " << angles_text(theta, phi, psi);
  v.description = os.str();
  return v;
}

}  // namespace cosim

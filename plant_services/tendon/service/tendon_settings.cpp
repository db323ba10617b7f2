#include "tendon_settings.hpp"

#include <algorithm>
#include <map>

#include "cvode_settings_from.hpp"
#include "full_tendon_model.hpp"
#include "reduced_tendon_model.hpp"
#include "tendon_plant_stepper.hpp"

namespace cosim {

TendonParameters tendon_parameters_from(const Settings& s) {
  TendonParameters p;
  const std::map<std::string, double*> fields = {
      {"a", &p.a},     {"b", &p.b},   {"d", &p.d},   {"s", &p.s},   {"t", &p.t},
      {"rho", &p.rho}, {"m", &p.m},   {"J", &p.J},   {"J3", &p.J3}, {"r", &p.r},
      {"K", &p.K},     {"Jm", &p.Jm}, {"Bm", &p.Bm}, {"g", &p.g},   {"R", &p.R}};
  const Settings ps = s.child("parameters");
  for (const auto& key : ps.keys()) {
    auto it = fields.find(key);
    if (it == fields.end())
      ps.fail(key,
              "is not a tendon arm parameter (appendix G: a, b, d, s, t, rho, m, J, J3, r, "
              "K, Jm, Bm; also g, R)");
    *it->second = ps.get_double(key, *it->second);
  }
  return p;
}

std::unique_ptr<TendonModel> tendon_model_from(const Settings& s) {
  TendonParameters p = tendon_parameters_from(s);
  const std::string input = s.get_string("input", "current");
  if (input == "voltage")
    p = voltage_input_parameters(p);
  else if (input != "current")
    s.fail("input", "must be current or voltage, got '" + input + "'");
  const std::string model = s.get_string("model", "full");
  if (model == "full") return std::make_unique<FullTendonModel>(p);
  if (model == "reduced") return std::make_unique<ReducedTendonModel>(p);
  s.fail("model", "unknown tendon model '" + model + "' (known: full, reduced)");
}

TendonState tendon_initial_state_from(const Settings& s) {
  const Settings init = s.child("initial_state");
  const std::vector<std::string> known = {"theta", "phi", "psi", "theta_dot", "phi_dot", "psi_dot"};
  for (const auto& key : init.keys())
    if (std::find(known.begin(), known.end(), key) == known.end())
      init.fail(key,
                "is not a tendon arm state field (theta, phi, psi, theta_dot, phi_dot, "
                "psi_dot)");
  TendonState x;
  x.theta = init.get_double("theta", 0.0);
  x.phi = init.get_double("phi", 0.0);
  x.psi = init.get_double("psi", 0.0);
  x.theta_dot = init.get_double("theta_dot", 0.0);
  x.phi_dot = init.get_double("phi_dot", 0.0);
  x.psi_dot = init.get_double("psi_dot", 0.0);
  return x;
}

CvodeSettings tendon_cvode_from(const Settings& s) {
  return cvode_settings_from(s, default_tendon_cvode_settings());
}

TendonDomainPolicy tendon_policy_from(const Settings& s) {
  const std::string v = s.get_string("on_domain_violation", "stop");
  if (v == "stop") return TendonDomainPolicy::kStop;
  if (v == "continue") return TendonDomainPolicy::kContinue;
  s.fail("on_domain_violation", "must be stop or continue, got '" + v + "'");
}

}  // namespace cosim

#pragma once
// Scenario settings -> tendon model objects (shared by the DDS service and --simulate).
#include <memory>
#include <string>

#include "cosim/core/settings.hpp"
#include "cvode_integrator.hpp"
#include "tendon_domain.hpp"
#include "tendon_model.hpp"
#include "tendon_types.hpp"

namespace cosim {

// Appendix G parameters with every `parameters.NAME` override applied (unknown names refused).
TendonParameters tendon_parameters_from(const Settings& s);
// `model: full | reduced`, `input: current | voltage` (appendix F).
std::unique_ptr<TendonModel> tendon_model_from(const Settings& s);
TendonState tendon_initial_state_from(const Settings& s);
CvodeSettings tendon_cvode_from(const Settings& s);
TendonDomainPolicy tendon_policy_from(const Settings& s);

}  // namespace cosim

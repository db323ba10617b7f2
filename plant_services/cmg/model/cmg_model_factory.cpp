#include "cmg_model_factory.hpp"

#include <stdexcept>

#include "cmg_gimbal_inertia_model.hpp"
#include "cmg_nonlinear_model.hpp"
#include "cmg_simplified_model.hpp"

namespace cosim {

std::unique_ptr<CmgPlantModel> make_cmg_model(const std::string& name, const CmgParameters& p) {
  if (name == "simplified") return std::make_unique<CmgSimplifiedModel>(p);
  if (name == "nonlinear") return std::make_unique<CmgNonlinearModel>(p);
  if (name == "gimbal_inertia") return std::make_unique<CmgGimbalInertiaModel>(p);
  std::string known;
  for (std::string_view n : kCmgModelNames) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  throw std::invalid_argument("unknown CMG model \"" + name +
                              "\" (known: " + known + ")");
}

}  // namespace cosim

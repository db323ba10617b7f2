#pragma once
// Builds a CMG plant model by name, for configuration files and the stepper.
//   "simplified"      eq. (23) (small gimbal angles, gimbal inertias lumped in I),
//   CmgSimplifiedModel "nonlinear"       eqs. (110)-(112) with eq. (20), CmgNonlinearModel
//   "gimbal_inertia"  eqs. (10)-(12) (small-angle form eqs. 16-18) with eq. (20),
//                     CmgGimbalInertiaModel

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "cmg_parameters.hpp"
#include "cmg_plant_model.hpp"

namespace cosim {

inline constexpr std::array<std::string_view, 3> kCmgModelNames = {"simplified", "nonlinear",
                                                                   "gimbal_inertia"};

// Throws std::invalid_argument naming the known models if name is not one of kCmgModelNames.
std::unique_ptr<CmgPlantModel> make_cmg_model(const std::string& name, const CmgParameters& p = {});

}  // namespace cosim

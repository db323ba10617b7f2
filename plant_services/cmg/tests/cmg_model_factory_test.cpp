// Unit tests of make_cmg_model and of CmgPlantStepper over every model: names, errors,
// determinism, and that the simplified model by name is the default stepper bit for bit.
#include "cmg_model_factory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "cmg_plant_stepper.hpp"
#include "cmg_simplified_model.hpp"

namespace cosim {
namespace {

TEST(CmgModelFactory, BuildsEveryKnownModelByName) {
  for (std::string_view n : kCmgModelNames) {
    const auto m = make_cmg_model(std::string(n));
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->name(), n);
  }
}

TEST(CmgModelFactory, UnknownNameThrowsListingKnownNames) {
  try {
    make_cmg_model("linear");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"linear\""), std::string::npos) << what;
    EXPECT_NE(what.find("simplified, nonlinear, gimbal_inertia"), std::string::npos) << what;
  }
  EXPECT_THROW(CmgPlantStepper("Simplified"), std::invalid_argument);
  EXPECT_THROW(CmgPlantStepper(std::unique_ptr<CmgPlantModel>{}), std::invalid_argument);
}

TEST(CmgModelFactory, ParametersArePassedToTheModel) {
  CmgParameters p;
  p.h = 500.0;
  EXPECT_EQ(make_cmg_model("gimbal_inertia", p)->parameters().h, 500.0);
  EXPECT_EQ(CmgPlantStepper("nonlinear", p).model().parameters().h, 500.0);
  EXPECT_EQ(CmgPlantStepper(p).model().name(), "simplified");
}

CmgState run(CmgPlantStepper& s) {
  CmgState x;
  x.theta_x = 7.5e-4;
  x.theta1 = 0.02;
  x.theta3 = 0.3;
  for (int k = 0; k < 300; ++k) {
    const CmgCommand u{0.087 * std::sin(0.05 * k), -0.087 * std::cos(0.03 * k),
                       0.17 * std::sin(0.02 * k)};
    x = s.step(x, u, CmgDisturbance{25.0, 0.0, 1.0}, k * 1e-3, 1e-3);
  }
  return x;
}

// Same model, same inputs: bit-identical states, for each model (CVODE restarts every step).
// The three models give different trajectories at these gimbal angles.
TEST(CmgModelFactory, StepperIsDeterministicForEveryModel) {
  CmgState last[3];
  int i = 0;
  for (std::string_view n : kCmgModelNames) {
    CmgPlantStepper a{std::string(n)};
    CmgPlantStepper b(make_cmg_model(std::string(n)));
    const CmgState xa = run(a);
    EXPECT_EQ(xa, run(b)) << n;
    EXPECT_EQ(xa, run(a)) << n;  // re-use of the same stepper
    last[i++] = xa;
  }
  EXPECT_NE(last[0].theta_x, last[1].theta_x);
  EXPECT_NE(last[1].theta_x, last[2].theta_x);
}

// The existing constructor and the name "simplified" integrate the same eq. (23), bit for bit.
TEST(CmgModelFactory, SimplifiedByNameIsBitIdenticalToDefaultStepper) {
  CmgPlantStepper by_default;
  CmgPlantStepper by_name("simplified");
  CmgPlantStepper by_pointer(std::make_unique<CmgSimplifiedModel>());
  const CmgState x = run(by_default);
  EXPECT_EQ(x, run(by_name));
  EXPECT_EQ(x, run(by_pointer));
}

}  // namespace
}  // namespace cosim

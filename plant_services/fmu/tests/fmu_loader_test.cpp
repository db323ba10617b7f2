// The FMU loader (no DDS) on the project's CMG plant FMU: its modelDescription, and doStep
// against the model code called directly (CmgActuatorLimits + CmgPlantStepper, what cmg_plant
// does per segment): the same bits. Then the one-line errors of broken FMUs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cmg_actuator_limits.hpp"
#include "cmg_plant_stepper.hpp"
#include "cosim/core/record_fields.hpp"
#include "fmu_instance.hpp"
#include "fmu_test_support.hpp"
#include "model_description.hpp"

namespace fs = std::filesystem;
using cosim::fmu::FmuInstance;

namespace {

using cosim::fmu_testing::error_of;
using cosim::fmu_testing::project_fmu;

std::string scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fmu_loader_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

TEST(FmuLoader, ReadsTheProjectFmusModelDescription) {
  const auto md = cosim::fmu::read_model_description(project_fmu());
  EXPECT_EQ(md.model_identifier, "cmg_plant");
  EXPECT_FALSE(md.guid.empty());
  for (const auto& f : cosim::RecordFields<cosim::CmgState>::names()) {
    ASSERT_NE(md.find(f), nullptr) << f;
    EXPECT_EQ(md.find(f)->causality, "output");
    EXPECT_TRUE(md.find(f)->real);
  }
  for (const auto& f : cosim::RecordFields<cosim::CmgCommand>::names())
    EXPECT_EQ(md.real(f, "x").causality, "input") << f;
  EXPECT_EQ(md.real("initial_state.theta_x", "x").causality, "parameter");
}

// Three held-command segments of different lengths, one of them saturating u3 (|u3| > beta):
// the FMU's state after each doStep is the stepper's, bit for bit.
TEST(FmuLoader, DoStepAdvancesExactlyLikeTheStepper) {
  FmuInstance fmu(project_fmu(), "plant");
  fmu.set_real(fmu.value_references({"initial_state.theta_x"}), {7.5e-4});
  fmu.setup_experiment(0.0);
  fmu.enter_initialization_mode();
  fmu.exit_initialization_mode();
  const auto state_vrs = fmu.value_references(cosim::RecordFields<cosim::CmgState>::names());
  const auto u_vrs = fmu.value_references({"u1", "u2", "u3"});

  cosim::CmgPlantStepper stepper("simplified");
  const cosim::CmgActuatorLimits limits;
  cosim::CmgState x;
  x.theta_x = 7.5e-4;
  EXPECT_EQ(cosim::RecordFields<cosim::CmgState>::from_values(fmu.get_real(state_vrs)), x);
  const struct {
    cosim::CmgCommand u;
    double t, h;
  } segments[] = {{{0.01, -0.02, 0.05}, 0.0, 0.005},
                  {{-0.03, 0.02, 0.5}, 0.005, 0.0025},
                  {{0.0, 0.0, -0.1}, 0.0075, 0.0025}};
  for (const auto& s : segments) {
    fmu.set_real(u_vrs, cosim::RecordFields<cosim::CmgCommand>::values(s.u));
    fmu.do_step(s.t, s.h);
    x = stepper.step(x, limits.apply(x, s.u, s.h).applied, cosim::CmgDisturbance{}, s.t, s.h);
    const auto fmu_x = cosim::RecordFields<cosim::CmgState>::from_values(fmu.get_real(state_vrs));
    EXPECT_EQ(fmu_x, x) << "after the segment at t = " << s.t;
  }
  EXPECT_EQ(fmu.get_real(fmu.value_references({"saturation.u3"})), std::vector<double>{0.0});
}

TEST(FmuLoader, MissingVariableIsNamed) {
  FmuInstance fmu(project_fmu(), "plant");
  const std::string e = error_of([&] { fmu.value_references({"theta_w"}); });
  EXPECT_NE(e.find("has no variable 'theta_w'"), std::string::npos) << e;
  EXPECT_NE(e.find("cmg_plant.fmu"), std::string::npos) << e;
}

TEST(FmuLoader, FailedDoStepGivesTheStatusAndTheFmusMessage) {
  FmuInstance fmu(project_fmu(), "plant");
  fmu.setup_experiment(0.0);
  fmu.enter_initialization_mode();
  fmu.exit_initialization_mode();
  const std::string e = error_of([&] { fmu.do_step(0.0, -1.0); });
  EXPECT_NE(e.find("fmi2DoStep(t = 0 s, h = -1 s) returned fmi2Error: fmi2DoStep: "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("step h must be >= 0, got -1"), std::string::npos) << e;
}

TEST(FmuLoader, MissingFileIsNamed) {
  const std::string e = error_of([] { cosim::fmu::read_model_description("/nonexistent/x.fmu"); });
  EXPECT_EQ(e, "fmu file /nonexistent/x.fmu does not exist");
}

TEST(FmuLoader, NotAZipIsNamed) {
  const std::string path = scratch("not_zip") + "/plain.fmu";
  std::ofstream(path) << "not a zip archive\n";
  const std::string e = error_of([&] { cosim::fmu::read_model_description(path); });
  EXPECT_EQ(e.rfind("fmu file " + path + " is not a zip archive (", 0), 0u) << e;
}

TEST(FmuLoader, ModelExchangeOnlyFmuIsRefused) {
  const std::string xml =
      "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"{1}\">"
      "<ModelExchange modelIdentifier=\"m\"/><ModelVariables/></fmiModelDescription>";
  const std::string e = error_of([&] { cosim::fmu::parse_model_description(xml, "m.fmu"); });
  EXPECT_EQ(e,
            "m.fmu has no CoSimulation element (a model-exchange FMU; only co-simulation FMUs "
            "can be participants)");
}

TEST(FmuLoader, ZipWithoutModelDescriptionIsNamed) {
  const std::string dir = scratch("no_md");
  std::ofstream(dir + "/readme.txt") << "x\n";
  ASSERT_EQ(std::system(("cd " + dir + " && zip -q empty.fmu readme.txt").c_str()), 0);
  const std::string e = error_of([&] { cosim::fmu::read_model_description(dir + "/empty.fmu"); });
  EXPECT_EQ(e, "fmu file " + dir + "/empty.fmu has no modelDescription.xml");
}

TEST(FmuLoader, UnpackedDirectoryIsRemovedWithTheInstance) {
  std::string dir;
  {
    cosim::fmu::UnpackedArchive a(project_fmu());
    dir = a.dir();
    EXPECT_TRUE(fs::exists(dir + "/binaries/linux64/cmg_plant.so"));
  }
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace

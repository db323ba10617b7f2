// split_step: where a plant cuts a step for command switches and for delayed sensors' sampling
// instants, and which command part holds over each piece; and the exactness it buys: a CMG step
// integrated in two pieces at a switch equals two held steps (bit for bit, each piece restarts
// CVODE).
#include "step_segments.hpp"

#include <gtest/gtest.h>

#include "cmg_plant_stepper.hpp"

namespace cosim {
namespace {

constexpr SimTimeNs kH = 5'000'000;

TEST(StepSegments, NoCutIsOneZeroOrderHoldStep) {
  const auto s = split_step(kH, {}, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].begin_ns, 0);
  EXPECT_EQ(s[0].end_ns, kH);
  EXPECT_EQ(s[0].input, 0u);
  EXPECT_EQ(s[0].sample, -1);
}

TEST(StepSegments, SwitchesAndSamplingInstantsCutTheStepInOrder) {
  // A switch at 2.5 ms (part 1), one at 4 ms (part 2); sensors lagging 1 ms and 2.5 ms want the
  // states at 4 ms and 2.5 ms (h - lag).
  const auto s = split_step(kH, {2'500'000, 4'000'000}, {1'000'000, 2'500'000});
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].end_ns, 2'500'000);
  EXPECT_EQ(s[0].input, 0u);
  EXPECT_EQ(s[0].sample, 1);  // the 2.5 ms lag
  EXPECT_EQ(s[1].begin_ns, 2'500'000);
  EXPECT_EQ(s[1].end_ns, 4'000'000);
  EXPECT_EQ(s[1].input, 1u);
  EXPECT_EQ(s[1].sample, 0);  // the 1 ms lag
  EXPECT_EQ(s[2].input, 2u);
  EXPECT_EQ(s[2].end_ns, kH);
  EXPECT_EQ(s[2].sample, -1);
}

TEST(StepSegments, TwoPiecesAtASwitchAreTwoHeldIntegrations) {
  CmgPlantStepper a, b;
  CmgState x0;
  x0.theta_x = 7.5e-4;
  const CmgCommand u0{0.01, -0.02, 0.0}, u1{-0.05, 0.03, 0.1};
  CmgState piecewise = x0;
  const std::vector<CmgCommand> parts = {u0, u1};
  for (const auto& seg : split_step(kH, {1'500'000}, {}))
    piecewise = a.step(piecewise, parts[seg.input], {}, to_seconds(seg.begin_ns),
                       to_seconds(seg.end_ns - seg.begin_ns));
  const CmgState by_hand =
      b.step(b.step(x0, u0, {}, 0.0, 0.0015), u1, {}, 0.0015, to_seconds(kH - 1'500'000));
  EXPECT_EQ(piecewise, by_hand);
  CmgPlantStepper c;
  EXPECT_NE(piecewise, c.step(x0, u0, {}, 0.0, 0.005));  // the switch matters
}

}  // namespace
}  // namespace cosim

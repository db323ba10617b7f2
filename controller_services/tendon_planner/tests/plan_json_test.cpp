// The JSON contract of plan_to_json() (for `tendon_design plan`), on a hand-built result.

#include "plan_json.hpp"

#include <gtest/gtest.h>

namespace cosim {
namespace {

TEST(PlannerJson, CarriesTheContractFields) {
  PlanResult r;
  r.theta_f = 0.1, r.phi_f = 0.2, r.u_max = 4.4, r.dt = 0.005;
  r.steps = 2, r.t_min = 0.01;
  r.controls = {{0.0, 4.4, 0.0, 4.4}, {4.4, 0.0, 4.4, 0.0}};
  r.terminal_error = {1e-4, -2e-4, 3e-3, -4e-3};
  r.bang_bang.pair = TendonPair::k34;
  r.bang_bang.accelerating = 3, r.bang_bang.decelerating = 2, r.bang_bang.switch_cell = 1;
  r.bang_bang.switches = 1;
  const nlohmann::json j = plan_to_json(r);
  EXPECT_EQ(j.at("steps").get<int>(), 2);
  EXPECT_DOUBLE_EQ(j.at("t_min").get<double>(), 0.01);
  ASSERT_EQ(j.at("controls").size(), 2u);
  ASSERT_EQ(j.at("controls")[0].size(), 4u);
  EXPECT_DOUBLE_EQ(j.at("controls")[1][0].get<double>(), 4.4);
  EXPECT_DOUBLE_EQ(j.at("terminal_error").at("phi").get<double>(), -2e-4);
  EXPECT_DOUBLE_EQ(j.at("terminal_error").at("phi_dot").get<double>(), -4e-3);
  EXPECT_EQ(j.at("bang_bang").at("pair").get<std::string>(), "34");
  EXPECT_EQ(j.at("bang_bang").at("switch_cell").get<int>(), 1);
  EXPECT_EQ(j.at("bang_bang").at("accelerating").get<int>(), 4);  // tendon numbers 1..4
  // Round-trips through text.
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

}  // namespace
}  // namespace cosim

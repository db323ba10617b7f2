// cosim sweep's plan, without processes: grids crossed with seeds, stable run names, the
// --until predicate, bisection on numbers and exact durations, results.csv columns.
#include "cosim/orchestrator/sweep_plan.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace cosim {
namespace {

TEST(SweepPlan, GridsAreCrossedWithTheSeedsVaryingFastest) {
  const auto pts = expand_grid({parse_grid("actuator.delay=10ms,12.5ms"), parse_grid("seed_x=a")},
                               parse_seed_list("1,5"));
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_EQ(pts[0].name, "actuator.delay=10ms__seed_x=a__seed=1");
  EXPECT_EQ(pts[1].seed, 5u);
  EXPECT_EQ(pts[2].values[0].second, "12.5ms");
  EXPECT_EQ(pts[3].overrides(),
            (std::vector<std::string>{"actuator.delay=12.5ms", "seed_x=a", "seed=5"}));
  EXPECT_EQ(point_name({{"sensor.jitter", "{distribution: uniform}"}}, 2),
            "sensor.jitter=_distribution__uniform___seed=2");
}

TEST(SweepPlan, BadGridsSeedsAndPredicatesAreOneLineErrors) {
  EXPECT_THROW(parse_grid("actuator.delay"), std::invalid_argument);
  EXPECT_THROW(parse_grid("actuator.delay=1ms,,2ms"), std::invalid_argument);
  EXPECT_THROW(parse_grid("actuator.delay="), std::invalid_argument);
  EXPECT_THROW(parse_seed_list("1,x"), std::invalid_argument);
  EXPECT_THROW(parse_seed_list("-1"), std::invalid_argument);
  EXPECT_THROW(parse_predicate("metrics.a >"), std::invalid_argument);
  EXPECT_THROW(parse_predicate("metrics.a == 1"), std::invalid_argument);
  EXPECT_THROW(parse_predicate("metrics.a > one"), std::invalid_argument);
  EXPECT_THROW(parse_bisect("k=5ms:1ms"), std::invalid_argument);
  EXPECT_THROW(parse_bisect("k=1ms:0.5"), std::invalid_argument);
  EXPECT_THROW(parse_tolerance("0.1", parse_bisect("k=1ms:5ms")), std::invalid_argument);
}

TEST(SweepPlan, PredicatesReadNumbersAndBooleansOfARow) {
  const Predicate p = parse_predicate("metrics.envelope_ratio >= 1");
  const nlohmann::json row = {{"metrics.envelope_ratio", 1.0}, {"metrics.diverged", true}};
  ASSERT_TRUE(Predicate::lookup(row, p.metric));
  EXPECT_TRUE(p.holds(*Predicate::lookup(row, p.metric)));
  EXPECT_EQ(*Predicate::lookup(row, "metrics.diverged"), 1.0);
  EXPECT_FALSE(Predicate::lookup(row, "metrics.absent"));
  EXPECT_FALSE(parse_predicate("wall_s < 0.5").holds(0.5));
}

TEST(SweepPlan, BisectionOnDurationsStaysInIntegerNanoseconds) {
  const BisectRange r = parse_bisect("actuator.delay=20ms:50ms");
  const BisectValue tol = parse_tolerance("0.5ms", r);
  BisectValue lo = r.lo, hi = r.hi;
  int steps = 0;
  while (!within(lo, hi, tol)) {
    const BisectValue m = midpoint(lo, hi);
    (m.ns >= 34'900'000 ? hi : lo) = m;  // a boundary at 34.9 ms
    ++steps;
  }
  EXPECT_EQ(steps, 6);  // 30 ms / 2^6 = 0.47 ms <= 0.5 ms
  EXPECT_LE(lo.ns, 34'900'000);
  EXPECT_GE(hi.ns, 34'900'000);
  EXPECT_EQ(midpoint(r.lo, r.hi).text(), "0.035s");
  const BisectRange n = parse_bisect("controller.rho=0.1:0.3");
  EXPECT_DOUBLE_EQ(midpoint(n.lo, n.hi).number, 0.2);
  EXPECT_EQ(midpoint(n.lo, n.hi).text(), "0.2");
  // The text a run gets reads back as the value bisect.json reports.
  BisectValue third = n.lo;
  third.number = 1.0 / 3.0;
  EXPECT_EQ(std::strtod(third.text().c_str(), nullptr), third.number);
  // A bare number is a number, not nanoseconds: integer settings bisect (delay_steps=0:40).
  const BisectRange counts = parse_bisect("sensor.delay_steps=0:40");
  EXPECT_FALSE(counts.lo.duration);
  EXPECT_EQ(midpoint(counts.lo, counts.hi).text(), "20");
}

TEST(SweepPlan, ResultsCsvHasTheContractColumnsAndAFailedRunIsARow) {
  const auto pts = expand_grid({parse_grid("sensor.delay=1ms,2ms")}, {1});
  const nlohmann::json m = {{"status", "completed"},
                            {"metrics", {{"settle_time_s", 1.25}, {"diverged", false}}},
                            {"steps_per_s", 2000.0},
                            {"wall_s", 0.5}};
  const std::string csv =
      results_csv({"sensor.delay"},
                  {result_row(pts[0], m, ""), result_row(pts[1], std::nullopt, "exit 2: bad")});
  EXPECT_EQ(csv,
            "run,status,sensor.delay,seed,metrics.diverged,metrics.settle_time_s,steps_per_s,wall_"
            "s,failure\n"
            "sensor.delay=1ms__seed=1,completed,1ms,1,0,1.25,2000,0.5,\n"
            "sensor.delay=2ms__seed=1,failed,2ms,1,,,,,exit 2: bad\n");
}

TEST(SweepPlan, AGridOverTheSeedDuplicatesAndCollidingNamesAreRefused) {
  // The seed is set after the grid's values: a grid over it was silently seed 1 for every point.
  EXPECT_THROW(parse_grid("seed=1,2"), std::invalid_argument);
  EXPECT_THROW(parse_grid("sensor.delay=10ms,10ms"), std::invalid_argument);
  EXPECT_THROW(parse_seed_list("1,1"), std::invalid_argument);
  // 'a b.csv' and 'a_b.csv' both name the run directory ..._a_b.csv: one run overwrote the other.
  try {
    expand_grid({parse_grid("sensor.delay=replay a b.csv,replay a_b.csv")}, {1});
    ADD_FAILURE() << "a collision was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("share the run directory"), std::string::npos) << e.what();
  }
}

TEST(SweepPlan, SeedsAtOrAbove2To63AreWrittenAsTheyAre) {
  const auto pts = expand_grid({parse_grid("sensor.delay=1ms")}, {18446744073709551615ull});
  const std::string csv = results_csv({"sensor.delay"}, {result_row(pts[0], std::nullopt, "x")});
  EXPECT_NE(csv.find(",18446744073709551615,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace cosim

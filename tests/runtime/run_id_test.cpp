#include "cosim/core/run_id.hpp"

#include <gtest/gtest.h>

#include <string_view>

#include "wire_fields.hpp"

// The limit is the IDL bound of the run id on the wire: read it from the transport's field list
// (which the backends static_assert against the generated types), not from a second literal.
constexpr std::size_t wire_run_id_bound() {
  std::size_t bound = 0;
#define COSIM_RUN_ID_BOUND(field, kind, b) \
  if (std::string_view(#field) == "run_id") bound = b;
  COSIM_WIRE_RUN_CONFIG_FIELDS(COSIM_RUN_ID_BOUND)
#undef COSIM_RUN_ID_BOUND
  return bound;
}
static_assert(wire_run_id_bound() == cosim::kRunIdBound);

TEST(RunId, AcceptsLettersDigitsUnderscoreDashDotUpToTheIdlBound) {
  EXPECT_EQ(cosim::run_id_problem("cmg_step_4242_0a1b2c3d"), std::nullopt);
  EXPECT_EQ(cosim::run_id_problem("my-run.2"), std::nullopt);
  EXPECT_EQ(cosim::run_id_problem(std::string(cosim::kRunIdBound, 'a')), std::nullopt);
}

TEST(RunId, RefusesPartitionPatternsAndOtherCharactersNamingTheCharacter) {
  for (const std::string id : {"*", "cmg_swap_*", "run?", "a[bc]", "a\\b", "a b", "a/b", "a,b"}) {
    const auto problem = cosim::run_id_problem(id);
    ASSERT_TRUE(problem.has_value()) << id;
    EXPECT_NE(problem->find("run id '" + id + "' has the character"), std::string::npos)
        << *problem;
  }
}

TEST(RunId, RefusesEmptyTooLongAndALeadingDash) {
  EXPECT_EQ(cosim::run_id_problem(""), "run id is empty");
  const auto long_id = cosim::run_id_problem(std::string(cosim::kRunIdBound + 1, 'a'));
  ASSERT_TRUE(long_id.has_value());
  EXPECT_NE(long_id->find("has 65 characters (at most 64)"), std::string::npos) << *long_id;
  EXPECT_TRUE(cosim::run_id_problem("-x").has_value());
}

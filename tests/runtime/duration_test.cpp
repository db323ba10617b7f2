#include "cosim/core/duration.hpp"

#include <gtest/gtest.h>

using cosim::format_seconds;
using cosim::parse_duration;

TEST(Duration, ParsesUnitsExactly) {
  EXPECT_EQ(parse_duration("5ms"), 5'000'000);
  EXPECT_EQ(parse_duration("0.005s"), 5'000'000);
  EXPECT_EQ(parse_duration("30s"), 30'000'000'000);
  EXPECT_EQ(parse_duration("1.5s"), 1'500'000'000);
  EXPECT_EQ(parse_duration("250us"), 250'000);
  EXPECT_EQ(parse_duration("100ns"), 100);
  EXPECT_EQ(parse_duration("100"), 100);
  EXPECT_EQ(parse_duration("2min"), 120'000'000'000);
}

TEST(Duration, RejectsNegativeUnknownAndSubNanosecond) {
  EXPECT_THROW(parse_duration("-5ms"), std::invalid_argument);
  EXPECT_THROW(parse_duration("5 parsecs"), std::invalid_argument);
  EXPECT_THROW(parse_duration("1.0000000001s"), std::invalid_argument);
  EXPECT_THROW(parse_duration(""), std::invalid_argument);
  try {
    parse_duration("-5ms");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("negative"), std::string::npos);
  }
}

TEST(Duration, AnExponentIsNamedAsSuchNotAsAUnit) {
  for (const char* text : {"1e-3s", "1e400s", "2.5E2s", "1e+3ms"}) {
    try {
      parse_duration(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("no exponents"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_duration("5es"), std::invalid_argument) << "an unknown unit still";
}

TEST(Duration, FormatsExactDecimalSeconds) {
  EXPECT_EQ(format_seconds(0), "0");
  EXPECT_EQ(format_seconds(5'000'000), "0.005");
  EXPECT_EQ(format_seconds(12'000'000'000), "12");
  EXPECT_EQ(format_seconds(1'000'000'001), "1.000000001");
}

TEST(Duration, WhatAUserWritesNeedsItsUnitUnlessItIsZero) {
  // `step: 5` would be 5 ns where 5 ms was meant: refused, naming the units.
  EXPECT_EQ(cosim::parse_user_duration("5ms"), 5'000'000);
  EXPECT_EQ(cosim::parse_user_duration("0"), 0);
  try {
    cosim::parse_user_duration("5");
    ADD_FAILURE() << "a bare 5 was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs its unit"), std::string::npos) << e.what();
  }
}

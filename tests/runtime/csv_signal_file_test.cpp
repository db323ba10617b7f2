#include "cosim/core/csv_signal_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

TEST(CsvSignalFile, WritesRoundTripPrecisionAndExactTime) {
  const auto path =
      std::filesystem::temp_directory_path() / ("csv_test_" + std::to_string(::getpid()) + ".csv");
  {
    cosim::CsvSignalFile f(path.string(), {"a", "b"});
    f.write_row(0, 0, {0.1, -2.5e-300});
    f.write_row(1, 5'000'000, {1.0 / 3.0, 7});
    f.flush();
  }
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(),
            "step,t,a,b\n0,0,0.10000000000000001,-2.5e-300\n"
            "1,0.005,0.33333333333333331,7\n");
  const auto t = cosim::read_csv_table(path.string());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][2], 1.0 / 3.0);  // %.17g round-trips exactly
  EXPECT_EQ(t.column("b"), 3);
  std::filesystem::remove(path);
}

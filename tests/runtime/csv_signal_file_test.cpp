#include "cosim/core/csv_signal_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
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

TEST(CsvSignalFile, AWriteCutShortByAFullDiskLeavesOnlyWholeRowsAndSaysSo) {
  // RLIMIT_FSIZE makes the kernel stop a write part-way at the limit, then refuse the rest
  // (EFBIG), as a disk that fills in the middle of a row does. In a child process, so the
  // limit touches nothing else.
  const auto path =
      std::filesystem::temp_directory_path() / ("csv_torn_" + std::to_string(::getpid()) + ".csv");
  constexpr rlim_t kLimit = 70;  // the header and 3 rows are 60 bytes; row 4 is cut at byte 70
  const pid_t child = fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // get EFBIG, not the signal
    rlimit lim{};
    getrlimit(RLIMIT_FSIZE, &lim);
    lim.rlim_cur = kLimit;
    setrlimit(RLIMIT_FSIZE, &lim);
    cosim::CsvSignalFile f(path.string(), {"a", "b"});
    for (int k = 0; k < 10; ++k) f.write_row(k, k * 5'000'000, {0.25, -1.5});
    try {
      f.flush();
      _exit(1);  // the limit was not hit
    } catch (const cosim::CsvWriteError& e) {
      const std::string what = e.what();
      const bool named =
          what.find("cannot write " + path.string() + ": ") == 0 &&
          what.find("(the file keeps its first 3 rows, each whole)") != std::string::npos;
      try {
        f.flush();  // a file with a hole is not appended to
        _exit(3);
      } catch (const cosim::CsvWriteError&) {
      }
      _exit(named ? 0 : 2);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error, 2: message, 3: appended after the error";
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "step,t,a,b\n0,0,0.25,-1.5\n1,0.005,0.25,-1.5\n2,0.01,0.25,-1.5\n");
  std::filesystem::remove(path);
}

// The Python re-implementation (../python/cmg_time_optimal.py) against the C++ law, bit for
// bit: random states (with zeros, and outer-gimbal rates large enough that the coupling exceeds
// the control authority, D <= 0), both denominators, run through the interpreter the `cosim`
// module is built for. Values travel as hexadecimal floats, so nothing is rounded on the way.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cmg_time_optimal_law.hpp"
#include "cosim/core/record_fields.hpp"

namespace cosim {
namespace {

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

std::vector<CmgState> sample_states() {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<CmgState> out;
  for (int i = 0; i < 3000; ++i) {
    CmgState x;
    x.theta_x = (i % 7 == 0) ? 0.0 : 1e-3 * unit(rng);
    x.theta_x_dot = (i % 5 == 0) ? 0.0 : 1e-3 * unit(rng);
    x.theta_y = (i % 11 == 0) ? 0.0 : 1e-3 * unit(rng);
    x.theta_y_dot = 1e-3 * unit(rng);
    x.theta_z = 1e-3 * unit(rng);
    x.theta_z_dot = 1e-3 * unit(rng);
    x.theta1 = 0.5 * unit(rng);
    x.theta2 = 0.5 * unit(rng);
    x.theta3 = std::numbers::pi * unit(rng);
    x.theta3_dot = (i % 3 == 0) ? 60.0 * unit(rng) : 0.5 * unit(rng);
    out.push_back(x);
  }
  return out;
}

TEST(CmgTimeOptimalPython, CommandsAreBitIdenticalToTheCppLaw) {
  const std::string in_path = ::testing::TempDir() + "cmg_time_optimal_python_in.txt";
  const std::vector<CmgState> states = sample_states();
  {
    std::ofstream in(in_path);
    for (const auto& x : states) {
      for (const double v : RecordFields<CmgState>::values(x)) in << hex(v) << ' ';
      in << '\n';
    }
  }
  // Each state with both denominators: "u1 u2 u3 u1' u2' u3'" per line, as float.hex().
  const std::string script =
      "import sys, types\n"
      "sys.path.insert(0, '" COSIM_PYTHON_LAW_DIR
      "')\n"
      "import cmg_time_optimal as law\n"
      "names = "
      "('theta_x','theta_x_dot','theta_y','theta_y_dot','theta_z','theta_z_dot',"
      "'theta1','theta2','theta3','theta3_dot')\n"
      "for line in open(sys.argv[1]):\n"
      "    x = types.SimpleNamespace(**dict(zip(names, map(float.fromhex, line.split()))))\n"
      "    u = law.command(x) + law.command(x, law.ALPHA, True)\n"
      "    print(' '.join(v.hex() for v in u))\n";
  const std::string script_path = ::testing::TempDir() + "cmg_time_optimal_python.py";
  std::ofstream(script_path) << script;
  const std::string cmd = COSIM_PYTHON_EXECUTABLE " " + script_path + " " + in_path;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  ASSERT_EQ(pclose(p), 0) << cmd << "\n" << out;

  CmgTimeOptimalLawParameters printed;
  printed.denominator = SwitchingDenominator::kAsPrinted;
  const CmgTimeOptimalLaw derived_law, printed_law(printed);
  std::istringstream lines(out);
  std::string line;
  std::size_t n = 0, nonzero = 0;
  for (const auto& x : states) {
    ASSERT_TRUE(std::getline(lines, line)) << "python printed " << n << " lines";
    std::istringstream fields(line);
    const CmgCommand a = derived_law.compute(x), b = printed_law.compute(x);
    for (const double expected : {a.u1, a.u2, a.u3, b.u1, b.u2, b.u3}) {
      std::string f;
      fields >> f;
      const double got = std::strtod(f.c_str(), nullptr);
      // Bits, not values: 0.0 and -0.0 must agree too.
      EXPECT_EQ(hex(got), hex(expected)) << "state " << n << ": " << line;
      nonzero += expected != 0.0;
    }
    ++n;
  }
  EXPECT_EQ(n, states.size());
  EXPECT_GT(nonzero, states.size());  // the points exercise the law, not only its zeros
}

}  // namespace
}  // namespace cosim

// The README's Python snippets run as printed (issue 16): every ```python block of README.md,
// in a directory holding the demo's run (runs/cmg_step, as ./scripts/demo.sh writes it), with
// Debian's python3 and the python3-pandas / python3-matplotlib that scripts/setup.sh installs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace cosim::testing;

namespace {

std::vector<std::string> python_blocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  std::string block;
  bool in = false;
  for (const auto& line : lines_of(markdown)) {
    if (!in && line == "```python") {
      in = true;
      block.clear();
    } else if (in && line == "```") {
      in = false;
      blocks.push_back(block);
    } else if (in) {
      block += line + "\n";
    }
  }
  return blocks;
}

}  // namespace

TEST(Readme, PythonSnippetsRunAsPrinted) {
  const auto blocks = python_blocks(read_file(source_dir() + "/README.md"));
  ASSERT_GE(blocks.size(), 2u) << "the pandas form and the csv-module form";
  const std::string cwd = scratch_dir("readme_python");
  fs::create_directories(cwd + "/runs");
  const auto run =
      run_cosim({"run", scenario("cmg_step"), "--quiet", "--out", cwd + "/runs/cmg_step"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const std::string file = cwd + "/snippet" + std::to_string(i) + ".py";
    std::ofstream(file) << blocks[i];
    const auto r = run_command("sh -c 'cd " + cwd + " && /usr/bin/python3 " + file + "'", 120);
    EXPECT_EQ(r.exit_code, 0) << blocks[i] << "\n" << r.output;
    // Each prints the run's status first; both find the same peak |theta_x| as the manifest.
    EXPECT_EQ(r.output.rfind("completed ", 0), 0u) << r.output;
    const auto m = read_manifest(cwd + "/runs/cmg_step");
    char peak[64];
    std::snprintf(peak, sizeof(peak), "%.6g", m["metrics"]["max_abs_theta_x"].get<double>());
    EXPECT_NE(r.output.find(std::string(peak).substr(0, 5)), std::string::npos)
        << r.output << " vs " << peak;
  }
  // The pandas form saves its figure.
  const std::string png = read_file(cwd + "/runs/cmg_step/theta.png");
  EXPECT_EQ(png.compare(0, 4, "\x89PNG"), 0);
}

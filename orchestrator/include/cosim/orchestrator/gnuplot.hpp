#pragma once
// gnuplot, the one way every command and study draws a PNG: write the script next to the
// picture, run gnuplot on it, and fail loudly with gnuplot's own words.
#include <string>

namespace cosim {

// Writes `script` (which must `set output` itself) to `script_file` and runs gnuplot on it.
// Throws std::runtime_error naming the script and quoting gnuplot's output when it fails.
void run_gnuplot(const std::string& script_file, const std::string& script);

// `text` as a gnuplot single-quoted string ('' stands for a quote inside).
std::string gnuplot_string(const std::string& text);

}  // namespace cosim

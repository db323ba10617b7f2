#pragma once
// `cosim plot RUN_DIR [SIGNAL.FIELD ...] [--out FILE.png]`: a PNG of recorded fields against
// simulated time, one panel per field, with the run's events (swaps, failovers, saturation,
// phase switches, faults) as labelled vertical lines. Also the drawing `cosim run --plot` and
// `cosim replay` use (one gnuplot path, gnuplot.hpp).
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim {

struct PlotRequest {
  std::string run_dir;
  std::vector<std::string> fields;  // SIGNAL.FIELD or SIGNAL (every field); empty: the plant's
  std::string out;                  // empty: RUN_DIR/plot.png
};

// Bad input (no such run directory, unknown signal or field): the message names what exists.
class PlotInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One curve: a column of a recorded CSV (header `step,t,...`) against its `t` column.
struct PlotCurve {
  std::string csv;
  std::string field;
  std::string title;
  std::string style;  // gnuplot style after `with`, e.g. "lines lw 2"
};
struct PlotPanel {
  std::string ylabel;
  std::vector<PlotCurve> curves;
};
struct PlotMark {
  double t = 0;
  std::string label;
};

// The events of a manifest worth a vertical line (swap, failover, saturation, phase, wrapping,
// fault, paused, resumed, standby_lost, domain_violation), with short labels.
std::vector<PlotMark> event_marks(const nlohmann::json& manifest);

// Draws the panels stacked (two columns beyond three panels) into `png`, every panel over
// [0, t_end] s (t_end <= 0: each its own data's range); the gnuplot script is written next to
// it (FILE.gp). Throws std::runtime_error when gnuplot fails.
void draw_time_plot(const std::string& png, const std::string& title,
                    const std::vector<PlotPanel>& panels, const std::vector<PlotMark>& marks,
                    double t_end = 0);

// The panels for `fields` of the run in `run_dir` (default: every field of each plant's state).
// Throws PlotInputError naming the signals (or the signal's fields) that exist.
std::vector<PlotPanel> run_plot_panels(const std::string& run_dir,
                                       const std::vector<std::string>& fields);

// Plots the run as `cosim plot` does; returns the PNG's path. Throws PlotInputError, or
// std::runtime_error when gnuplot fails.
std::string write_run_plot(const PlotRequest& request);

// `cosim plot`: prints "plot: PATH"; 0 written, 2 bad input, 1 gnuplot failed.
int run_plot_command(const PlotRequest& request);

}  // namespace cosim

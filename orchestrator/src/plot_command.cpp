#include "cosim/orchestrator/plot_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cosim/core/duration.hpp"
#include "cosim/orchestrator/gnuplot.hpp"
#include "cosim/orchestrator/run_metrics.hpp"

namespace fs = std::filesystem;

namespace cosim {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// The header of a recorded CSV, or nothing when the file is not one (`step,t,...`).
std::vector<std::string> csv_header(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) return {};
  auto h = split_csv_line(line);
  if (h.size() < 3 || h[0] != "step" || h[1] != "t") return {};
  return h;
}

// The recorded signals of a run directory: SOURCE.PORT for every SOURCE.PORT.csv.
std::vector<std::string> recorded_signals_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".csv") continue;
    if (!csv_header(e.path()).empty()) out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string join(const std::vector<std::string>& v, std::size_t from = 0) {
  std::string s;
  for (std::size_t i = from; i < v.size(); ++i) s += (s.empty() ? "" : ", ") + v[i];
  return s;
}

nlohmann::json read_manifest(const fs::path& dir) {
  std::ifstream in(dir / "manifest.json");
  if (!in)
    throw PlotInputError(dir.string() +
                         " has no manifest.json: not a run directory, or its run is still going");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw PlotInputError((dir / "manifest.json").string() + ": " + e.what());
  }
}

void check_run_dir(const fs::path& dir) {
  if (!fs::exists(dir)) throw PlotInputError("no such run directory: " + dir.string());
  if (!fs::is_directory(dir)) throw PlotInputError(dir.string() + " is not a directory");
}

// "actuator limit |theta1_dot| <= 5 deg/s first active (...)" -> "|theta1_dot| <= 5 deg/s",
// "motor 1 current clamped ..." -> "motor 1", "phase 2 (LQR ...)" -> "phase 2".
std::string short_detail(const std::string& kind, const std::string& d) {
  if (kind == "phase") return d.substr(0, d.find(" ("));
  if (kind == "saturation") {
    const std::string lim = "actuator limit ";
    if (d.rfind(lim, 0) == 0) {
      const auto end = d.find(" first");
      return "saturation " +
             d.substr(lim.size(), end == std::string::npos ? end : end - lim.size());
    }
    if (d.rfind("motor ", 0) == 0) return "saturation motor " + d.substr(6, d.find(' ', 6) - 6);
  }
  return kind;
}

}  // namespace

std::vector<PlotMark> event_marks(const nlohmann::json& m) {
  static const std::set<std::string> kinds = {
      "swap",  "failover", "saturation", "phase",        "wrapping",
      "fault", "paused",   "resumed",    "standby_lost", "domain_violation"};
  std::vector<PlotMark> out;
  if (!m.contains("events") || !m["events"].is_array()) return out;
  const std::int64_t step_ns = m.value("step_ns", std::int64_t{0});
  for (const auto& e : m["events"]) {
    const std::string kind = e.value("kind", "");
    if (!kinds.count(kind) || !e.contains("step") || !e["step"].is_number()) continue;
    PlotMark mk;
    mk.t = e.contains("t") && e["t"].is_number()
               ? e["t"].get<double>()
               : to_seconds(step_start(e["step"].get<std::int64_t>(), step_ns));
    if (kind == "swap" || kind == "failover")
      mk.label = kind + " " + e.value("from", "?") + "->" + e.value("to", "?");
    else
      mk.label = short_detail(kind, e.value("detail", ""));
    out.push_back(mk);
  }
  return out;
}

void draw_time_plot(const std::string& png, const std::string& title,
                    const std::vector<PlotPanel>& panels, const std::vector<PlotMark>& marks,
                    double t_end) {
  const std::size_t n = panels.size();
  const std::size_t cols = n > 3 ? 2 : 1;
  const std::size_t rows = (n + cols - 1) / cols;
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << (cols == 1 ? 1000 : 1400) << ","
     << std::min<std::size_t>(2400, 120 + 260 * rows) << " noenhanced\n"
     << "set output " << gnuplot_string(png) << "\n"
     << "set datafile separator ','\n"
     << "set multiplot layout " << rows << "," << cols << " title " << gnuplot_string(title)
     << "\nset grid\nset xlabel 't (s)'\n";
  if (t_end > 0) gp << "set xrange [0:" << t_end << "]\n";
  for (std::size_t p = 0; p < n; ++p) {
    gp << "unset arrow\nunset label\n";
    for (std::size_t i = 0; i < marks.size(); ++i) {
      gp << "set arrow from " << marks[i].t << ", graph 0 to " << marks[i].t
         << ", graph 1 nohead lc rgb '#888888' dt 2\n";
      // Labels in the first panel only, staggered so that events of one step stay readable.
      if (p == 0)
        gp << "set label " << gnuplot_string(marks[i].label) << " at " << marks[i].t << ", graph "
           << (0.97 - 0.08 * static_cast<double>(i % 6))
           << " left offset 0.5,0 font ',8' tc rgb '#555555'\n";
    }
    gp << "set title " << gnuplot_string(panels[p].ylabel) << " font ',10'\n"
       << (panels[p].curves.size() > 1 ? "set key top right\n" : "unset key\n") << "plot ";
    for (std::size_t c = 0; c < panels[p].curves.size(); ++c) {
      const PlotCurve& cv = panels[p].curves[c];
      gp << (c ? ", " : "") << gnuplot_string(cv.csv) << " using 't':" << gnuplot_string(cv.field)
         << " with " << (cv.style.empty() ? "lines lw 2" : cv.style) << " title "
         << gnuplot_string(cv.title);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  fs::path script = png;
  script.replace_extension(".gp");
  run_gnuplot(script.string(), gp.str());
}

std::vector<PlotPanel> run_plot_panels(const std::string& run_dir,
                                       const std::vector<std::string>& fields) {
  const fs::path dir(run_dir);
  check_run_dir(dir);
  const nlohmann::json m = read_manifest(dir);
  const std::vector<std::string> signals = recorded_signals_in(dir);
  if (signals.empty()) throw PlotInputError(run_dir + " has no recorded signal (no SIGNAL.csv)");
  std::vector<std::string> wanted = fields;
  if (wanted.empty()) {
    // The plant's state: every participant of the run's scenario that is a plant some run
    // metrics describe (its output `state` a CmgState or a TendonArmState).
    std::vector<std::string> plants;
    try {
      const Scenario sc = load_scenario_file((dir / "scenario.yaml").string());
      for (const auto* p : plants_with_metrics(sc)) plants.push_back(p->name);
    } catch (const std::exception&) {
      // No readable scenario: name what to plot.
    }
    for (const auto& name : plants) {
      const std::string sig = name + ".state";
      if (std::find(signals.begin(), signals.end(), sig) != signals.end()) wanted.push_back(sig);
    }
    if (wanted.empty())
      throw PlotInputError("no plant state is recorded in " + run_dir +
                           "; name what to plot as SIGNAL.FIELD (signals: " + join(signals) + ")");
  }
  std::vector<PlotPanel> panels;
  for (const auto& w : wanted) {
    std::string signal = w, field;
    if (std::find(signals.begin(), signals.end(), w) == signals.end()) {
      const auto dot = w.rfind('.');
      if (dot == std::string::npos || dot == 0 ||
          std::find(signals.begin(), signals.end(), w.substr(0, dot)) == signals.end())
        throw PlotInputError("'" + w + "' names no recorded signal of " + run_dir + " (signals: " +
                             join(signals) + "; write SIGNAL.FIELD, e.g. " + signals.front() + "." +
                             csv_header(dir / (signals.front() + ".csv")).at(2) + ")");
      signal = w.substr(0, dot);
      field = w.substr(dot + 1);
    }
    const std::string csv = (dir / (signal + ".csv")).string();
    const auto header = csv_header(csv);
    std::vector<std::string> cols;
    if (field.empty()) {
      cols.assign(header.begin() + 2, header.end());
      cols.erase(std::remove(cols.begin(), cols.end(), "shadow"), cols.end());
    } else if (field == "step" || field == "t" ||
               std::find(header.begin() + 2, header.end(), field) == header.end()) {
      throw PlotInputError("signal " + signal + " has no field '" + field +
                           "' (fields: " + join(header, 2) + ")");
    } else {
      cols.push_back(field);
    }
    for (const auto& c : cols)
      panels.push_back({signal + "." + c, {{fs::absolute(csv).string(), c, c, ""}}});
  }
  return panels;
}

std::string write_run_plot(const PlotRequest& rq) {
  const auto panels = run_plot_panels(rq.run_dir, rq.fields);
  const nlohmann::json m = read_manifest(rq.run_dir);
  // An existing directory as --out holds the plot as plot.png, as the run directory does.
  const std::string png = rq.out.empty()             ? (fs::path(rq.run_dir) / "plot.png").string()
                          : fs::is_directory(rq.out) ? (fs::path(rq.out) / "plot.png").string()
                                                     : rq.out;
  if (const fs::path parent = fs::path(png).parent_path();
      !parent.empty() && !fs::is_directory(parent))
    throw PlotInputError("--out " + png + ": no such directory " + parent.string());
  const std::string title = m.value("scenario", std::string("run")) + " (" +
                            m.value("status", std::string("?")) + ", " +
                            std::to_string(m.value("steps", 0LL)) + " steps): " + rq.run_dir;
  // The planned run (an aborted run's plot shows where it stopped), in seconds.
  const double t_end =
      to_seconds(m.value("steps_planned", std::int64_t{0}) * m.value("step_ns", std::int64_t{0}));
  draw_time_plot(png, title, panels, event_marks(m), t_end);
  return png;
}

int run_plot_command(const PlotRequest& rq) {
  try {
    std::printf("plot: %s\n", write_run_plot(rq).c_str());
    return 0;
  } catch (const PlotInputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace cosim

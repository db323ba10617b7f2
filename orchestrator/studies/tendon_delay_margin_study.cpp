// `cosim study delay_margin`: how much loop delay the LQR regulator of AI Memo 617 (eq. 6.3)
// tolerates, co-simulated and analytic side by side, as a preset over `cosim sweep --bisect`.
// Every boundary is the smallest delay at which `metrics.envelope_ratio > 1` (the error's peak
// over the last quarter of a 6 s run exceeds its peak over the second quarter) on the full arm
// (deploy/scenarios/tendon_delay.yaml, started 0.02 rad off the target in theta), to within
// 0.5 ms. Beside it, delay_margin.hpp's continuous-time margin and the critical total delay of
// the sampled-data loop with a zero-order hold at the same step.
//
//   - at upright: actuator and sensor delay, at h = 5 ms and h = 1 ms;
//   - away from upright: the actuator delay at five positions of eq. (6.1)'s workspace, h = 5 ms;
//   - with jitter: a uniform jitter U[0, w] on the actuator on top of the bisected fixed delay,
//     3 seeds per width; the critical *mean* delay (fixed + w / 2) against the jitter-free one
//     says how much mean delay a given jitter costs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <numbers>
#include <sstream>
#include <thread>

#include "cosim/orchestrator/delay_studies.hpp"
#include "cosim/orchestrator/study_runner.hpp"
#include "cosim/orchestrator/sweep_command.hpp"
#include "delay_margin.hpp"
#include "full_tendon_model.hpp"
#include "tendon_lqr_design.hpp"

namespace cosim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStart = 0.02;  // rad, the start's offset in theta from the target

struct Position {
  double alpha_deg, beta_deg;
  std::string label() const {
    return "(" + std::to_string(static_cast<int>(alpha_deg)) + ", " +
           std::to_string(static_cast<int>(beta_deg)) + ")";
  }
};

// One bisection: where the delay sits, the step, the position, and the jitter width.
struct Boundary {
  std::string place = "actuator";  // actuator | sensor
  int step_ms = 5;
  Position pos{0, 0};
  int jitter_ms = 0;  // uniform U[0, w] on the actuator, 0 = none
  std::uint64_t seed = 1;
  // Results: the largest delay tried where the loop held, the smallest where it did not (s).
  double below = NAN, above = NAN;
  std::string name() const {
    std::ostringstream s;
    s << place << "_h" << step_ms << "ms_a" << pos.alpha_deg << "_b" << pos.beta_deg;
    if (jitter_ms) s << "_jitter" << jitter_ms << "ms_seed" << seed;
    return s.str();
  }
  double mid() const { return 0.5 * (below + above); }
};

struct Analytic {
  double continuous_s = NAN, sampled_h5_s = NAN, sampled_h1_s = NAN;
};

Analytic analytic_margins(const Position& p) {
  const FullTendonModel model;
  const TendonLqrDesign d =
      design_tendon_lqr(model, to_joint({p.alpha_deg * kDeg, p.beta_deg * kDeg, 0.0}), {});
  Analytic a;
  a.continuous_s = continuous_delay_margin(d.linear.A, d.linear.B, d.G).delay_margin_s;
  a.sampled_h5_s = sampled_critical_delay(d.linear.A, d.linear.B, d.G, 0.005).critical_delay_s;
  a.sampled_h1_s = sampled_critical_delay(d.linear.A, d.linear.B, d.G, 0.001).critical_delay_s;
  return a;
}

void bisect(const StudyRunner& runner, Boundary& b) {
  const TendonJointSetpoint target = to_joint({b.pos.alpha_deg * kDeg, b.pos.beta_deg * kDeg, 0.0});
  SweepRequest rq;
  rq.scenario_path = runner.scenario_path("tendon_delay");
  rq.dds = runner.dds();
  rq.jobs = 1;
  rq.quiet = true;
  rq.out_dir = runner.path(b.name());
  rq.bisect = b.place + ".delay=" + (b.jitter_ms ? "0ms" : "5ms") + ":60ms";
  rq.tol = "0.5ms";
  rq.until = "metrics.envelope_ratio > 1";
  rq.seed_list = std::to_string(b.seed);
  rq.sets = {"duration=6s",
             "step=" + std::to_string(b.step_ms) + "ms",
             "recorder.record=[plant.state]",
             "controller.target.alpha=" + std::to_string(b.pos.alpha_deg),
             "controller.target.beta=" + std::to_string(b.pos.beta_deg),
             "controller.target.psi=0",
             "plant.initial_state.theta=" + std::to_string(target.theta + kStart),
             "plant.initial_state.phi=" + std::to_string(target.phi),
             "plant.initial_state.psi=0"};
  if (b.jitter_ms)
    for (const std::string& s : {std::string("actuator.jitter.distribution=uniform"),
                                 std::string("actuator.jitter.min=0ms"),
                                 "actuator.jitter.max=" + std::to_string(b.jitter_ms) + "ms"})
      rq.sets.push_back(s);
  const SweepOutcome out = sweep(rq);
  if (out.exit_code != 0 || out.bisect.is_null())
    throw std::runtime_error("bisection " + b.name() + " found no boundary (exit " +
                             std::to_string(out.exit_code) + "); see " + rq.out_dir);
  b.below = out.bisect["below_value"].get<double>();
  b.above = out.bisect["above_value"].get<double>();
  std::fprintf(stderr, "[study] delay_margin: %s: %.2f-%.2f ms\n", b.name().c_str(), b.below * 1e3,
               b.above * 1e3);
}

// Runs the bisections, `jobs` at a time (each bisection is sequential in itself).
void bisect_all(const StudyRunner& runner, std::vector<Boundary>& all, int jobs) {
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (std::size_t i = 0; i < all.size(); i += static_cast<std::size_t>(jobs)) {
    std::vector<std::future<void>> batch;
    for (std::size_t j = i; j < std::min(all.size(), i + static_cast<std::size_t>(jobs)); ++j)
      batch.push_back(std::async(std::launch::async, [&, j] { bisect(runner, all[j]); }));
    for (auto& f : batch) f.get();
  }
}

std::string ms2(double s) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", s * 1e3);
  return b;
}

}  // namespace

int tendon_delay_margin_study(const StudyOptions& o) {
  StudyRunner runner(o.out_dir + "/delay_margin", o.dds);
  const std::vector<Position> positions = {{0, 0}, {15, 0}, {30, 45}, {45, 0}, {45, 90}};
  const std::vector<int> widths = {2, 5, 10, 20};

  std::vector<Boundary> all;
  for (const auto& p : positions) all.push_back({"actuator", 5, p});
  all.push_back({"sensor", 5, positions[0]});
  all.push_back({"actuator", 1, positions[0]});
  all.push_back({"sensor", 1, positions[0]});
  for (int w : widths)
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      all.push_back({"actuator", 5, positions[0], w, seed});
  std::fprintf(stderr, "[study] delay_margin: %zu bisections\n", all.size());
  bisect_all(runner, all, o.jobs);

  std::vector<Analytic> margins;
  for (const auto& p : positions) margins.push_back(analytic_margins(p));

  std::ostringstream md, dat;
  std::printf(
      "Tendon arm, LQR (eq. 6.3) on the full model from 0.02 rad off the target; co-simulated\n"
      "boundary = bisection of 'metrics.envelope_ratio > 1' over 6 s, to 0.5 ms (ms)\n");
  std::printf("  %-10s %-9s %5s %19s %15s %12s\n", "(alpha,beta)", "delay in", "h", "co-simulated",
              "sampled (ZOH)", "continuous");
  md << "| (alpha, beta) (deg) | delay in | h (ms) | co-simulated boundary (ms) | sampled-data "
        "critical delay (ms) | continuous margin (ms) |\n|---|---|---|---|---|---|\n";
  dat << "# index alpha_deg beta_deg continuous_ms sampled_h5_ms cosim_below_ms cosim_above_ms\n";
  for (std::size_t i = 0; i < 8; ++i) {
    const Boundary& b = all[i];
    const std::size_t pi = i < positions.size() ? i : 0;
    const Analytic& a = margins[pi];
    const double sampled = b.step_ms == 5 ? a.sampled_h5_s : a.sampled_h1_s;
    std::printf("  %-12s %-9s %2d ms %8s - %6s %12s %12s\n", b.pos.label().c_str(), b.place.c_str(),
                b.step_ms, ms2(b.below).c_str(), ms2(b.above).c_str(), ms2(sampled).c_str(),
                ms2(a.continuous_s).c_str());
    md << "| " << b.pos.label() << " | " << b.place << " | " << b.step_ms << " | " << ms2(b.below)
       << " – " << ms2(b.above) << " | " << ms2(sampled) << " | " << ms2(a.continuous_s) << " |\n";
    if (i < positions.size())
      dat << i << " " << b.pos.alpha_deg << " " << b.pos.beta_deg << " " << a.continuous_s * 1e3
          << " " << a.sampled_h5_s * 1e3 << " " << b.below * 1e3 << " " << b.above * 1e3 << "\n";
  }
  const double free_critical = all[0].mid();  // upright, actuator, h = 5 ms
  std::printf(
      "Jitter U[0, w] on the actuator at upright, h = 5 ms: critical mean delay = fixed + w/2\n");
  std::printf("  %6s %22s %20s %10s\n", "w", "fixed part (3 seeds)", "critical mean delay", "cost");
  md << "\n| jitter U[0, w], w (ms) | critical fixed delay (ms, seeds 1-3) | critical mean delay "
        "(ms, mean of 3) | mean delay lost to the jitter (ms) |\n|---|---|---|---|\n";
  std::ostringstream jdat;
  jdat << "# w_ms critical_mean_ms cost_ms\n0 " << free_critical * 1e3 << " 0\n";
  for (std::size_t k = 0; k < widths.size(); ++k) {
    std::string fixed_parts;
    double mean = 0;
    for (std::size_t s = 0; s < 3; ++s) {
      const Boundary& b = all[8 + 3 * k + s];
      fixed_parts += (s ? ", " : "") + ms2(b.mid());
      mean += (b.mid() + 0.5e-3 * widths[k]) / 3.0;
    }
    const double cost = free_critical - mean;
    std::printf("  %3d ms %22s %17s ms %7s ms\n", widths[k], fixed_parts.c_str(), ms2(mean).c_str(),
                ms2(cost).c_str());
    md << "| " << widths[k] << " | " << fixed_parts << " | " << ms2(mean) << " | " << ms2(cost)
       << " |\n";
    jdat << widths[k] << " " << mean * 1e3 << " " << cost * 1e3 << "\n";
  }
  runner.write_file("delay_margin.md", md.str());
  runner.write_file("delay_margin.dat", dat.str());
  runner.write_file("jitter_cost.dat", jdat.str());
  std::string xtics;
  for (std::size_t i = 0; i < positions.size(); ++i)
    xtics += (i ? ", " : "") + std::string("'") + positions[i].label() + "' " + std::to_string(i);
  const std::string data = "'" + runner.path("delay_margin.dat") + "'";
  runner.gnuplot(
      "delay_margin.gp",
      "set terminal pngcairo size 900,600 noenhanced\nset output '" +
          runner.path("delay_margin.png") +
          "'\nset title 'Tendon arm LQR: delay margin vs position (actuator delay, h = 5 ms)'\n"
          "set xlabel '(alpha, beta) of the target (deg)'\nset ylabel 'delay (ms)'\n"
          "set xtics (" +
          xtics +
          ")\nset xrange [-0.5:4.5]\nset offsets 0, 0, 0.5, 0.5\nset grid\nset key center center\n"
          "plot " +
          data + " using 1:4 with linespoints pt 7 title 'continuous-time margin', " + data +
          " using 1:5 with linespoints pt 5 title 'sampled-data critical delay (ZOH, h = 5 ms)', " +
          data +
          " using 1:(($6+$7)/2):6:7 with yerrorbars pt 9 ps 1.5 lw 2 title 'co-simulated "
          "boundary (bisection interval)'\n");
  std::printf("table: %s\nfigure: %s\n", runner.path("delay_margin.md").c_str(),
              runner.path("delay_margin.png").c_str());
  return 0;
}

}  // namespace cosim

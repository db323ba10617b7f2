// `cosim study limit_cycle`: the CMG's answer to the time-delay question that section IV-F of
// NASA CR-66904 leaves open, as a preset over `cosim sweep`. The time-optimal law from
// (x1, x2) = (7.5e-4 rad, 0) at 1 ms steps (deploy/scenarios/cmg_delay.yaml) with a sensor delay
// tau of 0 to 50 ms in 1 ms steps switches late and settles into a limit cycle; measured over
// t >= 4 s (the scenario's metrics.after) as the manifest's limit_cycle_radius (max of the
// (theta_x, theta_y) norm), limit_cycle_amplitude (max |theta_x|) and limit_cycle_period_s.
//
// Four series: the fixed delay with the section IV-D actuator limits off and on; a uniform
// jitter of the same mean (delay 0, jitter U[0, 2 tau]; newest wins, so a reordered sample is
// superseded); and the fixed delay with 5 % Bernoulli loss (on_loss: hold). The random series
// run 3 seeds each. Beside them, the double-integrator scaling: a bang-bang loop x'' = -a sgn x
// switching tau late overshoots by a multiple of a tau^2 (a = alpha_bar, eq. 37), so the
// radius is fitted as c alpha_bar tau^2 over tau >= 5 ms (limits on), and the period as c' tau.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "cmg_time_optimal_law.hpp"
#include "cosim/orchestrator/delay_studies.hpp"
#include "cosim/orchestrator/study_runner.hpp"
#include "cosim/orchestrator/sweep_command.hpp"
#include "cosim/orchestrator/sweep_plan.hpp"

namespace cosim {
namespace {

constexpr int kMaxDelayMs = 50;
constexpr double kRadius = 1e-5;  // Table II's circle

std::string ms(int v) { return std::to_string(v) + "ms"; }

// Mean and sample standard deviation of one metric over the rows with the same key value.
struct Stat {
  double mean = NAN, sd = NAN;
  int n = 0;
};

Stat stat_of(const std::vector<double>& v) {
  std::vector<double> x;
  for (double d : v)
    if (std::isfinite(d)) x.push_back(d);
  return {mean_of(x), sd_of(x), static_cast<int>(x.size())};
}

// Per delay (ms): the metric's values over the rows of a sweep whose `key` is that delay (or,
// with `scale`, whose key is `scale` times it: the jitter's max is 2 tau).
std::map<int, std::vector<double>> by_delay(const std::vector<nlohmann::json>& rows,
                                            const std::string& key, const std::string& metric,
                                            int scale = 1) {
  std::map<int, std::vector<double>> out;
  for (const auto& r : rows) {
    if (!r.contains(key)) continue;
    const int v = std::stoi(r[key].get<std::string>());  // "12ms" -> 12
    const auto x = Predicate::lookup(r, metric);
    out[v / scale].push_back(x ? *x : NAN);
  }
  return out;
}

// Runs one series as a sweep; throws when a run did not complete (the sweep's own summary and
// results.csv say which and why).
std::vector<nlohmann::json> run_series(const StudyRunner& runner, const StudyOptions& o,
                                       const std::string& name, std::vector<std::string> grids,
                                       std::vector<std::string> sets, int seeds) {
  SweepRequest rq;
  rq.scenario_path = runner.scenario_path("cmg_delay");
  rq.grids = std::move(grids);
  rq.sets = {"sensor.delay_steps=null", "recorder.record=[plant.state]"};
  rq.sets.insert(rq.sets.end(), sets.begin(), sets.end());
  rq.seeds = seeds;
  rq.jobs = o.jobs;
  rq.dds = runner.dds();
  rq.out_dir = runner.path(name);
  std::fprintf(stderr, "[study] limit_cycle: series '%s'\n", name.c_str());
  const SweepOutcome out = sweep(rq);
  if (out.exit_code != 0)
    throw std::runtime_error("series '" + name + "' did not complete (exit " +
                             std::to_string(out.exit_code) + "); see " + rq.out_dir +
                             "/results.csv");
  return out.rows;
}

// The mean age of the measurement the controller holds when every sample's delay is uniform on
// [0, 2 tau] and the newest arrived sample wins: the held one is k - A steps old, with
// P(A > i) = prod_{m=0..i} (1 - m h / (2 tau)) (samples k, k-1, ..., k-i all still in flight),
// so E[A] h = h sum_i P(A > i), which grows like sqrt(pi tau h), far below the mean delay tau.
double newest_wins_mean_age(double tau, double h) {
  double p = 1.0, sum = 0.0;
  for (int i = 0; p > 1e-15; ++i) {
    p *= std::max(0.0, 1.0 - i * h / (2.0 * tau));
    sum += p;
  }
  return sum * h;
}

std::string delay_list(int from, int to, int scale) {
  std::string s;
  for (int d = from; d <= to; ++d) s += (s.empty() ? "" : ",") + ms(d * scale);
  return s;
}

// The first delay (ms) at which `radius` exceeds the circle, or -1.
int first_lost(const std::map<int, double>& radius) {
  for (const auto& [d, r] : radius)
    if (r > kRadius) return d;
  return -1;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

}  // namespace

int cmg_limit_cycle_study(const StudyOptions& o) {
  StudyRunner runner(o.out_dir + "/limit_cycle", o.dds);
  const double alpha_bar = CmgTimeOptimalLaw{}.alpha_bar_x();  // alpha H / I_x (eq. 37)

  const auto fixed = run_series(
      runner, o, "fixed",
      {"sensor.delay=" + delay_list(0, kMaxDelayMs, 1), "plant.limits=false,true"}, {}, 0);
  const auto jitter = run_series(
      runner, o, "jitter", {"sensor.jitter.max=" + delay_list(1, kMaxDelayMs, 2)},
      {"sensor.delay=0ms", "sensor.jitter.distribution=uniform", "sensor.jitter.min=0ms"}, 3);
  const auto loss = run_series(runner, o, "loss", {"sensor.delay=" + delay_list(0, kMaxDelayMs, 1)},
                               {"sensor.loss.model=bernoulli", "sensor.loss.p=0.05"}, 3);

  std::vector<nlohmann::json> off, on;
  for (const auto& r : fixed) (r.value("plant.limits", "") == "false" ? off : on).push_back(r);
  const std::string R = "metrics.limit_cycle_radius", A = "metrics.limit_cycle_amplitude",
                    P = "metrics.limit_cycle_period_s";
  const auto off_r = by_delay(off, "sensor.delay", R), on_r = by_delay(on, "sensor.delay", R);
  const auto off_a = by_delay(off, "sensor.delay", A), on_a = by_delay(on, "sensor.delay", A);
  const auto off_p = by_delay(off, "sensor.delay", P), on_p = by_delay(on, "sensor.delay", P);
  const auto jit_r = by_delay(jitter, "sensor.jitter.max", R, 2);
  const auto jit_p = by_delay(jitter, "sensor.jitter.max", P, 2);
  const auto los_r = by_delay(loss, "sensor.delay", R);
  const auto los_p = by_delay(loss, "sensor.delay", P);

  // The scaling constants, fitted in log space over tau >= 5 ms (limits on).
  double la = 0, lp = 0;
  int na = 0, np = 0;
  for (int d = 5; d <= kMaxDelayMs; ++d) {
    const double tau = d * 1e-3;
    const double a = on_r.at(d).front(), p = on_p.at(d).front();
    if (a > 0) la += std::log(a / (alpha_bar * tau * tau)), ++na;
    if (std::isfinite(p)) lp += std::log(p / tau), ++np;
  }
  const double c_amp = std::exp(la / na), c_per = np ? std::exp(lp / np) : NAN;

  std::map<int, double> lost_off, lost_on, lost_jit, lost_los;
  std::ostringstream dat, md;
  dat << "# delay_s radius_off radius_on amplitude_on period_on radius_jitter_mean "
         "radius_jitter_sd period_jitter_mean radius_loss_mean radius_loss_sd period_loss_mean "
         "c_alpha_bar_tau2\n";
  md << "| tau (ms) | radius, limits off (rad) | radius, limits on (rad) | period, limits on (s) | "
        "radius, jitter U[0, 2 tau] (rad, mean ± sd of 3) | mean age held under jitter (ms) | "
        "radius, 5 % loss (rad, mean ± sd "
        "of 3) | "
     << fmt("%.1f", c_amp) << " alpha_bar tau^2 (rad) |\n|---|---|---|---|---|---|---|---|\n";
  std::printf(
      "CMG time-optimal law from (x1, x2) = (7.5e-4 rad, 0), 1 ms steps, 6 s, sensor delay tau;\n"
      "limit cycle over t >= 4 s (radius = max |(theta_x, theta_y)|, rad; period s)\n");
  std::printf("  %5s %10s %10s %8s %10s %8s %10s %10s\n", "tau", "off", "on", "period", "jitter",
              "age ms", "5% loss", "c a tau^2");
  for (int d = 0; d <= kMaxDelayMs; ++d) {
    const double tau = d * 1e-3, ref = c_amp * alpha_bar * tau * tau;
    const double r_off = off_r.at(d).front(), r_on = on_r.at(d).front();
    const double p_on = on_p.at(d).front(), a_on = on_a.at(d).front();
    const Stat sj = d == 0 ? Stat{r_on, 0, 1} : stat_of(jit_r.at(d));
    const Stat pj = d == 0 ? Stat{p_on, 0, 1} : stat_of(jit_p.at(d));
    const Stat sl = stat_of(los_r.at(d)), pl = stat_of(los_p.at(d));
    const double age = d == 0 ? 0.0 : newest_wins_mean_age(tau, 1e-3);
    lost_off[d] = r_off, lost_on[d] = r_on, lost_jit[d] = sj.mean, lost_los[d] = sl.mean;
    dat << tau << " " << r_off << " " << r_on << " " << a_on << " " << p_on << " " << sj.mean << " "
        << sj.sd << " " << pj.mean << " " << sl.mean << " " << sl.sd << " " << pl.mean << " " << ref
        << "\n";
    md << "| " << d << " | " << fmt("%.2e", r_off) << " | " << fmt("%.2e", r_on) << " | "
       << fmt("%.3f", p_on) << " | " << fmt("%.2e", sj.mean) << " ± " << fmt("%.1e", sj.sd) << " | "
       << fmt("%.1f", age * 1e3) << " | " << fmt("%.2e", sl.mean) << " ± " << fmt("%.1e", sl.sd)
       << " | " << fmt("%.2e", ref) << " |\n";
    if (d <= 2 || d % 5 == 0)
      std::printf("  %3d ms %10.2e %10.2e %8.3f %10.2e %8.1f %10.2e %10.2e\n", d, r_off, r_on, p_on,
                  sj.mean, age * 1e3, sl.mean, ref);
  }
  auto lost_text = [](int d) {
    return d < 0 ? std::string("held up to 50 ms") : "lost from " + std::to_string(d) + " ms";
  };
  std::printf(
      "fit over tau >= 5 ms (limits on): radius = %.2f alpha_bar tau^2 "
      "(alpha_bar = %.4g rad/s^2), period = %.2f tau\n",
      c_amp, alpha_bar, c_per);
  std::printf(
      "the 1e-5 rad circle: limits off %s; limits on %s; jitter (mean of 3) %s; 5%% loss (mean "
      "of 3) %s\n",
      lost_text(first_lost(lost_off)).c_str(), lost_text(first_lost(lost_on)).c_str(),
      lost_text(first_lost(lost_jit)).c_str(), lost_text(first_lost(lost_los)).c_str());
  md << "\nFit over tau >= 5 ms (limits on): radius = " << fmt("%.2f", c_amp)
     << " alpha_bar tau^2, period = " << fmt("%.2f", c_per) << " tau. The 1e-5 rad circle: "
     << "limits off " << lost_text(first_lost(lost_off)) << "; limits on "
     << lost_text(first_lost(lost_on)) << "; jitter " << lost_text(first_lost(lost_jit))
     << "; 5 % loss " << lost_text(first_lost(lost_los)) << ".\n";
  runner.write_file("limit_cycle.dat", dat.str());
  runner.write_file("limit_cycle.md", md.str());
  const std::string data = "'" + runner.path("limit_cycle.dat") + "'";
  runner.gnuplot(
      "limit_cycle.gp",
      "set terminal pngcairo size 1000,1000 noenhanced\nset output '" +
          runner.path("limit_cycle.png") +
          "'\nset multiplot layout 2,1\n"
          "set title 'CMG time-optimal law with sensor delay: limit-cycle radius (t >= 4 s)'\n"
          "set xlabel 'sensor delay tau (s); jitter: mean delay'\nset ylabel 'radius (rad)'\n"
          "set logscale y\nset format y '%.0e'\nset grid\nset key right bottom\n"
          "set xrange [0:0.051]\n"
          "plot " +
          data + " using 1:2 with linespoints pt 7 ps 0.5 title 'fixed delay, limits off', " +
          data + " using 1:3 with linespoints pt 5 ps 0.5 title 'fixed delay, limits on', " + data +
          " using 1:6:7 with yerrorlines pt 9 ps 0.6 title 'uniform jitter U[0, 2 tau] (mean, sd "
          "of 3 seeds)', " +
          data + " using 1:9:10 with yerrorlines pt 11 ps 0.6 title 'fixed delay + 5 % loss', " +
          data + " using 1:12 with lines dt 2 lc rgb 'black' title '" + fmt("%.1f", c_amp) +
          " alpha_bar tau^2', 1e-5 with lines dt 3 lc rgb 'red' title '1e-5 rad (Table II)'\n"
          "unset logscale y\nset title 'limit-cycle period'\nset ylabel 'period (s)'\n"
          "plot " +
          data + " using 1:5 with linespoints pt 5 ps 0.5 title 'fixed delay, limits on', " + data +
          " using 1:8 with linespoints pt 9 ps 0.6 title 'uniform jitter (mean of 3)', " + data +
          " using 1:11 with linespoints pt 11 ps 0.6 title 'fixed delay + 5 % loss', " + data +
          " using 1:($1*" + fmt("%.4f", c_per) + ") with lines dt 2 lc rgb 'black' title '" +
          fmt("%.2f", c_per) + " tau'\nunset multiplot\n");
  std::printf("table: %s\nfigure: %s\n", runner.path("limit_cycle.md").c_str(),
              runner.path("limit_cycle.png").c_str());
  return 0;
}

}  // namespace cosim

#pragma once
// A CVODE (SUNDIALS 6.x) wrapper for integrating a plant over one co-simulation step with its
// input held (zero-order hold). No SUNDIALS type appears here: the resources (SUNContext,
// N_Vector, SUNMatrix, SUNLinearSolver, SUNNonlinearSolver, CVODE memory) live in the .cpp.
//
// Units: the integrator is unit-agnostic; t is in seconds and x is in whatever units the RHS
// uses (the CMG model uses the report's ft, lb, slug, s, rad).
//
// Determinism: CVODE is run sequentially with serial vectors and no randomness, and every
// advance() starts from CVodeReInit, so the same (t0, t1, x) and the same settings give
// bit-identical results, independent of what was integrated before.

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace cosim {

// xdot = f(t, x). Both arrays have the integrator's size n. May throw: the exception is caught
// in the C callback, CVODE is told the RHS failed, and advance() rethrows the original exception.
using Rhs = std::function<void(double t, const double* x, double* xdot)>;

enum class CvodeMethod {
  kBdf,    // BDF orders 1..5 with Newton iteration and a dense direct linear solver (stiff).
  kAdams,  // Adams-Moulton orders 1..12 with fixed-point (functional) iteration (non-stiff).
};

struct CvodeSettings {
  // Default Adams + functional iteration: the CMG model of eq. (23) is not stiff (with the input
  // held, its Jacobian has entries of order H/I_x * x10 ~ 1e-3 1/s and no fast modes), so the
  // high-order Adams methods take the fewest RHS evaluations and need no Jacobian or linear
  // solve. BDF + dense stays available for stiffer plants.
  CvodeMethod method = CvodeMethod::kAdams;
  // Tolerances suited to the CMG report's scales: platform angles of 1e-5..1e-3 rad must be
  // resolved well below the 1e-5 rad target circle and Table I's 1e-7 rad theta_y deviations.
  double rtol = 1e-10;
  double atol = 1e-14;
  long max_num_steps = 10000;  // internal steps per advance() (CVODE's default is 500).
  double max_step = 0.0;       // largest internal step (s); 0 = no limit.
  // Options below default to CVODE's own behaviour (today's results, bit for bit); a plant opts
  // in explicitly.
  // First internal step of every advance() (s); 0 = CVODE estimates it (CVodeSetInitStep(0),
  // which costs extra RHS evaluations per advance). CVODE still error-tests the first step and
  // shrinks it on failure, so a value too large costs only a retry, never accuracy.
  double init_step = 0.0;
  // Largest method order; 0 = the method's maximum (Adams 12, BDF 5). CVodeSetMaxOrd.
  int max_order = 0;
  // Step-growth limits of CVODE's step-size controller (the factor eta = h_new / h_old); 0 =
  // CVODE's defaults (1e4 after the first step, 10 during the early steps, 10 afterwards).
  // CVodeSetEtaMaxFirstStep, CVodeSetEtaMaxEarlyStep, CVodeSetEtaMax. Smaller limits trade
  // rejected steps (local error test failures) for a slower ramp-up.
  double eta_max_first_step = 0.0;
  double eta_max_early_step = 0.0;
  double eta_max = 0.0;
  // Fixed-point / Newton iterations per step before CVODE declares a convergence failure and
  // retries with a smaller step; 0 = CVODE's default (3). CVodeSetMaxNonlinIters.
  int max_nonlin_iters = 0;
};

// Counters accumulated over all advance() calls (CVODE resets its own at every CVodeReInit).
struct CvodeStatistics {
  long advances = 0;          // completed advance() calls that integrated (t1 > t0)
  long steps = 0;             // internal CVODE steps
  long rhs_evals = 0;         // RHS evaluations, including those for finite-difference Jacobians
  long error_test_fails = 0;  // local error test failures
};

// A CVODE failure (negative return flag), with its symbolic name (e.g. "CV_TOO_MUCH_WORK"), the
// time CVODE had reached and CVODE's own error message.
class CvodeError : public std::runtime_error {
 public:
  CvodeError(int flag, std::string flag_name, double t, const std::string& detail);
  int flag() const noexcept { return flag_; }
  const std::string& flag_name() const noexcept { return flag_name_; }
  double t() const noexcept { return t_; }

 private:
  int flag_;
  std::string flag_name_;
  double t_;
};

class CvodeIntegrator {
 public:
  // n: state dimension (> 0). Throws std::invalid_argument for n == 0, an empty rhs or invalid
  // settings, CvodeError if SUNDIALS cannot allocate its resources.
  CvodeIntegrator(std::size_t n, Rhs rhs, CvodeSettings settings = {});
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrates from t0 to exactly t1 (CVodeSetStopTime(t1): no overshoot past the step end, so
  // the RHS is never evaluated with the next step's held input). x is in: x(t0), out: x(t1).
  // Each call restarts CVODE (CVodeReInit) because the held input jumps between steps.
  // t1 == t0 leaves x unchanged. Throws std::invalid_argument for t1 < t0, CvodeError on a CVODE
  // failure (x is then unspecified), or rethrows what the RHS threw.
  void advance(double t0, double t1, double* x);

  std::size_t size() const noexcept;
  const CvodeSettings& settings() const noexcept;
  const CvodeStatistics& statistics() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cosim

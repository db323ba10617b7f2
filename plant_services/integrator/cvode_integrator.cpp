#include "cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <sstream>
#include <type_traits>
#include <utility>

namespace cosim {

namespace {

// --- RAII owners of the SUNDIALS resources --------------------------------------------------
struct ContextDeleter {
  void operator()(SUNContext ctx) const noexcept { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver ls) const noexcept { SUNLinSolFree(ls); }
};
struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver nls) const noexcept { SUNNonlinSolFree(nls); }
};
struct CvodeMemDeleter {
  void operator()(void* mem) const noexcept { CVodeFree(&mem); }
};

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using NonlinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter>;
using CvodeMemPtr = std::unique_ptr<void, CvodeMemDeleter>;

// CVodeGetReturnFlagName returns a malloc'ed string that the caller must free.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  if (name == nullptr) return "CV_UNKNOWN(" + std::to_string(flag) + ")";
  std::string result(name);
  std::free(name);  // NOLINT(cppcoreguidelines-no-malloc): SUNDIALS allocated it with malloc.
  return result;
}

void validate(std::size_t n, const Rhs& rhs, const CvodeSettings& s) {
  if (n == 0) throw std::invalid_argument("CvodeIntegrator: state dimension n must be > 0");
  if (!rhs) throw std::invalid_argument("CvodeIntegrator: the RHS function is empty");
  if (!(s.rtol >= 0.0) || !(s.atol >= 0.0) || !(s.rtol + s.atol > 0.0)) {
    std::ostringstream os;
    os << "CvodeIntegrator: tolerances must be >= 0 and not both 0 (rtol=" << s.rtol
       << ", atol=" << s.atol << ")";
    throw std::invalid_argument(os.str());
  }
  if (s.max_num_steps <= 0) {
    throw std::invalid_argument("CvodeIntegrator: max_num_steps must be > 0, got " +
                                std::to_string(s.max_num_steps));
  }
  if (!(s.max_step >= 0.0)) {
    throw std::invalid_argument("CvodeIntegrator: max_step must be >= 0 (0 = no limit)");
  }
  if (!(s.init_step >= 0.0) || !std::isfinite(s.init_step)) {
    throw std::invalid_argument(
        "CvodeIntegrator: init_step must be finite and >= 0 (0 = estimate)");
  }
  const int order_limit = s.method == CvodeMethod::kBdf ? 5 : 12;
  if (s.max_order < 0 || s.max_order > order_limit) {
    throw std::invalid_argument("CvodeIntegrator: max_order must be in 0.." +
                                std::to_string(order_limit) + " (0 = the method's maximum), got " +
                                std::to_string(s.max_order));
  }
  for (const double eta : {s.eta_max_first_step, s.eta_max_early_step, s.eta_max}) {
    if (!(eta == 0.0 || (eta > 1.0 && std::isfinite(eta)))) {
      throw std::invalid_argument("CvodeIntegrator: eta_max limits must be 0 (default) or > 1");
    }
  }
  if (s.max_nonlin_iters < 0) {
    throw std::invalid_argument("CvodeIntegrator: max_nonlin_iters must be >= 0 (0 = default)");
  }
}

}  // namespace

CvodeError::CvodeError(int flag, std::string name, double t, const std::string& detail)
    : std::runtime_error([&] {
        std::ostringstream os;
        os.precision(17);
        os << "CVODE failed with " << name << " (" << flag << ") at t = " << t;
        if (!detail.empty()) os << ": " << detail;
        return os.str();
      }()),
      flag_(flag),
      flag_name_(std::move(name)),
      t_(t) {}

struct CvodeIntegrator::Impl {
  std::size_t n;
  Rhs rhs;
  CvodeSettings settings;
  CvodeStatistics stats;
  // Set by the C callbacks, consumed by advance().
  std::exception_ptr rhs_exception;
  std::string last_error_message;
  bool step_not_integrated = false;  // see error_handler

  // Declaration order = construction order; destruction runs in reverse, so the CVODE memory
  // goes first and the context last.
  ContextPtr ctx;
  VectorPtr y;
  MatrixPtr matrix;
  LinearSolverPtr linear_solver;
  NonlinearSolverPtr nonlinear_solver;
  CvodeMemPtr mem;

  // The C trampoline: no exception may cross into CVODE's C frames. A throw is stored and
  // reported as an unrecoverable RHS failure (-1); advance() rethrows it after CVode returns.
  static int rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      return 0;
    } catch (...) {
      if (!self->rhs_exception) self->rhs_exception = std::current_exception();
      return -1;
    }
  }

  // Keep CVODE's messages (it would print them to stderr) for the CvodeError text.
  static void error_handler(int error_code, const char* module, const char* function, char* msg,
                            void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      self->last_error_message = std::string(module ? module : "") +
                                 "::" + (function ? function : "") + ": " + (msg ? msg : "");
      // CVode may return CV_SUCCESS after these: "t + h = t" (the step no longer moves time:
      // the state comes back unchanged, seen with a rate of 1e300) or an error of an inner
      // call (CVodeGetDky's "Illegal value for t" then). Either way the step did not integrate.
      if (error_code < 0 || (msg != nullptr && std::strstr(msg, "t + h = t") != nullptr))
        self->step_not_integrated = true;
    } catch (...) {  // Out of memory while building a message: drop it.
    }
  }

  void check(int flag, const char* what) const {
    if (flag < 0) throw CvodeError(flag, flag_name(flag), 0.0, what);
  }

  Impl(std::size_t n_in, Rhs rhs_in, CvodeSettings s)
      : n(n_in), rhs(std::move(rhs_in)), settings(s) {
    SUNContext raw_ctx = nullptr;
    if (SUNContext_Create(nullptr, &raw_ctx) != 0 || raw_ctx == nullptr) {
      throw CvodeError(CV_MEM_FAIL, "CV_MEM_FAIL", 0.0, "SUNContext_Create failed");
    }
    ctx.reset(raw_ctx);
    y.reset(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
    if (!y) throw CvodeError(CV_MEM_FAIL, "CV_MEM_FAIL", 0.0, "N_VNew_Serial failed");
    N_VConst(0.0, y.get());

    const bool bdf = settings.method == CvodeMethod::kBdf;
    mem.reset(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx.get()));
    if (!mem) throw CvodeError(CV_MEM_FAIL, "CV_MEM_FAIL", 0.0, "CVodeCreate failed");
    check(CVodeSetErrHandlerFn(mem.get(), &Impl::error_handler, this), "CVodeSetErrHandlerFn");
    // CVodeInit does not evaluate the RHS; every advance() re-initialises at its own t0.
    check(CVodeInit(mem.get(), &Impl::rhs_trampoline, 0.0, y.get()), "CVodeInit");
    check(CVodeSetUserData(mem.get(), this), "CVodeSetUserData");
    check(CVodeSStolerances(mem.get(), settings.rtol, settings.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem.get(), settings.max_num_steps), "CVodeSetMaxNumSteps");
    check(CVodeSetMaxStep(mem.get(), settings.max_step), "CVodeSetMaxStep");
    // Optional inputs persist across CVodeReInit, so they apply to every advance().
    if (settings.init_step > 0.0) {
      check(CVodeSetInitStep(mem.get(), settings.init_step), "CVodeSetInitStep");
    }
    if (settings.eta_max_first_step > 0.0) {
      check(CVodeSetEtaMaxFirstStep(mem.get(), settings.eta_max_first_step),
            "CVodeSetEtaMaxFirstStep");
    }
    if (settings.eta_max_early_step > 0.0) {
      check(CVodeSetEtaMaxEarlyStep(mem.get(), settings.eta_max_early_step),
            "CVodeSetEtaMaxEarlyStep");
    }
    if (settings.eta_max > 0.0)
      check(CVodeSetEtaMax(mem.get(), settings.eta_max), "CVodeSetEtaMax");
    if (settings.max_order > 0) {
      check(CVodeSetMaxOrd(mem.get(), settings.max_order), "CVodeSetMaxOrd");
    }

    if (bdf) {
      // Newton iteration (CVODE's default nonlinear solver) with a dense direct linear solver;
      // the Jacobian is approximated by CVODE's internal difference quotients.
      matrix.reset(
          SUNDenseMatrix(static_cast<sunindextype>(n), static_cast<sunindextype>(n), ctx.get()));
      if (!matrix) throw CvodeError(CV_MEM_FAIL, "CV_MEM_FAIL", 0.0, "SUNDenseMatrix failed");
      linear_solver.reset(SUNLinSol_Dense(y.get(), matrix.get(), ctx.get()));
      if (!linear_solver) {
        throw CvodeError(CV_MEM_FAIL, "CV_MEM_FAIL", 0.0, "SUNLinSol_Dense failed");
      }
      check(CVodeSetLinearSolver(mem.get(), linear_solver.get(), matrix.get()),
            "CVodeSetLinearSolver");
    } else {
      // Functional (fixed-point) iteration without Anderson acceleration: no Jacobian needed.
      nonlinear_solver.reset(SUNNonlinSol_FixedPoint(y.get(), 0, ctx.get()));
      if (!nonlinear_solver) {
        throw CvodeError(CV_MEM_FAIL, "CV_MEM_FAIL", 0.0, "SUNNonlinSol_FixedPoint failed");
      }
      check(CVodeSetNonlinearSolver(mem.get(), nonlinear_solver.get()), "CVodeSetNonlinearSolver");
    }
    // After attaching the nonlinear solver (CVodeSetNonlinearSolver resets it to the default).
    if (settings.max_nonlin_iters > 0) {
      check(CVodeSetMaxNonlinIters(mem.get(), settings.max_nonlin_iters), "CVodeSetMaxNonlinIters");
    }
  }

  void accumulate_statistics() {
    long nst = 0, nfe = 0, netf = 0, nfe_ls = 0;
    CVodeGetNumSteps(mem.get(), &nst);
    CVodeGetNumRhsEvals(mem.get(), &nfe);
    CVodeGetNumErrTestFails(mem.get(), &netf);
    if (linear_solver) CVodeGetNumLinRhsEvals(mem.get(), &nfe_ls);
    stats.steps += nst;
    stats.rhs_evals += nfe + nfe_ls;
    stats.error_test_fails += netf;
  }

  void advance(double t0, double t1, double* x) {
    if (!std::isfinite(t0) || !std::isfinite(t1) || t1 < t0) {
      std::ostringstream os;
      os.precision(17);
      os << "CvodeIntegrator::advance: need finite t0 <= t1, got t0 = " << t0 << ", t1 = " << t1;
      throw std::invalid_argument(os.str());
    }
    if (x == nullptr) throw std::invalid_argument("CvodeIntegrator::advance: x is null");
    if (t1 == t0) return;

    double* y_data = N_VGetArrayPointer(y.get());
    for (std::size_t i = 0; i < n; ++i) y_data[i] = x[i];
    rhs_exception = nullptr;
    last_error_message.clear();
    step_not_integrated = false;

    // The held input jumps at t0 (zero-order hold): restart from order 1 so no history from
    // the previous step (a different RHS) is reused.
    check(CVodeReInit(mem.get(), t0, y.get()), "CVodeReInit");
    // Never step past the step end: beyond t1 the RHS would use the wrong held input.
    check(CVodeSetStopTime(mem.get(), t1), "CVodeSetStopTime");

    sunrealtype t_reached = t0;
    const int flag = CVode(mem.get(), t1, y.get(), &t_reached, CV_NORMAL);
    accumulate_statistics();

    if (rhs_exception) {
      std::exception_ptr e = std::exchange(rhs_exception, nullptr);
      std::rethrow_exception(e);
    }
    if (flag < 0) throw CvodeError(flag, flag_name(flag), t_reached, last_error_message);
    if (step_not_integrated)
      throw CvodeError(CV_TOO_CLOSE, "CV_TOO_CLOSE", t_reached,
                       last_error_message + " (CVode returned " + flag_name(flag) +
                           ", the state not integrated: a rate too large for the step)");
    for (std::size_t i = 0; i < n; ++i) x[i] = y_data[i];
    ++stats.advances;
  }
};

CvodeIntegrator::CvodeIntegrator(std::size_t n, Rhs rhs, CvodeSettings settings) {
  validate(n, rhs, settings);
  impl_ = std::make_unique<Impl>(n, std::move(rhs), settings);
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::advance(double t0, double t1, double* x) { impl_->advance(t0, t1, x); }

std::size_t CvodeIntegrator::size() const noexcept { return impl_->n; }
const CvodeSettings& CvodeIntegrator::settings() const noexcept { return impl_->settings; }
const CvodeStatistics& CvodeIntegrator::statistics() const noexcept { return impl_->stats; }

}  // namespace cosim

// Belos Krylov solver (CG, GMRES, BiCGStab) over a Tpetra matrix rebuilt from the
// PressureSystem every solve, with an Ifpack2 or MueLu preconditioner that may be reused.
#include "solvers/trilinos/belos_pressure_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include <BelosLinearProblem.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <fmt/format.h>

#include "solvers/trilinos/crs_builder.hpp"
#include "solvers/trilinos/preconditioner.hpp"
#include "solvers/trilinos/teuchos_params.hpp"
#include "solvers/trilinos/tpetra_environment.hpp"

namespace fipsph {

namespace {

using namespace fipsph::tpetra;
using Clock = std::chrono::steady_clock;
using BelosProblem = Belos::LinearProblem<double, MultiVector, Operator>;
using BelosSolver = Belos::SolverManager<double, MultiVector, Operator>;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class BelosPressureSolver final : public PressureSolver {
 public:
  explicit BelosPressureSolver(const SolverSpec& spec)
      : spec_(spec),
        comm_(sessionComm()),
        builder_(comm_),
        prec_(spec.preconditioner, spec.preconditionerParams),
        belosParams_(Teuchos::rcp(new Teuchos::ParameterList())) {
    auto& p = *belosParams_;
    p.set("Convergence Tolerance", spec.tolerance);
    p.set("Maximum Iterations", spec.maxIterations);
    // Against ||b||, not the initial residual (Belos' default): relative to the residual of a
    // good initial guess the tolerance asks for more, and a warm start barely pays off
    // (docs/solvers.md, "Warm start").
    p.set("Implicit Residual Scaling", std::string("Norm of RHS"));
    p.set("Verbosity", static_cast<int>(Belos::Errors + Belos::Warnings));
    if (spec.method == "GMRES") {
      p.set("Explicit Residual Scaling", std::string("Norm of RHS"));
      // Restart length: 300 (Belos' default) costs 300 vectors (630 MB at 262k unknowns).
      p.set("Num Blocks", std::min(100, spec.maxIterations));
    }
    applyParamList(spec.belos, p, "solver.belos");
    maxIterations_ = iterationCap_ = p.get<int>("Maximum Iterations");  // solver.belos may set it
    if (spec.method == "GMRES" && spec.belos.find("Maximum Restarts") == nullptr) {
      // Let Maximum Iterations, not the restart count, end the solve.
      const int blocks = p.get<int>("Num Blocks");
      p.set("Maximum Restarts", spec.maxIterations / std::max(blocks, 1) + 1);
    }
    try {
      Belos::SolverFactory<double, MultiVector, Operator> factory;
      solver_ = factory.create(spec.method, belosParams_);
    } catch (const std::exception& e) {
      throw std::invalid_argument(
          fmt::format("solver.belos: Belos {} rejected the parameters: {}", spec.method,
                      e.what()));
    }
    // Belos ignores a parameter it does not know: a typo would silently change nothing
    if (const std::string problems = parameterProblems(spec.belos, *solver_->getValidParameters(), "solver.belos",
                                                       "Belos " + spec.method);
        !problems.empty())
      throw std::invalid_argument("solver.belos: parameters Belos " + spec.method + " does not accept:" + problems);
  }

  SolveStats solve(const PressureSystem& system, std::span<double> solution) override {
    guess_.assign(solution.begin(), solution.end());  // capacity kept: no allocation once warm
    SolveStats stats = solveOnce(system, solution);
    if (stats.converged) return stats;
    if (rebuiltLast_) return refineIfDrifted(system, solution, stats);
    // A kept (stale) preconditioner that no longer fits the matrix: rebuild it and solve again
    // from the same initial guess before calling the solve a failure (docs/solvers.md,
    // "Preconditioner reuse", rule 2).
    havePrec_ = false;
    std::copy(guess_.begin(), guess_.end(), solution.begin());
    SolveStats again = solveOnce(system, solution);
    again.iterations += stats.iterations;
    again.setupSeconds += stats.setupSeconds;
    again.solveSeconds += stats.solveSeconds;
    if (!again.converged) again.message += " (also with a freshly rebuilt preconditioner)";
    return refineIfDrifted(system, solution, again);
  }

  [[nodiscard]] std::string describe() const override {
    return fmt::format("Belos {} + {} (tolerance {:.1e}, max {} iterations, warm start {}, "
                       "preconditioner rebuilt every {} solve(s))",
                       spec_.method, spec_.preconditioner, spec_.tolerance,
                       spec_.maxIterations, spec_.warmStart ? "on" : "off",
                       spec_.preconditionerReuse);
  }

 private:
  // Belos met its tolerance on the residual its recurrence carries while the true residual
  // b - A p is above it: the recurrence drifted in floating point (BiCGStab's updated
  // residual is not recomputed from A p). Restarting from the solution reached recomputes the
  // residual and continues from it (iterative refinement), with the same preconditioner.
  // Only a solve that would otherwise fail takes this path (docs/solvers.md, rule 4).
  SolveStats refineIfDrifted(const PressureSystem& system, std::span<double> solution,
                             SolveStats stats) {
    for (int restart = 1; restart <= kMaxRefinements && drifted_; ++restart) {
      SolveStats more = solveOnce(system, solution, /*fromSolution=*/true);
      more.iterations += stats.iterations;
      more.setupSeconds += stats.setupSeconds;
      more.solveSeconds += stats.solveSeconds;
      if (!more.converged)
        more.message += fmt::format(" (also after {} restart(s) from the solution reached)", restart);
      stats = std::move(more);
      if (stats.converged) break;
    }
    if (!stats.converged) havePrec_ = false;  // do not carry it into the next step
    return stats;
  }
  static constexpr int kMaxRefinements = 2;

  // One solve with the preconditioner the reuse policy gives (kept or rebuilt). The initial
  // guess is `solution` with a warm start or a refinement restart, else zero.
  SolveStats solveOnce(const PressureSystem& system, std::span<double> solution,
                       bool fromSolution = false) {
    SolveStats stats;
    rebuiltLast_ = true;  // the trivial cases below need no retry
    drifted_ = false;
    const std::int32_t n = system.numRows;
    if (solution.size() != static_cast<std::size_t>(n) ||
        system.rhs.size() != static_cast<std::size_t>(n))
      throw std::invalid_argument(fmt::format(
          "PressureSolver::solve: solution has {} and rhs {} entries for numRows = {}",
          solution.size(), system.rhs.size(), n));
    chooseComm(system);
    // (on several ranks every decision below is taken together: a collective call that one
    // rank skips would hang the others)
    const bool parallel = comm_->getSize() > 1;
    if (n == 0 && !parallel) {
      stats.converged = true;
      return stats;
    }
    if (allRanks(std::all_of(system.rhs.begin(), system.rhs.end(), [](double b) { return b == 0.0; }))) {
      std::fill(solution.begin(), solution.end(), 0.0);  // A p = 0 with A regular
      stats.converged = true;
      return stats;
    }

    const auto t0 = Clock::now();
    if (!preparePreconditioner(system, stats)) {
      stats.setupSeconds = secondsSince(t0);
      return stats;
    }
    ++usesSincePrec_;
    ensureVectors();
    {
      auto x = x_->getDataNonConst(0);
      auto b = b_->getDataNonConst(0);
      for (std::int32_t i = 0; i < n; ++i) {
        x[i] = spec_.warmStart || fromSolution ? solution[i] : 0.0;
        b[i] = system.rhs[i];
      }
    }
    stats.setupSeconds = secondsSince(t0);
    capIterations();

    const auto t1 = Clock::now();
    std::string failure;
    const Belos::ReturnType result = runBelos(stats, failure);
    stats.solveSeconds = secondsSince(t1);

    {
      auto x = x_->getData(0);
      for (std::int32_t i = 0; i < n; ++i) solution[i] = x[i];
    }
    // The achieved residual of the caller's system, not Belos' implicit recurrence value.
    stats.relativeResidual = system.distributed() ? distributedResidual()
                                                  : relativeResidual(system, std::span<const double>(solution));
    stats.converged = failure.empty() && result == Belos::Converged &&
                      stats.relativeResidual <= 10.0 * spec_.tolerance;
    judgePreconditioner(stats.iterations);
    if (!stats.converged) reportUnconverged(stats, result, failure);
    return stats;
  }

  // The matrix of `system` with a preconditioner for it, kept (refreshed) or rebuilt as the
  // reuse policy says; false (with the message in `stats`) when its set-up failed.
  bool preparePreconditioner(const PressureSystem& system, SolveStats& stats) {
    const std::int32_t n = system.numRows;
    const bool rebuild =
        !allRanks(havePrec_ && precRows_ == n && precLayout_ == system.layout) ||
        usesSincePrec_ >= spec_.preconditionerReuse;
    rebuiltLast_ = rebuild;
    // A kept preconditioner still views its own matrix in slot precSlot_: write the other one.
    int slot = precSlot_;
    if (rebuild) {
      havePrec_ = false;  // stays false if anything below throws
      prec_.release();
      matrix_ = Teuchos::null;
    } else {
      slot = 1 - precSlot_;
    }
    matrix_ = builder_.build(system, slot);
    try {
      bool build = rebuild;
      if (!rebuild) {
        try {
          if (prec_.refresh(matrix_)) precSlot_ = slot;
        } catch (const std::exception&) {
          // A MueLu refresh that reuses the coarse pattern ("reuse: type" RP, RAP) throws when
          // the neighbour lists changed: build afresh instead.
          build = true;
        }
      }
      if (build) {
        buildPreconditioner(system, slot);
      } else if (spec_.preconditionerReuse > 1 && precSlot_ == slot) {
        refreshed_ = true;  // a MueLu refresh with this system
        refreshedWith_ = system;
      }
    } catch (const std::invalid_argument&) {
      throw;  // a configuration error, not a numerical failure
    } catch (const std::exception& e) {
      havePrec_ = false;
      stats.message = fmt::format("{} + {}: preconditioner setup failed: {}", spec_.method,
                                  spec_.preconditioner, e.what());
      return false;
    }
    return true;
  }

  void buildPreconditioner(const PressureSystem& system, int slot) {
    rebuiltLast_ = true;
    itersAfterBuild_ = -1;
    prec_.build(matrix_, system, !allRanks(!system.oneSidedCouplings));
    havePrec_ = true;
    precRows_ = system.numRows;
    precLayout_ = system.layout;
    precSlot_ = slot;
    usesSincePrec_ = 0;
    refreshed_ = false;
    // what restoreState needs to build this preconditioner again (kept only when it can
    // outlive the solve; copy-assignment reuses the buffers)
    if (spec_.preconditionerReuse > 1) builtFrom_ = system;
  }

  // A kept preconditioner gets only the iterations that would call it stale (below): past
  // them the solve stops and solve() retries with a fresh one, instead of letting a hierarchy
  // that no longer fits run to max_iterations first (docs/solvers.md, rule 3).
  void capIterations() {
    const int cap = rebuiltLast_ || itersAfterBuild_ < 0
                        ? maxIterations_
                        : std::min(maxIterations_, std::max(2 * itersAfterBuild_, itersAfterBuild_ + 8));
    if (cap != iterationCap_) {
      belosParams_->set("Maximum Iterations", cap);
      solver_->setParameters(belosParams_);
      iterationCap_ = cap;
    }
  }

  Belos::ReturnType runBelos(SolveStats& stats, std::string& failure) {
    Belos::ReturnType result = Belos::Unconverged;
    try {
      auto problem = Teuchos::rcp(new BelosProblem(matrix_, x_, b_));
      if (!prec_.op().is_null()) {
        // CG: Belos' preconditioned CG (the residual it tests is unpreconditioned either way).
        // GMRES and BiCGStab: right preconditioning, so the implicit residual is the true one
        // (Belos' BiCGStab supports nothing else).
        if (spec_.method == "CG")
          problem->setLeftPrec(prec_.op());
        else
          problem->setRightPrec(prec_.op());
      }
      if (!problem->setProblem())
        throw std::runtime_error("Belos::LinearProblem::setProblem() failed");
      solver_->setProblem(problem);
      result = solver_->solve();
      stats.iterations = solver_->getNumIters();
    } catch (const std::exception& e) {  // e.g. a CG breakdown (non-positive p^T A p)
      failure = e.what();
      stats.iterations = solver_->getNumIters();
    }
    return result;
  }

  // A kept preconditioner that has gone stale (the matrix changed more than the particles'
  // motion explains, e.g. FIP rows on the moving drop) is rebuilt at the next solve: when a
  // solve with it needs more than twice the iterations of its first (and at least 8 more;
  // docs/solvers.md, rule 3).
  void judgePreconditioner(int iterations) {
    if (itersAfterBuild_ < 0) {
      itersAfterBuild_ = iterations;
    } else if (iterations > std::max(2 * itersAfterBuild_, itersAfterBuild_ + 8)) {
      usesSincePrec_ = spec_.preconditionerReuse;
    }
  }

  void reportUnconverged(SolveStats& stats, Belos::ReturnType result, const std::string& failure) {
    stats.message = fmt::format(
        "{} + {} did not converge: {} iterations, relative residual ||b - A p||/||b|| = "
        "{:.3e} (tolerance {:.1e}, max_iterations {}){}{}",
        spec_.method, spec_.preconditioner, stats.iterations, stats.relativeResidual,
        spec_.tolerance, spec_.maxIterations,
        failure.empty() ? (result == Belos::Converged ? "; Belos reported convergence" : "")
                        : "; Belos threw: ",
        failure);
    // Converged by Belos' own measure: the preconditioner did its job; a refinement restart
    // keeps it. Otherwise do not carry a preconditioner that just failed into the next step.
    drifted_ = failure.empty() && result == Belos::Converged;
    if (!drifted_) havePrec_ = false;
  }

  // integers: format, havePrec, precRows, precLayout, precSlot, usesSincePrec,
  // itersAfterBuild, iterationCap, refreshed; systems: built from [, refreshed with]
  static constexpr std::int64_t kStateFormat = 1;

 public:
  [[nodiscard]] SolverState saveState() const override {
    SolverState s;
    const bool keep = havePrec_ && spec_.preconditionerReuse > 1;
    s.integers = {kStateFormat, keep, precRows_, static_cast<std::int64_t>(precLayout_), precSlot_,
                  usesSincePrec_, itersAfterBuild_, iterationCap_, keep && refreshed_};
    if (keep) s.systems.push_back(builtFrom_);
    if (keep && refreshed_) s.systems.push_back(refreshedWith_);
    return s;
  }

  void restoreState(const SolverState& s) override {
    if (s.integers.size() != 9 || s.integers[0] != kStateFormat || !s.parts.empty() ||
        s.systems.size() != static_cast<std::size_t>((s.integers[1] != 0) + (s.integers[8] != 0)))
      throw std::invalid_argument("checkpoint: the solver state is not that of a Belos solver");
    havePrec_ = false;
    prec_.release();
    matrix_ = Teuchos::null;
    precRows_ = static_cast<std::int32_t>(s.integers[2]);
    precLayout_ = static_cast<std::uint64_t>(s.integers[3]);
    precSlot_ = static_cast<int>(s.integers[4]);
    usesSincePrec_ = static_cast<int>(s.integers[5]);
    itersAfterBuild_ = static_cast<int>(s.integers[6]);
    if (s.integers[7] != iterationCap_) {
      iterationCap_ = static_cast<int>(s.integers[7]);
      belosParams_->set("Maximum Iterations", iterationCap_);
      solver_->setParameters(belosParams_);
    }
    refreshed_ = s.integers[8] != 0;
    if (s.integers[1] == 0) return;
    // the kept preconditioner as the run had it: built from the same system into its slot,
    // then refreshed with the last one (MueLu "reuse: type")
    builtFrom_ = s.systems[0];
    const int buildSlot = refreshed_ ? 1 - precSlot_ : precSlot_;
    chooseComm(builtFrom_);
    matrix_ = builder_.build(builtFrom_, buildSlot);
    prec_.build(matrix_, builtFrom_, builtFrom_.oneSidedCouplings);
    if (refreshed_) {
      refreshedWith_ = s.systems[1];
      matrix_ = builder_.build(refreshedWith_, precSlot_);
      (void)prec_.refresh(matrix_);
    }
    havePrec_ = true;
  }

 private:
  // A system that is not distributed (no rowGlobal) is this rank's alone, also under mpirun
  // (an ensemble of one-rank runs, or the one-rank reference of a test on several ranks): its
  // solver then works on this rank only. Fixed at the first system; a solver serves one run.
  void chooseComm(const PressureSystem& system) {
    if (!commChosen_) {
      commChosen_ = true;
      if (!system.distributed() && comm_->getSize() > 1) {
        comm_ = rankOnlyComm();
        builder_ = CrsBuilder(comm_);
      }
      return;
    }
    if (system.distributed() && comm_->getSize() == 1 && sessionComm()->getSize() > 1)
      throw std::invalid_argument("PressureSolver: a distributed system after one-rank systems (one solver per run)");
  }

  // true on every rank iff `local` is true on every rank
  [[nodiscard]] bool allRanks(bool local) const {
    if (comm_->getSize() == 1) return local;
    int mine = local ? 1 : 0, all = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, mine, Teuchos::outArg(all));
    return all == 1;
  }

  // ||b - A x|| / ||b|| of the distributed system in x_, b_ (global norms)
  double distributedResidual() {
    if (r_.is_null() || r_->getMap().get() != x_->getMap().get()) r_ = Teuchos::rcp(new MultiVector(x_->getMap(), 1, false));
    matrix_->apply(*x_, *r_);
    r_->update(1.0, *b_, -1.0);
    Teuchos::Array<double> rn(1), bn(1);
    r_->norm2(rn());
    b_->norm2(bn());
    return bn[0] > 0.0 ? rn[0] / bn[0] : rn[0];
  }

  void ensureVectors() {
    const auto& map = builder_.rowMap();
    if (!x_.is_null() && x_->getMap().get() == map.get()) return;
    x_ = Teuchos::rcp(new MultiVector(map, 1, false));
    b_ = Teuchos::rcp(new MultiVector(map, 1, false));
  }

  SolverSpec spec_;
  Teuchos::RCP<const Comm> comm_;
  bool commChosen_ = false;
  CrsBuilder builder_;
  tpetra::Preconditioner prec_;
  Teuchos::RCP<Teuchos::ParameterList> belosParams_;
  Teuchos::RCP<BelosSolver> solver_;
  Teuchos::RCP<CrsMatrix> matrix_;
  Teuchos::RCP<MultiVector> x_, b_, r_;
  bool havePrec_ = false;
  std::int32_t precRows_ = -1;
  std::uint64_t precLayout_ = 0;  // PressureSystem::layout the preconditioner was built for
  int precSlot_ = 0;
  int usesSincePrec_ = 0;
  int itersAfterBuild_ = -1;    // iterations of the first solve with the current preconditioner
  int maxIterations_ = 0;       // the solve's iteration limit (solver.max_iterations or solver.belos)
  int iterationCap_ = 0;        // the Maximum Iterations Belos was last given
  bool rebuiltLast_ = true;     // the last solveOnce built its preconditioner afresh
  bool drifted_ = false;        // the last solveOnce: Belos converged, the true residual did not
  std::vector<double> guess_;   // the caller's initial guess, for a retry
  // the systems the kept preconditioner was built from and last refreshed with (checkpoints)
  PressureSystem builtFrom_, refreshedWith_;
  bool refreshed_ = false;
};

}  // namespace

std::unique_ptr<PressureSolver> makeBelosPressureSolver(const SolverSpec& spec) {
  return std::make_unique<BelosPressureSolver>(spec);
}

}  // namespace fipsph

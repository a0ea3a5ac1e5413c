// The interface every PPE solver implements, and the factory that builds one by name from the
// scene's solver block. Trilinos stays behind this header: implementations live in
// solvers/trilinos (Belos + Ifpack2/MueLu) and solvers/direct (Eigen, the test oracle).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "solvers/param_tree.hpp"
#include "solvers/pressure_system.hpp"

namespace fipsph {

struct SolverSpec {
  // Krylov method: "CG", "GMRES", "BICGSTAB" (Belos names), or "direct" (Eigen sparse LU).
  // Default BiCGStab: the default (consistent) Laplacian gives a non-symmetric matrix
  // (docs/method.md); CG + muelu is the faster choice for the symmetric variants.
  std::string method = "BICGSTAB";
  // "none", "jacobi", "sgs" (symmetric Gauss-Seidel), "ilut", "riluk", "chebyshev", "muelu"
  std::string preconditioner = "muelu";
  double tolerance = 1e-8;       // relative residual ||b - A p|| / ||b|| [-]
  int maxIterations = 2000;
  bool warmStart = true;         // start from the previous step's pressure
  // rebuild the preconditioner every k solves (1 = every solve). 5: beyond it the reuse sweep
  // gains nothing above the noise while the iterations keep rising (docs/performance.md,
  // "Preconditioner reuse"); the answers stay within the tolerance, since the recomputed
  // residual must meet it either way
  int preconditionerReuse = 5;
  ParamList belos;               // passed through to the Belos solver
  ParamList preconditionerParams;  // passed through to Ifpack2 or MueLu
  // What to do if the solve does not converge: "error" stops the run; "fallback" retries with
  // `fallbackMethod` + `fallbackPreconditioner` and records that it did.
  std::string onFailure = "error";
  std::string fallbackMethod = "GMRES";
  std::string fallbackPreconditioner = "muelu";
  // where the scene wrote method and preconditioner ("file:line:col", "--set ..."), for messages
  std::string methodWhere, preconditionerWhere;
};

struct SolveStats {
  int iterations = 0;
  double relativeResidual = 0.0;  // achieved ||b - A p|| / ||b||, recomputed after the solve
  double setupSeconds = 0.0;      // matrix construction + preconditioner setup
  double solveSeconds = 0.0;      // Krylov iterations
  bool converged = false;
  bool usedFallback = false;
  std::string message;            // why it failed, when it did
};

// What a solver carries from one solve to the next (a kept preconditioner and its counters),
// so that a run continued from a checkpoint solves bit-identically (docs/output.md).
struct SolverState {
  std::vector<std::int64_t> integers;
  std::vector<PressureSystem> systems;  // the systems a kept preconditioner was built (refreshed) from
  std::vector<SolverState> parts;       // wrapped solvers (fallback: primary, then fallback)
};

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  // Solves A p = b. `solution` holds the initial guess on entry (when warm starting) and the
  // solution on exit; its size is system.numRows.
  virtual SolveStats solve(const PressureSystem& system, std::span<double> solution) = 0;
  [[nodiscard]] virtual std::string describe() const = 0;
  // Checkpoints: everything the next solve depends on besides its system. A solver that
  // keeps nothing between solves (the direct one) has nothing to save. restoreState rebuilds
  // a kept preconditioner from the system it was built from; throws std::invalid_argument
  // for a state of another solver.
  [[nodiscard]] virtual SolverState saveState() const { return {}; }
  virtual void restoreState(const SolverState& state) { (void)state; }
};

// Throws std::invalid_argument naming the field and the allowed values for an unknown method
// or preconditioner.
std::unique_ptr<PressureSolver> makePressureSolver(const SolverSpec& spec);

// The names makePressureSolver accepts (for error messages and --help).
const std::vector<std::string>& solverMethodNames();
const std::vector<std::string>& preconditionerNames();

// "Trilinos 13.2.0, Eigen 3.4.0": recorded in every run manifest.
std::string solverLibraryVersions();

}  // namespace fipsph

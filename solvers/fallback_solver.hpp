// on_failure: fallback. Wraps a primary solver; if a solve does not converge it is retried
// once, from the same initial guess, with the fallback method + preconditioner.
#pragma once

#include <memory>
#include <vector>

#include "solvers/pressure_solver.hpp"

namespace fipsph {

class FallbackSolver final : public PressureSolver {
 public:
  FallbackSolver(std::unique_ptr<PressureSolver> primary,
                 std::unique_ptr<PressureSolver> fallback);
  // The stats of the fallback when it ran (usedFallback = true), with iterations and times
  // summed over both attempts and the primary's failure in `message`.
  SolveStats solve(const PressureSystem& system, std::span<double> solution) override;
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] SolverState saveState() const override;
  void restoreState(const SolverState& state) override;

 private:
  std::unique_ptr<PressureSolver> primary_;
  std::unique_ptr<PressureSolver> fallback_;
  std::vector<double> guess_;  // the initial guess, kept for the retry (reused buffer)
};

}  // namespace fipsph

#include "solvers/fallback_solver.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace fipsph {

FallbackSolver::FallbackSolver(std::unique_ptr<PressureSolver> primary,
                               std::unique_ptr<PressureSolver> fallback)
    : primary_(std::move(primary)), fallback_(std::move(fallback)) {}

SolveStats FallbackSolver::solve(const PressureSystem& system, std::span<double> solution) {
  guess_.assign(solution.begin(), solution.end());
  SolveStats first = primary_->solve(system, solution);
  if (first.converged) return first;

  std::copy(guess_.begin(), guess_.end(), solution.begin());
  SolveStats second = fallback_->solve(system, solution);
  second.usedFallback = true;
  second.iterations += first.iterations;
  second.setupSeconds += first.setupSeconds;
  second.solveSeconds += first.solveSeconds;
  second.message = second.converged
                       ? fmt::format("fallback used after: {}", first.message)
                       : fmt::format("{}; fallback also failed: {}", first.message,
                                     second.message);
  return second;
}

std::string FallbackSolver::describe() const {
  return fmt::format("{}; on failure: {}", primary_->describe(), fallback_->describe());
}

SolverState FallbackSolver::saveState() const {
  SolverState s;
  s.parts.push_back(primary_->saveState());
  s.parts.push_back(fallback_->saveState());
  return s;
}

void FallbackSolver::restoreState(const SolverState& state) {
  if (state.parts.size() != 2)
    throw std::invalid_argument("checkpoint: the solver state is not that of a solver with a fallback");
  primary_->restoreState(state.parts[0]);
  fallback_->restoreState(state.parts[1]);
}

}  // namespace fipsph

#include "solvers/pressure_solver.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "solvers/closest_name.hpp"
#include "solvers/direct/eigen_direct_solver.hpp"
#include "solvers/fallback_solver.hpp"
#include "solvers/solver_names.hpp"
#include "solvers/trilinos/belos_pressure_solver.hpp"

namespace fipsph {

namespace {

const std::vector<std::string> kOnFailureNames = {"error", "fallback"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// What is wrong with `name` for `field` ("" if it is one of `allowed`, ignoring case): the
// value, where it was written, the allowed names and the closest one.
std::string mismatch(const std::string& name, const std::vector<std::string>& allowed, const char* field,
                     const std::string& where = {}) {
  const std::string key = lower(name);
  std::vector<std::string> lowered;
  for (const auto& a : allowed) {
    if (lower(a) == key) return {};
    lowered.push_back(lower(a));
  }
  std::string near = closestName(key, lowered);
  for (const auto& a : allowed)
    if (lower(a) == near) near = a;
  return fmt::format("{}{}: unknown value '{}'; allowed (any case): {}{}", where.empty() ? "" : where + ": ", field,
                     name, fmt::join(allowed, ", "), near.empty() ? "" : " (did you mean '" + near + "'?)");
}

// The entry of `allowed` equal to `name` ignoring case, or an invalid_argument naming `field`.
std::string match(const std::string& name, const std::vector<std::string>& allowed,
                  const char* field) {
  if (const std::string problem = mismatch(name, allowed, field); !problem.empty())
    throw std::invalid_argument(problem);
  const std::string key = lower(name);
  for (const auto& a : allowed)
    if (lower(a) == key) return a;
  return name;
}

void checkNumbers(const SolverSpec& spec) {
  if (!(spec.tolerance > 0.0) || !std::isfinite(spec.tolerance))
    throw std::invalid_argument(
        fmt::format("solver.tolerance = {}: must be a positive number", spec.tolerance));
  if (spec.maxIterations < 1)
    throw std::invalid_argument(
        fmt::format("solver.max_iterations = {}: must be at least 1", spec.maxIterations));
  if (spec.preconditionerReuse < 1)
    throw std::invalid_argument(fmt::format(
        "solver.preconditioner_reuse = {}: must be at least 1 (1 = rebuild every solve)",
        spec.preconditionerReuse));
}

std::unique_ptr<PressureSolver> makeOne(const SolverSpec& spec) {
  if (spec.method == "direct") return makeEigenDirectSolver(spec);
  return makeBelosPressureSolver(spec);
}

}  // namespace

const std::vector<std::string>& solverMethodNames() {
  static const std::vector<std::string> names = {"CG", "GMRES", "BICGSTAB", "direct"};
  return names;
}

const std::vector<std::string>& preconditionerNames() {
  static const std::vector<std::string> names = {"none",  "jacobi", "sgs",  "chebyshev",
                                                 "ilut", "riluk",  "muelu"};
  return names;
}

std::string canonicalMethod(const std::string& name, const char* field) {
  return match(name, solverMethodNames(), field);
}

std::string canonicalPreconditioner(const std::string& name, const char* field) {
  return match(name, preconditionerNames(), field);
}

std::string canonicalOnFailure(const std::string& name) {
  return match(name, kOnFailureNames, "solver.on_failure");
}

std::unique_ptr<PressureSolver> makePressureSolver(const SolverSpec& spec) {
  // both names at once, each with where it was written and a suggestion
  std::string problems;
  for (const std::string& p : {mismatch(spec.method, solverMethodNames(), "solver.method", spec.methodWhere),
                               mismatch(spec.preconditioner, preconditionerNames(), "solver.preconditioner",
                                        spec.preconditionerWhere)})
    if (!p.empty()) problems += (problems.empty() ? "" : "\n") + p;
  if (!problems.empty()) throw std::invalid_argument(problems);
  SolverSpec primary = spec;
  primary.method = canonicalMethod(spec.method);
  primary.preconditioner = canonicalPreconditioner(spec.preconditioner);
  primary.onFailure = canonicalOnFailure(spec.onFailure);
  checkNumbers(primary);
  if (primary.onFailure == "error") return makeOne(primary);

  SolverSpec fallback = primary;
  fallback.method = canonicalMethod(spec.fallbackMethod, "solver.fallback_method");
  fallback.preconditioner =
      canonicalPreconditioner(spec.fallbackPreconditioner, "solver.fallback_preconditioner");
  // The pass-through lists belong to the primary method and preconditioner.
  if (fallback.method != primary.method) fallback.belos = {};
  if (fallback.preconditioner != primary.preconditioner) fallback.preconditionerParams = {};
  fallback.preconditionerReuse = 1;  // the fallback runs rarely: always a fresh preconditioner
  return std::make_unique<FallbackSolver>(makeOne(primary), makeOne(fallback));
}

std::string solverLibraryVersions() {
  return fmt::format("{}, {}", trilinosVersion(), eigenVersion());
}

}  // namespace fipsph

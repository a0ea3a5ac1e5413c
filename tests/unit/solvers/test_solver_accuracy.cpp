// Every valid method x preconditioner pair against the direct (Eigen) solution of the SPH PPE.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <string>
#include <vector>

#include "solvers/pressure_solver.hpp"
#include "tests/support/sph_ppe_fixture.hpp"

using namespace fipsph;
using fipsph::test::Reference;

namespace {

constexpr double kTolerance = 1e-8;

SolverSpec spec(const std::string& method, const std::string& preconditioner) {
  SolverSpec s;
  s.method = method;
  s.preconditioner = preconditioner;
  s.tolerance = kTolerance;
  s.maxIterations = 3000;
  s.warmStart = false;
  return s;
}

void checkAgainstDirect(const Reference& ref, const std::string& method,
                        const std::string& preconditioner) {
  INFO(method << " + " << preconditioner
              << (ref.system.symmetric ? " (symmetric)" : " (non-symmetric)"));
  auto solver = makePressureSolver(spec(method, preconditioner));
  std::vector<double> p(ref.system.numRows, 0.0);
  const SolveStats stats = solver->solve(ref.system, p);
  INFO(stats.message);
  INFO("iterations " << stats.iterations << ", residual " << stats.relativeResidual);
  REQUIRE(stats.converged);
  CHECK_FALSE(stats.usedFallback);
  // The reported residual is the recomputed one: it matches an independent evaluation.
  const double residual = relativeResidual(ref.system, p);
  CHECK(stats.relativeResidual == Approx(residual).epsilon(1e-6));
  CHECK(residual <= 10.0 * kTolerance);
  CHECK(stats.iterations >= 1);
  CHECK(stats.iterations <= 3000);
  const double bound = test::errorBound(ref, residual);
  const double error = test::relativeDifference(p, ref.exact);
  INFO("error " << error << ", bound " << bound);
  CHECK(error <= bound);
}

}  // namespace

TEST_CASE("the SPH test matrices have the intended structure", "[solvers]") {
  const Reference& sym = test::symmetricReference();
  const Reference& nonsym = test::nonSymmetricReference();
  CHECK(sym.system.numRows == 56 * 56);
  // ~21 nonzeros per fluid row (20 lattice neighbours within 2.4 d, plus the diagonal).
  const double perRow = static_cast<double>(sym.system.nonZeros()) / sym.system.numRows;
  CHECK(perRow > 18.0);
  CHECK(perRow < 22.0);
  // Condition number kappa = ||A|| / sigma_min is O(1e4) here, so 1e-8 asks for a residual
  // well above round-off and the error bound stays far below 1.
  CHECK(sym.sigmaMin > 0.0);
  CHECK(test::errorBound(sym, kTolerance) < 1e-2);
  CHECK(test::errorBound(nonsym, kTolerance) < 1e-2);
}

TEST_CASE("CG with every symmetric preconditioner matches the direct solution", "[solvers]") {
  for (const std::string prec : {"none", "jacobi", "sgs", "chebyshev", "riluk", "muelu"})
    checkAgainstDirect(test::symmetricReference(), "CG", prec);
}

TEST_CASE("GMRES with every preconditioner matches the direct solution", "[solvers]") {
  for (const auto& prec : preconditionerNames()) {
    checkAgainstDirect(test::symmetricReference(), "GMRES", prec);
    checkAgainstDirect(test::nonSymmetricReference(), "GMRES", prec);
  }
}

TEST_CASE("BiCGStab with every preconditioner matches the direct solution", "[solvers]") {
  for (const auto& prec : preconditionerNames()) {
    checkAgainstDirect(test::symmetricReference(), "BICGSTAB", prec);
    checkAgainstDirect(test::nonSymmetricReference(), "BICGSTAB", prec);
  }
}

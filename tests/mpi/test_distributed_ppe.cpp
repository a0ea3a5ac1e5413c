// The PPE solvers on a system distributed over MPI ranks (the PPE part): each rank
// holds its owned rows with global ids (PressureSystem::rowGlobal) and its halo columns
// (haloGlobal); the Belos solver builds the row and column maps and the Import from them.
// Run under `mpiexec -np 2` (tests/CMakeLists.txt). Reference: the single-rank direct
// solution of the same system (tests/support/sph_ppe_fixture.hpp), with the a-posteriori
// error bound ||x - x*|| / ||x*|| <= residual ||b|| / (sigma_min ||x*||).
#include <catch2/catch.hpp>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "solvers/pressure_solver.hpp"
#include "tests/support/distributed_ppe.hpp"
#include "tests/support/sph_ppe_fixture.hpp"

using namespace fipsph;
using fipsph::test::gather;
using fipsph::test::localPart;
using fipsph::test::stripOwners;

namespace {

// The solvers start MPI (and Kokkos) on first use and finish them at exit: this test lets
// them, instead of a main of its own.
void startMpi() {
  int on = 0;
  MPI_Initialized(&on);
  if (!on) (void)makePressureSolver(SolverSpec{});
}

int rank() {
  startMpi();
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int ranks() {
  startMpi();
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

int sumOverRanks(int v) {
  int s = 0;
  MPI_Allreduce(&v, &s, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return s;
}

}  // namespace

TEST_CASE("distributed PPE: Belos solvers on 2 ranks meet the tolerance and the direct solution",
          "[mpi][solver]") {
  REQUIRE(ranks() >= 2);
  struct Case {
    const char* method;
    const char* preconditioner;
    bool symmetric;
  };
  const Case c = GENERATE(Case{"BICGSTAB", "muelu", false}, Case{"CG", "muelu", true}, Case{"BICGSTAB", "riluk", false},
                          Case{"GMRES", "jacobi", false}, Case{"CG", "chebyshev", true});
  INFO(c.method << " + " << c.preconditioner << " on " << ranks() << " ranks");
  const test::Reference& ref = c.symmetric ? test::symmetricReference() : test::nonSymmetricReference();
  const PressureSystem& g = ref.system;
  const auto owner = stripOwners(g, ranks());
  const PressureSystem part = localPart(g, owner, rank());
  REQUIRE(sumOverRanks(part.numRows) == g.numRows);
  CHECK(!part.haloGlobal.empty());  // the strips couple: every rank needs values it does not own

  SolverSpec spec;
  spec.method = c.method;
  spec.preconditioner = c.preconditioner;
  spec.tolerance = 1e-8;
  auto solver = makePressureSolver(spec);
  std::vector<double> x(static_cast<std::size_t>(part.numRows), 0.0);
  const SolveStats st = solver->solve(part, x);
  INFO("iterations " << st.iterations << ", residual " << st.relativeResidual << " " << st.message);
  REQUIRE(st.converged);
  CHECK(sumOverRanks(st.iterations) == ranks() * st.iterations);  // one solve, the same count everywhere
  const std::vector<double> full = gather(part, x, g.numRows);
  const double residual = relativeResidual(g, full);  // of the whole system, on one rank's copy
  CHECK(residual <= 10.0 * spec.tolerance);
  CHECK(std::abs(residual - st.relativeResidual) <= 1e-3 * spec.tolerance);  // the solver's global residual is this one
  CHECK(test::relativeDifference(full, ref.exact) <= test::errorBound(ref, residual));
}

TEST_CASE("distributed PPE: a kept MueLu hierarchy is reused on 2 ranks", "[mpi][solver]") {
  const test::Reference& ref = test::nonSymmetricReference();
  const auto owner = stripOwners(ref.system, ranks());
  PressureSystem part = localPart(ref.system, owner, rank());
  SolverSpec spec;  // BiCGStab + MueLu, rebuilt every 5 solves
  auto solver = makePressureSolver(spec);
  std::vector<double> x(static_cast<std::size_t>(part.numRows), 0.0);
  REQUIRE(solver->solve(part, x).converged);
  for (double& v : part.val) v *= 1.01;  // the next step: same pattern, slightly other values
  std::fill(x.begin(), x.end(), 0.0);
  const SolveStats second = solver->solve(part, x);
  REQUIRE(second.converged);
  const SolverState state = solver->saveState();
  REQUIRE(state.integers.size() == 9);
  CHECK(state.integers[1] == 1);  // a preconditioner is kept
  CHECK(state.integers[5] == 2);  // used by both solves: the second did not rebuild it
  const std::vector<double> full = gather(part, x, ref.system.numRows);
  PressureSystem scaled = ref.system;
  for (double& v : scaled.val) v *= 1.01;
  CHECK(relativeResidual(scaled, full) <= 10.0 * spec.tolerance);
}

// A system without global row ids is this rank's alone (the one-rank reference of a test on
// several ranks, an ensemble of one-rank runs under mpirun): each rank solves all of it, the
// same iterations and answer on every rank, whatever the others do (rank 0 solves it twice).
TEST_CASE("distributed PPE: a system without global row ids is solved by each rank alone", "[mpi][solver]") {
  const PressureSystem& g = test::symmetricReference().system;
  SolverSpec spec;
  auto solver = makePressureSolver(spec);
  std::vector<double> x(static_cast<std::size_t>(g.numRows), 0.0);
  SolveStats st = solver->solve(g, x);
  if (rank() == 0) {
    std::fill(x.begin(), x.end(), 0.0);
    auto second = makePressureSolver(spec);
    st = second->solve(g, x);
  }
  REQUIRE(st.converged);
  CHECK(relativeResidual(g, x) <= 10.0 * spec.tolerance);
  CHECK(sumOverRanks(st.iterations) == ranks() * st.iterations);
}

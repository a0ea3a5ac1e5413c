// fipsph_solver_bench: timing of the PPE solvers on the SPH test matrix
// (tests/support/sph_ppe_fixture.hpp). Produces the tables of docs/solvers.md:
//   build/experiments/fipsph_solver_bench
// FIPSPH_BENCH_SIZES=128,512 (lattice side; default 128 and 512, i.e. 16k and 262k unknowns).
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "solvers/pressure_solver.hpp"
#include "tests/support/sph_ppe_fixture.hpp"

using namespace fipsph;

namespace {

std::vector<int> benchSides() {
  std::vector<int> sides;
  const char* env = std::getenv("FIPSPH_BENCH_SIZES");
  std::stringstream in(env ? env : "128,512");
  std::string item;
  while (std::getline(in, item, ',')) sides.push_back(std::stoi(item));
  return sides;
}

SolverSpec spec(const std::string& method, const std::string& preconditioner) {
  SolverSpec s;
  s.method = method;
  s.preconditioner = preconditioner;
  s.tolerance = 1e-8;
  s.maxIterations = 5000;
  s.warmStart = false;
  return s;
}

}  // namespace

int main() {
  fmt::print("{}\n", solverLibraryVersions());
  for (const int side : benchSides()) {
    test::LatticePpe lattice;
    lattice.nx = lattice.ny = side;
    const PressureSystem system = test::makeSphPpe(lattice);
    const double n = system.numRows;
    const double nnz = static_cast<double>(system.nonZeros());
    fmt::print("\n## {} unknowns, {} nonzeros ({:.1f} per row)\n\n", system.numRows,
               system.nonZeros(), nnz / n);

    // Matrix construction (CrsMatrix from the CSR + vector copies): the setup time of an
    // unpreconditioned solve stopped after one iteration. First call = fresh buffers.
    {
      SolverSpec s = spec("CG", "none");
      s.maxIterations = 1;
      auto solver = makePressureSolver(s);
      std::vector<double> p(system.numRows, 0.0);
      std::vector<double> times;
      for (int k = 0; k < 6; ++k) times.push_back(solver->solve(system, p).setupSeconds);
      const double first = times.front();
      std::sort(times.begin() + 1, times.end());
      const double median = times[3];
      fmt::print("matrix construction: first {:.2f} ms ({:.1f} ns/nonzero), then median {:.2f} "
                 "ms ({:.2f} ns/nonzero)\n\n",
                 1e3 * first, 1e9 * first / nnz, 1e3 * median, 1e9 * median / nnz);
    }

    fmt::print("| method + preconditioner | iterations | setup [s] | solve [s] "
               "| setup [us/unknown] | solve [us/unknown] | residual |\n"
               "|---|---|---|---|---|---|---|\n");
    for (const auto& [method, prec] :
         {std::pair{"CG", "jacobi"}, std::pair{"CG", "sgs"}, std::pair{"CG", "muelu"},
          std::pair{"GMRES", "riluk"}, std::pair{"GMRES", "muelu"}, std::pair{"BICGSTAB", "muelu"},
          std::pair{"BICGSTAB", "riluk"}, std::pair{"CG", "chebyshev"}}) {
      auto solver = makePressureSolver(spec(method, prec));
      std::vector<double> p(system.numRows, 0.0);
      solver->solve(system, p);  // first solve: fresh buffers (first touch)
      std::fill(p.begin(), p.end(), 0.0);
      const SolveStats st = solver->solve(system, p);  // steady state: what a run step costs
      fmt::print("| {} + {} | {} | {:.3f} | {:.3f} | {:.2f} | {:.2f} | {:.1e}{} |\n", method,
                 prec, st.iterations, st.setupSeconds, st.solveSeconds,
                 1e6 * st.setupSeconds / n, 1e6 * st.solveSeconds / n, st.relativeResidual,
                 st.converged ? "" : " NOT CONVERGED");
    }

    // Warm start and preconditioner reuse across a step in which particles move 0.05 d.
    test::LatticePpe moved = lattice;
    moved.move = 0.05;
    const PressureSystem next = test::makeSphPpe(moved);
    fmt::print("\nstep 2 (particles moved 0.05 d), CG + muelu, after solving step 1:\n\n"
               "| variant | iterations | setup [s] | solve [s] |\n|---|---|---|---|\n");
    struct Variant {
      const char* name;
      bool warm;
      int reuse;
      const char* reuseType;
    };
    for (const Variant v : {Variant{"cold start, rebuilt", false, 1, nullptr},
                            Variant{"warm start, rebuilt", true, 1, nullptr},
                            Variant{"warm start, stale hierarchy (reuse 2)", true, 2, nullptr},
                            Variant{"warm start, reuse: type tP (reuse 2)", true, 2, "tP"}}) {
      SolverSpec s = spec("CG", "muelu");
      s.warmStart = v.warm;
      s.preconditionerReuse = v.reuse;
      if (v.reuseType)
        s.preconditionerParams.set("reuse: type", ParamValue{std::string(v.reuseType)});
      auto solver = makePressureSolver(s);
      std::vector<double> p(system.numRows, 0.0);
      solver->solve(next, p);  // touch both buffer slots once so timings are steady
      solver->solve(system, p);
      std::fill(p.begin(), p.end(), 0.0);
      solver->solve(system, p);  // step 1 (a rebuild step in every variant)
      const SolveStats st = solver->solve(next, p);
      fmt::print("| {} | {} | {:.3f} | {:.3f} |\n", v.name, st.iterations, st.setupSeconds,
                 st.solveSeconds);
    }
  }
  return 0;
}

// Warm start, failure reporting, fallback, names, parameter pass-through, preconditioner reuse
// and edge cases of the PPE solvers.
#include <catch2/catch.hpp>

#include <regex>
#include <string>
#include <vector>

#include "solvers/pressure_solver.hpp"
#include "tests/support/sph_ppe_fixture.hpp"

using namespace fipsph;
using fipsph::test::Reference;
using Catch::Matchers::Contains;

namespace {

SolverSpec spec(const std::string& method, const std::string& preconditioner) {
  SolverSpec s;
  s.method = method;
  s.preconditioner = preconditioner;
  s.tolerance = 1e-8;
  s.maxIterations = 2000;
  return s;
}

// Solves and checks the result against the direct solution with the derived error bound.
SolveStats solveAndCheck(PressureSolver& solver, const Reference& ref, std::vector<double>& p) {
  const SolveStats stats = solver.solve(ref.system, p);
  INFO(solver.describe() << ": " << stats.message);
  REQUIRE(stats.converged);
  const double residual = relativeResidual(ref.system, p);
  CHECK(residual <= 1e-7);
  CHECK(test::relativeDifference(p, ref.exact) <= test::errorBound(ref, residual));
  return stats;
}

void requireInvalid(const SolverSpec& s, const std::vector<std::string>& fragments) {
  try {
    auto solver = makePressureSolver(s);
    FAIL("makePressureSolver accepted an invalid spec");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    INFO(what);
    for (const auto& f : fragments) CHECK_THAT(what, Contains(f));
  }
}

}  // namespace

TEST_CASE("asymmetry and relativeResidual on the CSR system", "[solvers]") {
  const Reference& sym = test::symmetricReference();
  const Reference& nonsym = test::nonSymmetricReference();
  // The symmetric assembly uses the same r_ij for (i, j) and (j, i): exactly symmetric.
  CHECK(asymmetry(sym.system) == 0.0);
  // 1/rho row scaling and the c dp/dx term (c d = 0.5) make it clearly non-symmetric.
  CHECK(asymmetry(nonsym.system) > 1e-2);
  // x = 0 leaves the whole of b: relative residual exactly 1.
  CHECK(relativeResidual(sym.system, std::vector<double>(sym.system.numRows, 0.0)) == 1.0);
  // The oracle's residual is round-off times the condition number (kappa ~ 1e4).
  CHECK(sym.directResidual < 1e-10);
  CHECK(nonsym.directResidual < 1e-10);

  // A 2 x 2 check by hand: A = [[2, 1], [0, 3]], b = (3, 3), x = (1, 1) is exact;
  // asymmetry = |1 - 0| / 3.
  PressureSystem tiny;
  tiny.numRows = 2;
  tiny.rowPtr = {0, 2, 3};
  tiny.col = {0, 1, 1};
  tiny.val = {2.0, 1.0, 3.0};
  tiny.rhs = {3.0, 3.0};
  CHECK(asymmetry(tiny) == Approx(1.0 / 3.0));
  CHECK(relativeResidual(tiny, std::vector<double>{1.0, 1.0}) == 0.0);
  // x = (0, 1): r = (2, 0), ||r|| / ||b|| = 2 / sqrt(18).
  CHECK(relativeResidual(tiny, std::vector<double>{0.0, 1.0}) == Approx(2.0 / std::sqrt(18.0)));
  CHECK_THROWS_AS(relativeResidual(tiny, std::vector<double>{1.0}), std::invalid_argument);
}

TEST_CASE("a warm start from the exact solution takes 0 or 1 iterations", "[solvers]") {
  const Reference& sym = test::symmetricReference();
  const Reference& nonsym = test::nonSymmetricReference();
  for (const auto& [method, prec, ref] :
       {std::tuple{"CG", "muelu", &sym}, std::tuple{"CG", "jacobi", &sym},
        std::tuple{"GMRES", "riluk", &nonsym}, std::tuple{"BICGSTAB", "muelu", &nonsym}}) {
    INFO(method << " + " << prec);
    auto solver = makePressureSolver(spec(method, prec));
    std::vector<double> p = ref->exact;
    const SolveStats warm = solver->solve(ref->system, p);
    CHECK(warm.converged);
    CHECK(warm.iterations <= 1);
    CHECK(test::relativeDifference(p, ref->exact) <=
          test::errorBound(*ref, warm.relativeResidual));

    // warm_start: false ignores the guess and needs real iterations.
    SolverSpec cold = spec(method, prec);
    cold.warmStart = false;
    p = ref->exact;
    const SolveStats fromZero = makePressureSolver(cold)->solve(ref->system, p);
    CHECK(fromZero.converged);
    CHECK(fromZero.iterations > 5);
  }
}

TEST_CASE("non-convergence is reported and never silent", "[solvers]") {
  const Reference& ref = test::symmetricReference();
  SolverSpec s = spec("CG", "jacobi");
  s.maxIterations = 2;
  s.warmStart = false;
  std::vector<double> p(ref.system.numRows, 0.0);
  const SolveStats stats = makePressureSolver(s)->solve(ref.system, p);
  CHECK_FALSE(stats.converged);
  CHECK_FALSE(stats.usedFallback);
  CHECK(stats.iterations == 2);
  // CG + Jacobi reduces the residual only modestly in 2 iterations on a kappa ~ 1e4 matrix.
  CHECK(stats.relativeResidual > 1e-3);
  CHECK(stats.relativeResidual == Approx(relativeResidual(ref.system, p)).epsilon(1e-6));
  CHECK_THAT(stats.message, Contains("CG") && Contains("jacobi") && Contains("2 iterations") &&
                                Contains("residual"));
}

TEST_CASE("on_failure: fallback retries once with the fallback method", "[solvers]") {
  const Reference& ref = test::symmetricReference();
  SECTION("a Krylov fallback") {
    // Unpreconditioned CG needs ~220 iterations here; CG + MueLu ~17.
    SolverSpec s = spec("CG", "none");
    s.maxIterations = 60;
    s.onFailure = "fallback";
    s.fallbackMethod = "cg";
    s.fallbackPreconditioner = "MueLu";
    auto solver = makePressureSolver(s);
    std::vector<double> p(ref.system.numRows, 0.0);
    const SolveStats stats = solveAndCheck(*solver, ref, p);
    CHECK(stats.usedFallback);
    CHECK(stats.iterations > 60);  // both attempts are counted
    CHECK_THAT(stats.message, Contains("fallback") && Contains("none"));
  }
  SECTION("a direct fallback") {
    SolverSpec s = spec("GMRES", "jacobi");
    s.maxIterations = 2;
    s.onFailure = "fallback";
    s.fallbackMethod = "direct";
    auto solver = makePressureSolver(s);
    std::vector<double> p(ref.system.numRows, 0.0);
    const SolveStats stats = solveAndCheck(*solver, ref, p);
    CHECK(stats.usedFallback);
  }
  SECTION("no fallback when the primary converges") {
    SolverSpec s = spec("CG", "muelu");
    s.onFailure = "fallback";
    auto solver = makePressureSolver(s);
    std::vector<double> p(ref.system.numRows, 0.0);
    CHECK_FALSE(solveAndCheck(*solver, ref, p).usedFallback);
  }
  SECTION("both failing is reported") {
    SolverSpec s = spec("CG", "none");
    s.maxIterations = 2;
    s.onFailure = "fallback";
    std::vector<double> p(ref.system.numRows, 0.0);
    const SolveStats stats = makePressureSolver(s)->solve(ref.system, p);
    CHECK_FALSE(stats.converged);
    CHECK(stats.usedFallback);
    CHECK_THAT(stats.message, Contains("GMRES") && Contains("muelu") && Contains("also failed"));
  }
}

TEST_CASE("unknown names throw naming the field and the value and the choices", "[solvers]") {
  SolverSpec s = spec("PCG", "jacobi");
  requireInvalid(s, {"solver.method", "PCG", "CG, GMRES, BICGSTAB, direct"});
  s = spec("CG", "amg");
  requireInvalid(s, {"solver.preconditioner", "amg", "muelu"});
  s = spec("CG", "jacobi");
  s.onFailure = "retry";
  requireInvalid(s, {"solver.on_failure", "retry", "error, fallback"});
  s.onFailure = "fallback";
  s.fallbackMethod = "minres";
  requireInvalid(s, {"solver.fallback_method", "minres"});
  s.fallbackMethod = "GMRES";
  s.fallbackPreconditioner = "ilu";
  requireInvalid(s, {"solver.fallback_preconditioner", "ilu"});
  s = spec("CG", "jacobi");
  s.maxIterations = 0;
  requireInvalid(s, {"solver.max_iterations", "0"});
  s = spec("CG", "jacobi");
  s.preconditionerReuse = 0;
  requireInvalid(s, {"solver.preconditioner_reuse"});
  s = spec("direct", "none");
  s.tolerance = 0.0;
  requireInvalid(s, {"solver.tolerance"});
  // Matching is case-insensitive.
  CHECK_NOTHROW(makePressureSolver(spec("BiCGStab", "SGS")));
  CHECK_NOTHROW(makePressureSolver(spec("gmres", "RILUK")));
  CHECK_NOTHROW(makePressureSolver(spec("Direct", "none")));
}

TEST_CASE("belos and preconditioner_params are passed through", "[solvers]") {
  const Reference& ref = test::symmetricReference();
  std::vector<double> p(ref.system.numRows, 0.0);

  SECTION("more relaxation sweeps mean fewer CG iterations") {
    SolverSpec one = spec("CG", "sgs");
    one.warmStart = false;
    SolverSpec three = one;
    three.preconditionerParams.set("relaxation: sweeps", ParamValue{3LL});
    // An integer for a double parameter is accepted (YAML `1` for 1.0).
    three.preconditionerParams.set("relaxation: damping factor", ParamValue{1LL});
    const int itOne = solveAndCheck(*makePressureSolver(one), ref, p).iterations;
    std::fill(p.begin(), p.end(), 0.0);
    const int itThree = solveAndCheck(*makePressureSolver(three), ref, p).iterations;
    // SGS sweeps compound: 3 sweeps approximate A^-1 better than 1 (fewer, costlier iterations).
    CHECK(itThree < itOne);
  }
  SECTION("nested MueLu lists") {
    SolverSpec s = spec("CG", "muelu");
    ParamList smoother;
    smoother.set("chebyshev: degree", ParamValue{3LL});
    s.preconditionerParams.set("smoother: params", ParamValue{smoother});
    s.preconditionerParams.set("coarse: max size", ParamValue{200LL});
    solveAndCheck(*makePressureSolver(s), ref, p);
  }
  SECTION("a Belos restart length") {
    // GMRES(20) + Jacobi restarts often, but Maximum Iterations, not the restart count, ends it.
    SolverSpec s = spec("GMRES", "sgs");
    s.belos.set("Num Blocks", ParamValue{20LL});
    s.maxIterations = 3000;
    solveAndCheck(*makePressureSolver(s), ref, p);
  }
  SECTION("a wrongly typed parameter is refused when the solver is built, before any solve") {
    // (so `fipsph validate` reports it; it used to surface in the first solve of the run)
    SolverSpec s = spec("CG", "jacobi");
    s.preconditionerParams.set("relaxation: sweeps", ParamValue{std::string("two")});
    CHECK_THROWS_WITH(makePressureSolver(s),
                      Contains("solver.preconditioner_params.relaxation: sweeps: Ifpack2 takes an integer here"));
  }
}

namespace {
// The same system with its unknowns in reverse order, marked as a new layout.
Reference withRowsReversed(const Reference& from) {
  Reference reversed = from;
  const PressureSystem& a = from.system;
  PressureSystem& r = reversed.system;
  const std::int32_t n = a.numRows;
  r.rowPtr.assign(1, 0);
  r.col.clear();
  r.val.clear();
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int32_t src = n - 1 - i;
    for (std::int64_t k = a.rowPtr[src + 1] - 1; k >= a.rowPtr[src]; --k) {  // columns stay sorted
      r.col.push_back(n - 1 - a.col[k]);
      r.val.push_back(a.val[k]);
    }
    r.rowPtr.push_back(static_cast<std::int64_t>(r.col.size()));
    r.rhs[i] = a.rhs[src];
    r.guess[i] = a.guess[src];
    r.coordX[i] = a.coordX[src];
    r.coordY[i] = a.coordY[src];
    reversed.exact[i] = from.exact[src];
  }
  r.layout = a.layout + 1;
  return reversed;
}
}  // namespace

TEST_CASE("a reused preconditioner still solves the next step's matrix", "[solvers]") {
  // Step 2: every particle moved by up to 0.05 d (neighbour lists change); same row count.
  test::LatticePpe next;
  next.move = 0.05;
  const Reference step2 = test::makeReference(next);
  const Reference& step1 = test::symmetricReference();
  REQUIRE(step2.system.numRows == step1.system.numRows);
  REQUIRE(step2.system.nonZeros() != step1.system.nonZeros());

  struct Case {
    const char* method;
    const char* prec;
    // MueLu "reuse: type"; nullptr = keep the old hierarchy. tP refreshes the hierarchy for the
    // new matrix; RP cannot (the coarse pattern changed) and falls back to a rebuild.
    const char* reuseType;
  };
  for (const Case c : {Case{"CG", "sgs", nullptr}, Case{"CG", "chebyshev", nullptr},
                       Case{"CG", "riluk", nullptr}, Case{"CG", "muelu", nullptr},
                       Case{"CG", "muelu", "tP"}, Case{"CG", "muelu", "RP"},
                       Case{"BICGSTAB", "ilut", nullptr}}) {
    INFO(c.method << " + " << c.prec << (c.reuseType ? " reuse: type " : "")
                  << (c.reuseType ? c.reuseType : ""));
    SolverSpec s = spec(c.method, c.prec);
    s.preconditionerReuse = 3;
    if (c.reuseType)
      s.preconditionerParams.set("reuse: type", ParamValue{std::string(c.reuseType)});
    auto solver = makePressureSolver(s);
    std::vector<double> p(step1.system.numRows, 0.0);
    solveAndCheck(*solver, step1, p);  // builds
    // Warm start from step 1's pressure, as in a run.
    solveAndCheck(*solver, step2, p);  // reuses (the matrix changed underneath)
    solveAndCheck(*solver, step1, p);  // reuses again (a third matrix after two)
    solveAndCheck(*solver, step2, p);  // rebuilds (every 3 solves)
  }

  SECTION("a changed layout (rows renumbered) forces a rebuild") {
    // The same matrix with its unknowns in reverse order: a preconditioner built for step 1
    // would apply to the wrong unknowns. With a new layout the reusing solver must do exactly
    // what a fresh one does.
    const Reference reversed = withRowsReversed(step1);
    const PressureSystem& r = reversed.system;
    const std::int32_t n = r.numRows;
    SolverSpec s = spec("CG", "muelu");
    s.preconditionerReuse = 100;
    auto reusing = makePressureSolver(s);
    std::vector<double> p(n, 0.0);
    solveAndCheck(*reusing, step1, p);
    std::vector<double> q(n, 0.0), fresh(n, 0.0);
    const SolveStats viaReuse = reusing->solve(r, q);
    const SolveStats viaFresh = makePressureSolver(s)->solve(r, fresh);
    CHECK(viaReuse.converged);
    CHECK(viaReuse.iterations == viaFresh.iterations);
  }

  SECTION("a changed row count forces a rebuild") {
    SolverSpec s = spec("CG", "muelu");
    s.preconditionerReuse = 100;
    auto solver = makePressureSolver(s);
    std::vector<double> p(step1.system.numRows, 0.0);
    solveAndCheck(*solver, step1, p);
    test::LatticePpe smaller;
    smaller.nx = 40;
    smaller.ny = 50;
    const Reference other = test::makeReference(smaller);
    p.assign(other.system.numRows, 0.0);
    solveAndCheck(*solver, other, p);
    p.assign(step1.system.numRows, 0.0);
    solveAndCheck(*solver, step1, p);
  }
}

TEST_CASE("a MueLu hierarchy from the kept parameter interpreter is a fresh one's", "[solvers]") {
  // The solver keeps MueLu's parameter interpreter between rebuilds (solvers/trilinos/
  // muelu_setup.hpp) and makes it again when the list changes (the one-sided couplings of FIP
  // rows switch the smoother). Every rebuild must solve bit for bit as a fresh solver does,
  // also after a smaller system whose hierarchy had fewer levels (MueLu's interpreter caps
  // its levels at its last set-up's unless told otherwise).
  test::LatticePpe small;
  small.nx = 12;
  small.ny = 12;
  const Reference tiny = test::makeReference(small);
  test::LatticePpe next;
  next.move = 0.05;
  const Reference step2 = test::makeReference(next);
  const Reference& step1 = test::symmetricReference();
  Reference oneSided = step2;
  oneSided.system.oneSidedCouplings = true;  // the same matrix, the other MueLu list
  for (const char* method : {"CG", "BICGSTAB"}) {
    INFO(method << " + muelu, rebuilt every solve");
    SolverSpec s = spec(method, "muelu");
    s.preconditionerReuse = 1;
    auto kept = makePressureSolver(s);
    for (const Reference* ref : std::vector<const Reference*>{&tiny, &step1, &step2, &step1, &oneSided, &step1}) {
      std::vector<double> viaKept(ref->system.numRows, 0.0), viaFresh(ref->system.numRows, 0.0);
      const SolveStats a = kept->solve(ref->system, viaKept);
      const SolveStats b = makePressureSolver(s)->solve(ref->system, viaFresh);
      REQUIRE(a.converged);
      CHECK(a.iterations == b.iterations);
      CHECK(viaKept == viaFresh);
    }
  }
}

TEST_CASE("MueLu gets the system's coordinates that repartitioning needs", "[solvers]") {
  // MueLu's repartitioning asks level 0 for "Coordinates" and throws without them
  // (docs/solvers.md, "Coordinates"). The kept-interpreter builder must hand them on as MueLu's own
  // entry point does, in level 0's user data; measured: handed on at the top level of the list
  // they were silently not found, and a two-rank Koshizuka & Oka dam-break run with
  // repartitioning broke in its first solve.
  const Reference& ref = test::symmetricReference();
  REQUIRE(ref.system.coordX.size() == static_cast<std::size_t>(ref.system.numRows));
  SolverSpec s = spec("CG", "muelu");
  s.preconditionerParams.set("repartition: enable", ParamValue{true});
  auto solver = makePressureSolver(s);
  std::vector<double> p(ref.system.numRows, 0.0);
  solveAndCheck(*solver, ref, p);
}

TEST_CASE("edge cases: no rows or zero right-hand side or malformed CSR", "[solvers]") {
  for (const std::string method : {"CG", "direct"}) {
    INFO(method);
    auto solver = makePressureSolver(spec(method, "muelu"));
    PressureSystem empty;
    empty.clear();
    std::vector<double> none;
    const SolveStats stats = solver->solve(empty, none);
    CHECK(stats.converged);
    CHECK(stats.iterations == 0);

    // b = 0 with a regular A: p = 0 exactly, whatever the guess.
    PressureSystem zero = test::symmetricReference().system;
    std::fill(zero.rhs.begin(), zero.rhs.end(), 0.0);
    std::vector<double> p(zero.numRows, 1.0);
    const SolveStats z = solver->solve(zero, p);
    CHECK(z.converged);
    CHECK(z.iterations == 0);
    CHECK(test::norm2(p) == 0.0);
  }
  PressureSystem bad = test::symmetricReference().system;
  std::swap(bad.col[bad.rowPtr[0]], bad.col[bad.rowPtr[0] + 1]);  // unsorted row 0
  std::vector<double> p(bad.numRows, 0.0);
  try {
    makePressureSolver(spec("CG", "jacobi"))->solve(bad, p);
    FAIL("an unsorted row was accepted");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(std::string(e.what()), Contains("row 0") && Contains("sorted"));
  }
}

TEST_CASE("library versions come from the version macros", "[solvers]") {
  const std::string v = solverLibraryVersions();
  INFO(v);
  const std::regex format(R"(Trilinos 1[0-9]\.[0-9]+\.[0-9]+, Eigen 3\.[0-9]+\.[0-9]+)");
  CHECK(std::regex_match(v, format));
}

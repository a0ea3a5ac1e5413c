// The exact projection (scheme.ppe: exact; docs/method.md section 17).
// References: (1) the treatment's gradient written as terms must be the gradient the corrector
// applies (linearity: the terms times any solution plus the offset equal pressureGradient of
// that solution, to round-off); (2) the PPE A = G^T (V/rho) G with source G^T V u*/dt makes
// u the kinetic-energy-orthogonal projection of u*, so the source is the gradient's exact
// adjoint and no u* gains kinetic energy in one projection with an exact solve (worst gain
// 1 to round-off); (3) where G is exact for linear p, a hydrostatic pressure solves A p = b.
// Particle sets as in test_projection_energy.cpp: disordered by up to 0.15 d.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/scene/scene_parser.hpp"
#include "tests/support/projection_operators.hpp"
#include "tests/support/regression_lock.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/stepper.hpp"
#include "tests/support/two_phase.hpp"

using namespace fipsph;

namespace {

// the blob of tests/support/two_phase.hpp with the exact projection
Scene blob(double rhoIn, const std::string& model) {
  Scene s = testing::blobInSquare(rhoIn, model);
  s.scheme.ppe = PpeType::Exact;
  return s;
}

// a tank with walls and dummies (Neumann neighbours, the gradient's offset), light fluid on top
Scene column(double rhoLight, const std::string& model) {
  Scene s = testing::twoPhaseColumn(0.05, 0.5, 0.6, rhoLight, model);
  s.solver.method = "direct";
  s.scheme.stabilisation = StabilisationType::None;
  s.scheme.ppe = PpeType::Exact;
  return s;
}

using Variant = testing::TreatmentVariant;
const Variant kVariants[] = {
    {"single_phase", nullptr, GradientType::CorrectedDifference},
    {"plain_multiphase", nullptr, GradientType::CorrectedDifference},
    {"plain_multiphase", "interface_coefficient=interface_aware", GradientType::CorrectedDifference},
    {"plain_multiphase", nullptr, GradientType::CorrectedAntisymmetric},
    {"plain_multiphase", nullptr, GradientType::CorrectedSymmetric},
    {"fip", nullptr, GradientType::CorrectedDifference},
    {"fip", "heavy_side=pair", GradientType::CorrectedDifference},
    {"fip", "isolated=direct", GradientType::CorrectedDifference},
    {"fip", nullptr, GradientType::CorrectedSymmetric},
};

}  // namespace

TEST_CASE("exact projection: the gradient terms are the gradient the corrector applies", "[projection]") {
  for (const Variant& v : kVariants) {
    for (const bool walls : {false, true}) {
      const Scene s = testing::withVariant(walls ? column(1.0, v.model) : blob(1.0, v.model), v);
      INFO(v.model << " " << (v.option ? v.option : "") << " gradient " << static_cast<int>(v.gradient)
                   << (walls ? " column" : " blob"));
      const IsphStepper st = testing::disorderedStepper(s, 3);
      const StepContext ctx = st.context();
      std::unique_ptr<InterfaceModel> model = makeInterfaceModel(s);
      model->prepare(ctx);
      PressureSystem sys;
      model->assemblePressureSystem(ctx, sys);
      PressureGradientTerms terms;
      REQUIRE(model->pressureGradientTerms(ctx, terms));
      std::mt19937 gen(11);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      std::vector<double> sol(static_cast<std::size_t>(sys.numRows));
      for (double& x : sol) x = 1e4 * u(gen);  // [Pa]
      const Index n = ctx.particles.size();
      std::vector<double> gx(n), gy(n), tx(terms.offsetX), ty(terms.offsetY);
      model->pressureGradient(ctx, sol, gx, gy);
      for (std::size_t t = 0; t < terms.size(); ++t) {
        tx[terms.particle[t]] += terms.cx[t] * sol[terms.col[t]];
        ty[terms.particle[t]] += terms.cy[t] * sol[terms.col[t]];
      }
      double diff = 0.0, scale = 0.0, offset = 0.0;
      for (Index i = 0; i < n; ++i) {
        diff = std::max(diff, std::hypot(gx[i] - tx[i], gy[i] - ty[i]));
        scale = std::max(scale, std::hypot(gx[i], gy[i]));
        offset = std::max(offset, std::hypot(terms.offsetX[i], terms.offsetY[i]));
      }
      CHECK(diff < 1e-12 * scale);
      CHECK(scale > 0.0);
      if (walls) CHECK(offset > 0.0);  // the dummies' wall-pressure differences are in the offset
    }
  }
}

TEST_CASE("exact projection: the source is the gradient's adjoint and no u* gains energy", "[projection]") {
  for (const double rhoIn : {1.0, 1000.0 / 1.1}) {
    for (const Variant& v : kVariants) {
      if (std::string(v.model) == "single_phase" && rhoIn == 1.0) continue;  // one fluid: the same case
      INFO(v.model << " " << (v.option ? v.option : "") << " gradient " << static_cast<int>(v.gradient)
                   << " inner density " << rhoIn);
      const Scene s = testing::withVariant(blob(rhoIn, v.model), v);
      const IsphStepper st = testing::disorderedStepper(s, 5);
      const testing::ProjectionEnergy e = testing::analyseProjection(testing::probeProjection(s, st));
      CHECK(e.adjointDefect < 1e-12);
      CHECK(e.worstGain < 1.0 + 1e-9);
      CHECK(e.dominance < 0.5 + 1e-9);  // 1/2 G^T M^-1 G is half of V A itself
    }
  }
}

TEST_CASE("exact projection: one projection of random velocities at 1:1000 keeps or loses energy", "[projection]") {
  for (const char* model : {"plain_multiphase", "fip"}) {
    INFO(model);
    const Scene s = blob(1.0, model);
    double ke0 = 0.0;
    IsphStepper st = testing::makeStepper(s, [&](Particles& P) {
      std::mt19937 gen(9);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (Index i = 0; i < P.size(); ++i)
        if (P.kind[i] == Kind::Fluid) {
          P.x[i] += 0.15 * s.d * u(gen);
          P.y[i] += 0.15 * s.d * u(gen);
          const double a = P.phase[i] == 1 ? 0.1 : 0.01;  // [m/s]: the light-to-heavy pump's case
          P.u[i] = a * u(gen);
          P.v[i] = a * u(gen);
          ke0 += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.v[i] * P.v[i]);
        }
    });
    REQUIRE(st.step().solve.converged);
    double ke = 0.0;
    const Particles& Q = st.particles();
    for (Index i = 0; i < Q.size(); ++i)
      if (Q.kind[i] == Kind::Fluid) ke += 0.5 * Q.m[i] * (Q.u[i] * Q.u[i] + Q.v[i] * Q.v[i]);
    CHECK(ke <= ke0 * (1.0 + 1e-12));
    CHECK(ke < ke0);  // a random field is not divergence-free: the projection removes some
  }
}

TEST_CASE("exact projection: a hydrostatic lattice column is in the range of the consistent gradient", "[projection]") {
  // with the corrected difference gradient a layered hydrostatic p gives G p + o = M g on
  // every fluid particle, so the exact projection keeps the column at rest
  for (const double rhoLight : {1.0, 10.0, 900.0}) {
    for (const char* model : {"fip", "plain_multiphase"}) {
      INFO(model << " light density " << rhoLight);
      Scene s = column(rhoLight, model);
      if (std::string(model) == "plain_multiphase") s.interface.options = testing::params("interface_coefficient", "interface_aware");
      IsphStepper st = testing::makeStepper(s);
      st.refreshGeometry();
      const testing::ProjectionOperators op = testing::probeProjection(s, st);
      CHECK(testing::restResidual(op, st.context().bodyForce, st.particles()) < 1e-12);
    }
  }
}

TEST_CASE("exact projection: scenes it cannot run are refused naming the field", "[projection][scene]") {
  const auto error = [](const std::vector<std::string>& sets) {
    try {
      (void)loadSceneFromText(testing::kOneFluidScene, "<test>", sets);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error({"scheme.ppe=exact"}).empty());
  CHECK(error({"scheme.ppe=exact", "scheme.ecs=true"}).find("scheme.ecs") != std::string::npos);
  CHECK(error({"scheme.ppe=exact", "scheme.density_invariance=0.1"}).find("scheme.density_invariance") != std::string::npos);
  CHECK(error({"scheme.ppe=exact", "scheme.free_surface.zero_level=half_spacing"}).find("zero_level") != std::string::npos);
  CHECK(error({"scheme.ppe=sparse"}).find("compact, exact") != std::string::npos);
  Scene s = column(1.0, "fip");
  s.interface.options = testing::params("row", "flux_balance");
  CHECK_THROWS_WITH(makeInterfaceModel(s)->checkScene(s), Catch::Contains("scheme.ppe = exact"));
}

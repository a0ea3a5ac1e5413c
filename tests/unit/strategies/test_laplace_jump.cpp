// The Laplace jump of surface tension in the pressure system (core/laplace_jump.hpp;
// docs/method.md section 18). Reference: the balanced-force property of a ghost-fluid jump. With
// a uniform curvature kappa, p = sigma kappa chi + const solves the jump's rows and has no net
// gradient, so the pressure the jump adds to a solve, p_J = A^-1 j, must (1) differ by
// sigma kappa between the phases and (2) give every fluid particle no net acceleration beyond
// what a uniform pressure does, -(G(p_J) - G(0)) / rho + a_jump = -p_J,i (G(1) - G(0)) / rho
// (zero for the difference gradients; the symmetric one pushes where a support is cut), to
// round-off, for every treatment and gradient form, on particle sets disordered by up to
// 0.15 d, with and without walls. Not claimed where the rows themselves do not hold a uniform
// pressure (plain multiphase with the symmetric gradient: A 1 != 0 where a support is cut), so
// that variant is not listed.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/laplace_jump.hpp"
#include "strategies/registry.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/stepper.hpp"
#include "tests/support/two_phase.hpp"

using namespace fipsph;

namespace {

struct Variant {
  const char* model;
  const char* option;  // interface.options key=value, or nullptr
  GradientType gradient;
};
const Variant kVariants[] = {
    {"plain_multiphase", nullptr, GradientType::CorrectedDifference},
    {"plain_multiphase", "interface_coefficient=interface_aware", GradientType::CorrectedDifference},
    {"fip", nullptr, GradientType::CorrectedDifference},
    {"fip", "row=flux_balance", GradientType::CorrectedDifference},
    {"fip", "heavy_side=pair", GradientType::CorrectedDifference},
    {"fip", nullptr, GradientType::CorrectedSymmetric},
};

Scene withVariant(Scene s, const Variant& v) {
  s.interface.model = v.model;
  s.scheme.gradient = v.gradient;
  s.solver.method = "direct";
  s.scheme.stabilisation = StabilisationType::None;
  if (v.option) {
    const std::string kv = v.option;
    s.interface.options = testing::params(kv.substr(0, kv.find('=')), kv.substr(kv.find('=') + 1));
  }
  return s;
}

Eigen::VectorXd solveDense(const PressureSystem& sys, const std::vector<double>& rhs) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(sys.numRows, sys.numRows);
  for (std::int32_t r = 0; r < sys.numRows; ++r)
    for (std::int64_t e = sys.rowPtr[r]; e < sys.rowPtr[r + 1]; ++e) A(r, sys.col[e]) += sys.val[e];
  return A.partialPivLu().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), sys.numRows));
}
}  // namespace

TEST_CASE("Laplace jump: a uniform curvature is held by the pressure with no net force", "[surface_tension]") {
  const double sigma = 2.0, kappa = 1.0 / 0.15;  // [N/m], [1/m]
  for (const Variant& v : kVariants) {
    for (const double rhoLight : {1.0, 100.0, 999.0}) {
      for (const bool walls : {false, true}) {
        Scene s = walls ? testing::twoPhaseColumn(0.05, 0.5, 0.6, rhoLight, v.model)
                        : testing::blobInSquare(rhoLight, v.model);
        s = withVariant(s, v);
        INFO(v.model << " " << (v.option ? v.option : "") << " gradient " << static_cast<int>(v.gradient) << " light "
                     << rhoLight << (walls ? " column" : " blob"));
        IsphStepper st = testing::makeStepper(s, [&](Particles& P) {
          std::mt19937 gen(5);
          std::uniform_real_distribution<double> u(-1.0, 1.0);
          for (Index i = 0; i < P.size(); ++i)
            if (P.kind[i] == Kind::Fluid) {
              P.x[i] += 0.15 * s.d * u(gen);
              P.y[i] += 0.15 * s.d * u(gen);
            }
        });
        st.refreshGeometry();
        const StepContext ctx = st.context();
        const Particles& P = ctx.particles;
        std::unique_ptr<InterfaceModel> model = makeInterfaceModel(s);
        model->prepare(ctx);
        PressureSystem sys;
        model->assemblePressureSystem(ctx, sys);
        const std::vector<double> plain = sys.rhs;
        const std::vector<double> kappaField(static_cast<std::size_t>(P.size()), kappa);
        const PressureJump jump{sigma, kappaField};
        LaplaceJump laplace;
        laplace.addToRows(P, ctx.row, model->particleUnknowns(), jump, sys);
        std::vector<double> j(sys.rhs.size());
        for (std::size_t r = 0; r < j.size(); ++r) j[r] = sys.rhs[r] - plain[r];
        const Eigen::VectorXd pJ = solveDense(sys, j);

        // (1) the pressure the jump adds: sigma kappa more in the first fluid than in the second
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        int crossLinks = 0;
        for (Index i = 0; i < P.size(); ++i) {
          if (P.kind[i] != Kind::Fluid || ctx.role[i] != PpeRole::Solved || ctx.row[i] < 0) continue;
          const int ph = P.phase[i];
          lo[ph] = std::min(lo[ph], pJ[ctx.row[i]]);
          hi[ph] = std::max(hi[ph], pJ[ctx.row[i]]);
          for (std::int64_t k = ctx.pairs.begin(i); k < ctx.pairs.end(i); ++k)
            crossLinks += P.kind[ctx.pairs.j[k]] == Kind::Fluid && P.phase[ctx.pairs.j[k]] != ph;
        }
        REQUIRE(crossLinks > 0);
        CHECK(std::abs(hi[0] - lo[0]) < 1e-9 * sigma * kappa);
        CHECK(std::abs(hi[1] - lo[1]) < 1e-9 * sigma * kappa);
        CHECK(std::abs((lo[0] - lo[1]) - sigma * kappa) < 1e-9 * sigma * kappa);

        // (2) no net acceleration: the jump's acceleration balances the gradient of p_J
        const Index n = P.size();
        std::vector<double> ax(n), ay(n), gx(n), gy(n), g0x(n), g0y(n), g1x(n), g1y(n);
        laplace.acceleration(*model, ctx, sys, model->particleUnknowns(), jump, ax, ay);
        std::vector<double> sol(pJ.data(), pJ.data() + pJ.size()), zero(sol.size(), 0.0), one(sol.size(), 1.0);
        model->pressureGradient(ctx, sol, gx, gy);
        model->pressureGradient(ctx, zero, g0x, g0y);
        model->pressureGradient(ctx, one, g1x, g1y);
        double net = 0.0;
        for (Index i = 0; i < n; ++i) {
          if (P.kind[i] != Kind::Fluid || ctx.row[i] < 0) continue;
          const double p = pJ[ctx.row[i]];
          const double nx = ax[i] - (gx[i] - g0x[i] - p * (g1x[i] - g0x[i])) / P.rho[i];
          const double ny = ay[i] - (gy[i] - g0y[i] - p * (g1y[i] - g0y[i])) / P.rho[i];
          net = std::max(net, std::hypot(nx, ny));
        }
        // against the jump's acceleration over one spacing in the lighter fluid [m/s^2]
        CHECK(net < 1e-9 * sigma * kappa / (rhoLight * s.d));
      }
    }
  }
}

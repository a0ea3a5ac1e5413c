#include "strategies/continuum_model.hpp"

#include "core/hs_source.hpp"
#include "strategies/conservative_pairs.hpp"
#include "strategies/pressure_gradient.hpp"

namespace fipsph {

namespace {
constexpr auto allPairs = [](Index, std::int64_t) { return true; };
}

void ContinuumModel::prepare(const StepContext& ctx) {
  L_.compute(ctx.particles, ctx.pairs, ctx.scheme.correctionMinDet, allPairs, ctx.ownedCount());

  const Particles& P = ctx.particles;
  interfaceParticles_ = 0;
  for (Index i = 0; i < ctx.ownedCount(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    for (std::int64_t k = ctx.pairs.begin(i); k < ctx.pairs.end(i); ++k) {
      const Index j = ctx.pairs.j[k];
      if (P.kind[j] == Kind::Fluid && P.phase[j] != P.phase[i]) {
        ++interfaceParticles_;
        break;
      }
    }
  }
}

void ContinuumModel::assemblePressureSystem(const StepContext& ctx, PressureSystem& system) {
  // every neighbour enters every row directly; no extra unknowns
  struct Recipe {
    const ContinuumModel& model;
    const StepContext& ctx;
    [[nodiscard]] bool sees(Index, std::int64_t) const { return true; }
    [[nodiscard]] double hiddenKernelCoefficient(std::int64_t) const { return 0.0; }
    [[nodiscard]] double beta(Index i, std::int64_t k) const {
      return model.linkInverseDensity(ctx, i, ctx.pairs.j[k]);
    }
    void addOwnLinks(Index i, const RowCoefficients&, PressureRowWriter& w) const {
      // the conservative projection's own-pressure mobility (conservative_pairs.hpp)
      if (ctx.scheme.gradient == GradientType::CorrectedSymmetric)
        w.diagonal(kSelfMobility * conservativeSelfMobility(ctx, model.L_, i, allPairs));
    }
    [[nodiscard]] double source(Index i) const {
      const CorrectionMatrices& L = model.L_;
      // the conservative force's exact adjoint (conservative_pairs.hpp)
      if (ctx.scheme.gradient == GradientType::CorrectedSymmetric) return conservativeSource(ctx, L, i, allPairs);
      if (model.options_.source != CrossPhaseSource::Adjoint)
        return pressureSource(ctx, i, L.xx[i], L.xy[i], L.yy[i], allPairs);
      // w_ij = rho_j beta_ij across an interface (strategies/cross_phase_source.hpp)
      const auto adjoint = [&](std::int64_t k) {
        const Index j = ctx.pairs.j[k];
        return adjointPairWeight(ctx.particles, i, j, model.linkInverseDensity(ctx, i, j));
      };
      return pressureSource(ctx, i, L.xx[i], L.xy[i], L.yy[i], allPairs, adjoint);
    }
    [[nodiscard]] std::int32_t extraRows() const { return 0; }
    [[nodiscard]] bool keepsSymmetry() const { return true; }
    [[nodiscard]] bool oneSidedCouplings() const { return false; }
    [[nodiscard]] bool renumbered() const { return false; }
    void writeExtraRows(PressureRowWriter&) const {}
  } recipe{*this, ctx};
  assembler_.assemble(ctx, L_, recipe, system);
}

void ContinuumModel::pressureGradient(const StepContext& ctx, std::span<const double> solution,
                                      std::span<double> gradX, std::span<double> gradY) {
  const Particles& P = ctx.particles;
  const SolvedPressure pressure{ctx, solution};
  for (Index i = 0; i < P.size(); ++i) {
    gradX[i] = 0.0;
    gradY[i] = 0.0;
    if (P.kind[i] != Kind::Fluid) continue;
    const auto weight = [&](std::int64_t k) {
      return P.rho[i] * linkInverseDensity(ctx, i, ctx.pairs.j[k]);
    };
    addPressureGradient(ctx, L_, pressure, i, P.rho[i], allPairs, weight, gradX[i], gradY[i]);
  }
}

bool ContinuumModel::pressureGradientTerms(const StepContext& ctx, PressureGradientTerms& terms) {
  const Particles& P = ctx.particles;
  terms.clear(P.size());
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const auto weight = [&](std::int64_t k) {
      return P.rho[i] * linkInverseDensity(ctx, i, ctx.pairs.j[k]);
    };
    double sx = 0.0, sy = 0.0;
    addPressureGradientTerms(ctx, L_, i, P.rho[i], allPairs, weight, terms, sx, sy);
    terms.add(i, ctx.row[i], sx, sy);
  }
  return true;
}

void ContinuumModel::smoothedDensity(const StepContext& ctx, std::span<double> rhoAvg) const {
  // FIP eq. 3: <rho_i> = sum_j rho_j V_j W_ij over every fluid neighbour, self included
  const Particles& P = ctx.particles;
  const double w0 = ctx.kernel.w(0.0);
  for (Index i = 0; i < P.size(); ++i) {
    double s = P.rho[i] * P.V[i] * w0;
    for (std::int64_t k = ctx.pairs.begin(i); k < ctx.pairs.end(i); ++k) {
      const Index j = ctx.pairs.j[k];
      // walls and dummies count with the particle's own density (they are no phase)
      const double rhoJ = P.kind[j] == Kind::Fluid ? P.rho[j] : P.rho[i];
      s += rhoJ * P.V[j] * ctx.pairs.w[k];
    }
    rhoAvg[i] = s;
  }
}

ModelReport ContinuumModel::report() const {
  ModelReport r;
  r.correctionFallbacks = L_.fallbacks;
  r.interfaceParticles = interfaceParticles_;
  return r;
}

}  // namespace fipsph

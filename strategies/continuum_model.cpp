#include "strategies/continuum_model.hpp"

#include "core/hs_source.hpp"
#include "strategies/pressure_gradient.hpp"

namespace fipsph {

namespace {
constexpr auto allPairs = [](Index, std::int64_t) { return true; };
}

void ContinuumModel::prepare(const StepContext& ctx) {
  L_.compute(ctx.particles, ctx.pairs, ctx.scheme.correctionMinDet, allPairs);

  const Particles& P = ctx.particles;
  interfaceParticles_ = 0;
  for (Index i = 0; i < P.size(); ++i) {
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
  const Particles& P = ctx.particles;
  const SupportList& pairs = ctx.pairs;
  writer_.begin(system, ctx.particleRows, 0, laplacianKeepsSymmetry(ctx.scheme));
  for (Index i = 0; i < P.size(); ++i) {
    if (ctx.row[i] < 0) continue;
    writer_.startRow(ctx.row[i]);
    const auto weight = [&](std::int64_t k) { return kernelCoefficient(ctx, k); };
    const auto beta = [&](std::int64_t k) { return linkInverseDensity(ctx, i, pairs.j[k]); };
    const double extraDiagonal =
        pressureRowCoefficients(ctx, i, L_.xx[i], L_.xy[i], L_.yy[i], weight, beta, allPairs, a_);
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k)
      addPressureLink(writer_, ctx, i, k, a_[k - pairs.begin(i)], P.rho[i]);
    if (ctx.role[i] == PpeRole::Surface) {
      const double scale = writer_.currentDiagonal();
      writer_.resetRow();
      writeSurfaceRow(writer_, ctx, i, L_.xx[i], L_.xy[i], L_.yy[i], scale, allPairs);
      continue;
    }
    if (ctx.role[i] != PpeRole::Unknown) {  // free surface, or a dry wall
      writer_.finishDirichletRow(writer_.currentDiagonal(), P.x[i], P.y[i]);
      continue;
    }
    writer_.diagonal(extraDiagonal);
    if (crossPhaseSource_ == CrossPhaseSource::Adjoint) {
      // w_ij = rho_j beta_ij across an interface (strategies/cross_phase_source.hpp)
      const auto adjoint = [&](std::int64_t k) {
        const Index j = pairs.j[k];
        return adjointPairWeight(P, i, j, linkInverseDensity(ctx, i, j));
      };
      writer_.addRhs(pressureSource(ctx, i, L_.xx[i], L_.xy[i], L_.yy[i], allPairs, adjoint));
    } else {
      writer_.addRhs(pressureSource(ctx, i, L_.xx[i], L_.xy[i], L_.yy[i], allPairs));
    }
    writer_.finishRow(P.p[i], P.x[i], P.y[i]);
  }
  writer_.end();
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

void ContinuumModel::smoothedDensity(const StepContext& ctx, std::span<double> rhoAvg) const {
  // seed eq. 3: <rho_i> = sum_j rho_j V_j W_ij over every fluid neighbour, self included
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

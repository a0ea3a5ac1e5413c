#include "core/effects/viscosity.hpp"

#include <algorithm>
#include <limits>

#include "core/laplacian.hpp"

namespace fipsph {

Viscosity::Viscosity(std::vector<double> muPerPhase, std::vector<double> rhoPerPhase,
                     double cKMorris, bool acrossPhases, std::vector<SlipWall> slipWalls)
    : mu_(std::move(muPerPhase)), slipWalls_(std::move(slipWalls)), cK_(cKMorris), acrossPhases_(acrossPhases) {
  for (std::size_t k = 0; k < mu_.size(); ++k) nuMax_ = std::max(nuMax_, mu_[k] / rhoPerPhase[k]);
}

void Viscosity::accumulate(const EffectContext& ctx, std::span<double> ax,
                           std::span<double> ay) const {
  const Particles& P = ctx.particles;
  const SupportList& pairs = *ctx.pairs;
  const double cK = cK_;
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double muI = mu_[P.phase[i]];
    double sx = 0.0, sy = 0.0;
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      const bool fluidJ = P.kind[j] == Kind::Fluid;
      if (fluidJ && P.phase[j] != P.phase[i] && !acrossPhases_) continue;
      // walls and dummies take the viscosity of the fluid next to them (no-slip)
      const double muJ = fluidJ ? mu_[P.phase[j]] : muI;
      const double muIJ = muI + muJ > 0.0 ? 2.0 * muI * muJ / (muI + muJ) : 0.0;
      const double r2 = pairs.dx[k] * pairs.dx[k] + pairs.dy[k] * pairs.dy[k];
      // Morris weight whatever Laplacian the PPE uses: positive for every pair, so viscosity
      // only ever dissipates.
      const double c = cK * P.V[j] * laplacianWeight(LaplacianType::Morris, ctx.kernel, r2, pairs.f[k]) * muIJ;
      double uj = fluidJ ? P.u[j] : 0.0, vj = fluidJ ? P.v[j] : 0.0;
      if (!fluidJ && !slipWalls_.empty()) wallVelocity(P.x[j], P.y[j], P.u[i], P.v[i], uj, vj);
      sx += c * (uj - P.u[i]);
      sy += c * (vj - P.v[i]);
    }
    ax[i] += sx / P.rho[i];
    ay[i] += sy / P.rho[i];
  }
}

void Viscosity::wallVelocity(double x, double y, double u, double v, double& uw, double& vw) const {
  uw = vw = 0.0;
  for (const SlipWall& w : slipWalls_) {
    if (x < w.min.x - w.reach || x > w.max.x + w.reach || y < w.min.y - w.reach || y > w.max.y + w.reach)
      continue;  // not this tank's particle
    const bool outL = x < w.min.x, outR = x > w.max.x, outB = y < w.min.y, outT = y > w.max.y;
    if (!(outL || outR || outB || outT)) continue;  // inside this tank: another wall's particle
    if ((outL && !w.left) || (outR && !w.right) || (outB && !w.bottom) || (outT && !w.top)) return;  // no-slip
    uw = outL || outR ? -u : u;  // the normal component reversed, the tangential one kept
    vw = outB || outT ? -v : v;
    return;
  }
}

double Viscosity::timeStepLimit(double d, double courant) const {
  (void)courant;
  return nuMax_ > 0.0 ? 0.125 * d * d / nuMax_ : std::numeric_limits<double>::infinity();
}

}  // namespace fipsph

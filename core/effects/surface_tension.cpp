#include "core/effects/surface_tension.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace fipsph {

SurfaceTension::SurfaceTension(double sigma, double rhoFirst, double rhoSecond, double h, Form form, int passes)
    : sigma_(sigma),
      accelerationScale_(2.0 * sigma / (rhoFirst + rhoSecond)),
      rhoMean_(0.5 * (rhoFirst + rhoSecond)),
      h_(h),
      form_(form),
      passes_(passes) {}

void SurfaceTension::accumulate(const EffectContext& ctx, std::span<double> ax, std::span<double> ay) const {
  const Index n = ctx.particles.size();
  smooth_.assign(n, 0.0);
  gx_.assign(n, 0.0);
  gy_.assign(n, 0.0);
  nx_.assign(n, 0.0);
  ny_.assign(n, 0.0);
  reliable_.assign(n, 0);
  kappa_.assign(n, 0.0);
  kappaBand_.assign(n, 0.0);
  hasKappa_.assign(n, 0);
  smoothColour(ctx);
  colourGradient(ctx);
  curvature(ctx);
  bandCurvature(ctx);
  if (form_ == Form::Force) {
    addForce(ctx, ax, ay);
  } else {
    kappaJump_.assign(n, 0.0);
    extendCurvature(ctx);
  }
}

// The colour, smoothed (Shepard) over the fluid neighbours: its gradient turns more smoothly
// across the interface than the step's, and the normals with it.
void SurfaceTension::smoothColour(const EffectContext& ctx) const {
  const Particles& P = ctx.particles;
  const SupportList& pairs = *ctx.pairs;
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    double sum = ctx.kernel.w(0.0) * P.V[i] * (P.phase[i] == 0 ? 1.0 : 0.0), weight = ctx.kernel.w(0.0) * P.V[i];
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      if (P.kind[j] != Kind::Fluid) continue;
      const double w = P.V[j] * pairs.w[k];
      sum += w * (P.phase[j] == 0 ? 1.0 : 0.0);
      weight += w;
    }
    smooth_[i] = sum / weight;
  }
}

// The colour gradient G and, where it is large enough, the unit normal (pair data:
// dx = x_i - x_j, f = W'/r, grad_i W = dx f).
void SurfaceTension::colourGradient(const EffectContext& ctx) const {
  const Particles& P = ctx.particles;
  const SupportList& pairs = *ctx.pairs;
  const auto colour = [&](Index i) { return smooth_[i]; };
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double ci = colour(i);
    double gx = 0.0, gy = 0.0;
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      if (P.kind[j] != Kind::Fluid) continue;
      const double w = P.V[j] * (colour(j) - ci) * pairs.f[k];
      gx += w * pairs.dx[k];
      gy += w * pairs.dy[k];
    }
    gx_[i] = gx;
    gy_[i] = gy;
    const double g = std::hypot(gx, gy);
    if (g * h_ > kReliableGradient) {
      reliable_[i] = 1;
      nx_[i] = gx / g;
      ny_[i] = gy / g;
    }
  }
}

// The curvature: the divergence of the normal over the reliable neighbours, corrected by their
// moment matrix M = sum V_j (x_j - x_i) (x) grad_i W (exact for a linear normal field on the
// band's truncated support).
void SurfaceTension::curvature(const EffectContext& ctx) const {
  const Particles& P = ctx.particles;
  const SupportList& pairs = *ctx.pairs;
  for (Index i = 0; i < P.size(); ++i) {
    if (!reliable_[i]) continue;
    double mxx = 0.0, mxy = 0.0, myx = 0.0, myy = 0.0;  // M
    double dxx = 0.0, dxy = 0.0, dyx = 0.0, dyy = 0.0;  // D = sum V_j (n_j - n_i) (x) grad_i W
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      if (!reliable_[j]) continue;
      const double gradX = pairs.dx[k] * pairs.f[k], gradY = pairs.dy[k] * pairs.f[k];
      const double v = P.V[j];
      mxx -= v * pairs.dx[k] * gradX;
      mxy -= v * pairs.dx[k] * gradY;
      myx -= v * pairs.dy[k] * gradX;
      myy -= v * pairs.dy[k] * gradY;
      const double dnx = nx_[j] - nx_[i], dny = ny_[j] - ny_[i];
      dxx += v * dnx * gradX;
      dxy += v * dnx * gradY;
      dyx += v * dny * gradX;
      dyy += v * dny * gradY;
    }
    // grad n = D M^-1; its trace. A degenerate support (det M below a tenth of its value on a
    // full one, 1) falls back to the trace normalisation.
    const double det = mxx * myy - mxy * myx;
    double divergence;
    if (det > kMinMomentDet) {
      divergence = (dxx * myy - dxy * myx + dyy * mxx - dyx * mxy) / det;
    } else {
      const double trace = mxx + myy;
      if (!(trace > 0.0)) continue;
      divergence = 2.0 * (dxx + dyy) / trace;
    }
    kappa_[i] = -divergence;  // [1/m]
    hasKappa_[i] = 1;
  }
}

// The curvature averaged over the band (weights |G_j| W_ij), `passes` times: one particle's
// curvature carries the normals' lattice noise, which a force would turn into currents.
void SurfaceTension::bandCurvature(const EffectContext& ctx) const {
  const SupportList& pairs = *ctx.pairs;
  for (int pass = 0; pass < passes_; ++pass) {
    if (pass > 0) std::copy(kappaBand_.begin(), kappaBand_.end(), kappa_.begin());
    for (Index i = 0; i < ctx.particles.size(); ++i) {
      if (!hasKappa_[i]) continue;
      const double selfWeight = std::hypot(gx_[i], gy_[i]) * ctx.kernel.w(0.0);
      double sum = selfWeight * kappa_[i], weight = selfWeight;
      for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
        const Index j = pairs.j[k];
        if (!hasKappa_[j]) continue;
        const double w = std::hypot(gx_[j], gy_[j]) * pairs.w[k];
        sum += w * kappa_[j];
        weight += w;
      }
      kappaBand_[i] = sum / weight;
    }
  }
}

void SurfaceTension::addForce(const EffectContext& ctx, std::span<double> ax, std::span<double> ay) const {
  for (Index i = 0; i < ctx.particles.size(); ++i) {
    if (!hasKappa_[i]) continue;
    ax[i] += accelerationScale_ * kappaBand_[i] * gx_[i];
    ay[i] += accelerationScale_ * kappaBand_[i] * gy_[i];
  }
}

// The jump form reads kappa at both ends of every link between the phases: a particle at the
// edge of the band (or a wall) without a curvature of its own takes the Shepard average of its
// neighbours' (0 where none has one: an isolated particle feels no jump).
void SurfaceTension::extendCurvature(const EffectContext& ctx) const {
  const SupportList& pairs = *ctx.pairs;
  for (Index i = 0; i < ctx.particles.size(); ++i) {
    if (hasKappa_[i]) {
      kappaJump_[i] = kappaBand_[i];
      continue;
    }
    double sum = 0.0, weight = 0.0;
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      if (!hasKappa_[j]) continue;
      sum += pairs.w[k] * kappaBand_[j];
      weight += pairs.w[k];
    }
    if (weight > 0.0) kappaJump_[i] = sum / weight;
  }
}

std::optional<PressureJump> SurfaceTension::pressureJump() const {
  if (form_ != Form::Jump) return std::nullopt;
  return PressureJump{sigma_, kappaJump_};
}

double SurfaceTension::timeStepLimit(double d, double courant) const {
  (void)d;
  (void)courant;
  return 0.25 * std::sqrt(rhoMean_ * h_ * h_ * h_ / (2.0 * std::numbers::pi * sigma_));
}

}  // namespace fipsph

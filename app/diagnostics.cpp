#include "app/diagnostics.hpp"

#include "app/scattered.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fipsph {

Diagnostics::Diagnostics(const StateView& state) {
  const Particles& P = state.particles;
  yRef_ = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < state.owned; ++i)
    if (P.kind[i] == Kind::Fluid) yRef_ = std::min(yRef_, P.y[i]);
  yRef_ = state.min(yRef_);
  e0_ = compute(state).total;
}

StepDiagnostics Diagnostics::compute(const StateView& state) const {
  const Particles& P = state.particles;
  const BodyForce& f = state.bodyForce;
  const double n0 = state.lattice.n0;
  const auto& n = state.numberDensity;
  const auto& surface = state.freeSurface;
  const bool haveGeometry = n.size() == static_cast<std::size_t>(P.size());
  StepDiagnostics s;
  double umax2 = 0.0, volSum = 0.0;
  std::int64_t volCount = 0;
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double m = P.m[i];
    const double u2 = P.u[i] * P.u[i] + P.v[i] * P.v[i];
    s.kinetic += 0.5 * m * u2;
    if (P.phase[i] < StepDiagnostics::kPhaseSlots) s.kineticByPhase[P.phase[i]] += 0.5 * m * u2;
    // Phi with grad Phi = -f: uniform part -g.x (datum y_ref), central part Omega^2 |x-c|^2 / 2
    const double rx = P.x[i] - f.cx, ry = P.y[i] - f.cy;
    s.potential += m * (-f.gx * P.x[i] - f.gy * (P.y[i] - yRef_) + 0.5 * f.omega2 * (rx * rx + ry * ry));
    s.momentumX += m * P.u[i];
    s.momentumY += m * P.v[i];
    umax2 = std::max(umax2, u2);
    if (haveGeometry && !surface[i]) {
      const double e = std::abs(n[i] / n0 - 1.0);
      volSum += e;
      s.volumeErrorMax = std::max(s.volumeErrorMax, e);
      ++volCount;
    }
  }
  if (haveGeometry) countScatteredAndMixed(state, s);
  if (state.distributed()) {
    // every sum in one exchange, every maximum in another
    constexpr int K = StepDiagnostics::kPhaseSlots;
    std::array<double, 8 + 2 * K> sums{s.kinetic, s.potential, s.momentumX, s.momentumY, volSum,
                                       static_cast<double>(volCount), static_cast<double>(s.scattered),
                                       static_cast<double>(s.mixed)};
    for (int f = 0; f < K; ++f) {
      sums[8 + f] = s.kineticByPhase[f];
      sums[8 + K + f] = static_cast<double>(s.scatteredByPhase[f]);
    }
    state.sum(sums);
    std::array<double, 2> maxima{umax2, s.volumeErrorMax};
    state.max(maxima);
    s.kinetic = sums[0];
    s.potential = sums[1];
    s.momentumX = sums[2];
    s.momentumY = sums[3];
    volSum = sums[4];
    volCount = static_cast<std::int64_t>(sums[5]);  // counts: exact below 2^53
    s.scattered = static_cast<std::int64_t>(sums[6]);
    s.mixed = static_cast<std::int64_t>(sums[7]);
    for (int f = 0; f < K; ++f) {
      s.kineticByPhase[f] = sums[8 + f];
      s.scatteredByPhase[f] = static_cast<std::int64_t>(sums[8 + K + f]);
    }
    umax2 = maxima[0];
    s.volumeErrorMax = maxima[1];
  }
  s.total = s.kinetic + s.potential;
  s.energyDrift = e0_ != 0.0 ? (s.total - e0_) / std::abs(e0_) : 0.0;
  s.volumeErrorMean = volCount > 0 ? volSum / static_cast<double>(volCount) : 0.0;
  s.maxSpeed = std::sqrt(umax2);
  return s;
}

void Diagnostics::countScatteredAndMixed(const StateView& state, StepDiagnostics& s) {
  std::int64_t& scattered = s.scattered;
  std::int64_t& mixed = s.mixed;
  s.scatteredByPhase.fill(0);
  const Particles& P = state.particles;
  const SupportList& pairs = state.pairs;
  const double w0 = state.kernel.w(0.0);
  const ScatteredTest isScattered(state.kernel, state.lattice);
  scattered = 0;
  mixed = 0;
  if (pairs.offsets.size() != static_cast<std::size_t>(P.size()) + 1) return;
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const NeighbourSupport n = neighbourSupport(P, pairs, i);
    const bool lost = isScattered(n.same);
    scattered += lost;
    if (lost && P.phase[i] < StepDiagnostics::kPhaseSlots) ++s.scatteredByPhase[P.phase[i]];
    mixed += n.other > n.same + P.V[i] * w0;  // the particle's own weight is of its phase
  }
}

}  // namespace fipsph

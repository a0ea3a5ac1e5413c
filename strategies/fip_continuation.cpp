#include "strategies/fip_continuation.hpp"

#include "core/hs_source.hpp"
#include "core/isolated_particles.hpp"
#include "strategies/pair_coefficients.hpp"
#include "strategies/pressure_gradient.hpp"

namespace fipsph {

void FipContinuation::prepare(const StepContext& ctx) {
  const Particles& P = ctx.particles;
  const SupportList& pairs = ctx.pairs;
  const Index n = P.size();
  computeFipCorrection(L_, ctx, correction_);

  if (options_.isolated != Isolated::Fip) {
    // fewer than scheme.stabilisation_isolated fluid neighbours of its own phase
    countSamePhaseNeighbours(P, pairs, samePhase_);
    isolatedParticle_.assign(static_cast<std::size_t>(n), 0);
    for (Index i = 0; i < n; ++i)
      isolatedParticle_[i] = P.kind[i] == Kind::Fluid && samePhase_[i] < ctx.scheme.stabilisationIsolated;
  }
  fipRow_.assign(n, -1);
  aggW_.assign(n, 0.0);
  active_.assign(n, 0);
  for (Index i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    double w = 0.0;
    bool any = false;
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      if (direct(P, i, j)) continue;
      any = true;
      w += P.V[j] * pairs.w[k];
    }
    if (!any) continue;
    active_[i] = 1;
    aggW_[i] = w;
  }
  // the FIPs are eliminated (their rows are explicit, continuationTerms): no extra unknowns
  buildContinuation(ctx);
  fips_ = 0;
  for (Index i = 0; i < ctx.ownedCount(); ++i) fips_ += active_[i];
}

template <class Term>
void FipContinuation::computeContinuation(const StepContext& ctx, Index k, Term term) const {
  // q_k is the pressure that the phase of k's other-phase neighbours i would have at x_k. Each
  // pair gives it by continuity of the pressure and of the flux (1/rho) dp/dn across the
  // interface, which crosses the pair the fraction t of the way from i:
  //   q_k^(i) = p_i + rho_i beta_ik (p_k - p_i),   beta the series inverse density
  //   (pair_coefficients.hpp);
  // the FIP row is their mean, sum_i kappa_ik (q_k - q_k^(i)) = 0 with kappa_ik = k_ik / rho_i.
  // Its block is diagonal, so q_k is eliminated: q_k = sum_i kappa_ik q_k^(i) / sum_i kappa_ik.
  // Exact for a layered fluid at rest (each pair's continuation is), and q_k = p_k whenever
  // the densities are equal: the treatment is then single phase.
  const Particles& P = ctx.particles;
  const SupportList& pairs = ctx.pairs;
  double sum = 0.0;
  const auto weight = [&](std::int64_t q) { return kernelCoefficient(ctx, q) / P.rho[pairs.j[q]]; };
  for (std::int64_t q = pairs.begin(k); q < pairs.end(k); ++q)
    if (!direct(P, k, pairs.j[q])) sum += weight(q);
  if (!(sum > 0.0)) return;
  double own = 0.0;  // the weight of p_k
  for (std::int64_t q = pairs.begin(k); q < pairs.end(k); ++q) {
    const Index i = pairs.j[q];
    if (direct(P, k, i)) continue;
    const double kappa = weight(q) / sum;
    const double rb = pairGain(ctx, i, k);
    if (isSolved(ctx.role[i])) term(i, kappa * (1.0 - rb));  // p = 0 on the free surface
    own += kappa * rb;
  }
  if (isSolved(ctx.role[k])) term(k, own);
}

void FipContinuation::buildContinuation(const StepContext& ctx) {
  // the terms of every FIP's q_k, once a step (the assembly and the gradient read them)
  const Index n = ctx.particles.size();
  contOffset_.resize(static_cast<std::size_t>(n) + 1);
  contParticle_.clear();
  contCoefficient_.clear();
  contOffset_[0] = 0;
  for (Index k = 0; k < n; ++k) {
    if (active_[k])
      computeContinuation(ctx, k, [&](Index m, double c) {
        contParticle_.push_back(m);
        contCoefficient_.push_back(c);
      });
    contOffset_[static_cast<std::size_t>(k) + 1] = contParticle_.size();
  }
}

double FipContinuation::continuationLink(const StepContext& ctx, Index i, std::int64_t k, double mx,
                                         double my) const {
  // a~_ik = (1/rho_i) (k_ik - V_k (L_i m_i) . grad_i W_ik): i's single-phase consistent link
  // (pressure_poisson_row.hpp), the pair seen in i's own phase
  const Particles& P = ctx.particles;
  double c = kernelCoefficient(ctx, k);
  if (ctx.scheme.laplacianCorrection == LaplacianCorrection::Consistent) {
    const double lmx = L_.xx[i] * mx + L_.xy[i] * my, lmy = L_.xy[i] * mx + L_.yy[i] * my;
    c -= P.V[ctx.pairs.j[k]] * ctx.pairs.f[k] * (lmx * ctx.pairs.dx[k] + lmy * ctx.pairs.dy[k]);
  }
  return c / P.rho[i];
}

double FipContinuation::adjointWeight(const StepContext& ctx, Index i, Index j) const {
  // w_ij = rho_j beta_ij across an interface, beta the inverse density of the pair's link
  // (strategies/cross_phase_source.hpp); 1 within a phase and for walls
  const Particles& P = ctx.particles;
  if (P.kind[j] != Kind::Fluid || P.phase[j] == P.phase[i]) return 1.0;  // no link density needed
  const double beta = options_.interfaceCoefficient == InterfaceCoefficient::InterfaceAware
                          ? seriesInverseDensity(P, ctx.phi, i, j)
                          : inverseDensity(P, i, j);
  return adjointPairWeight(P, i, j, beta);
}

void FipContinuation::assemblePressureSystem(const StepContext& ctx, PressureSystem& system) {
  // Real rows see the same-phase neighbours (a wall row couples to every fluid directly: a
  // wall is no phase, pair_coefficients.hpp) and the other-phase ones through their FIPs,
  // written out as q_k = sum_m c_m p_m; the other-phase pairs count in the moment. No extra
  // rows.
  struct Recipe {
    const FipContinuation& model;
    const StepContext& ctx;
    const Particles& P = ctx.particles;
    [[nodiscard, gnu::always_inline]] bool sees(Index i, std::int64_t k) const {
      return model.direct(P, i, ctx.pairs.j[k]);
    }
    [[nodiscard]] double hiddenKernelCoefficient(std::int64_t k) const { return kernelCoefficient(ctx, k); }
    // a wall wetted by the other phase carries that phase's pressure, so its link is the
    // series mean across the interface like plain multiphase's interface-aware one
    [[nodiscard, gnu::always_inline]] double beta(Index i, std::int64_t k) const {
      return seriesInverseDensity(P, ctx.phi, i, ctx.pairs.j[k]);
    }
    void addOwnLinks(Index i, const RowCoefficients& row, PressureRowWriter& w) const {
      // the other-phase neighbours through their FIPs, in i's own phase (its density):
      // a (p_i - q_k), q_k = sum_m c_m p_m written out (continuationTerms)
      if (P.kind[i] != Kind::Fluid || !model.active_[i]) return;
      for (std::int64_t k = ctx.pairs.begin(i); k < ctx.pairs.end(i); ++k) {
        if (sees(i, k)) continue;
        const double a = model.continuationLink(ctx, i, k, row.mx, row.my);
        const Index j = ctx.pairs.j[k];
        if (model.pairContinuation(P, i, j)) {
          // q = p_i + rho_i beta (p_j - p_i), so a (p_i - q) = a rho_i beta (p_i - p_j)
          const double rb = model.pairGain(ctx, i, j);
          w.diagonal(a * rb);
          if (isSolved(ctx.role[j])) w.entry(ctx.row[j], -a * rb);
          continue;
        }
        w.diagonal(a);
        model.continuationTerms(j, [&](Index m, double c) { w.entry(ctx.row[m], -a * c); });
      }
    }
    [[nodiscard]] double source(Index i) const {
      const CorrectionMatrices& L = model.L_;
      const auto all = [](Index, std::int64_t) { return true; };
      if (P.kind[i] != Kind::Fluid) return pressureSource(ctx, i, L.xx[i], L.xy[i], L.yy[i], all);
      if (model.options_.source == CrossPhaseSource::Adjoint)
        return pressureSource(ctx, i, L.xx[i], L.xy[i], L.yy[i], all,
                              [&](std::int64_t k) { return model.adjointWeight(ctx, i, ctx.pairs.j[k]); });
      return pressureSource(ctx, i, L.xx[i], L.xy[i], L.yy[i], all);
    }
    [[nodiscard]] std::int32_t extraRows() const { return 0; }
    [[nodiscard]] bool keepsSymmetry() const { return false; }
    [[nodiscard]] bool oneSidedCouplings() const { return false; }
    [[nodiscard]] bool renumbered() const { return false; }
    void writeExtraRows(PressureRowWriter&) const {}
  } recipe{*this, ctx};
  assembler_.assemble(ctx, L_, recipe, system);
}

void FipContinuation::pressureGradient(const StepContext& ctx, std::span<const double> solution,
                                       std::span<double> gradX, std::span<double> gradY) {
  const Particles& P = ctx.particles;
  const SolvedPressure pressure{ctx, solution};
  const bool symmetric = ctx.scheme.gradient == GradientType::CorrectedSymmetric;
  const auto one = [](std::int64_t) { return 1.0; };
  if (!symmetric) {
    // each FIP's pressure from the solution, once
    contValue_.assign(static_cast<std::size_t>(P.size()), 0.0);
    for (Index k = 0; k < P.size(); ++k)
      if (active_[k]) continuationTerms(k, [&](Index m, double c) { contValue_[k] += c * pressure(m); });
  }
  for (Index i = 0; i < P.size(); ++i) {
    gradX[i] = 0.0;
    gradY[i] = 0.0;
    if (P.kind[i] != Kind::Fluid) continue;
    if (symmetric) {
      // the conservative form needs no FIP: every pair with its reaction (conservative_pairs.hpp)
      const auto all = [](Index, std::int64_t) { return true; };
      addPressureGradient(ctx, L_, pressure, i, P.rho[i], all, one, gradX[i], gradY[i]);
      continue;
    }
    // a wall wetted by the other phase: the flux form of plain multiphase, interface-aware
    const auto same = [&](Index a, std::int64_t k) { return direct(P, a, ctx.pairs.j[k]); };
    const auto weight = [&](std::int64_t k) { return P.rho[i] * seriesInverseDensity(P, ctx.phi, i, ctx.pairs.j[k]); };
    addPressureGradient(ctx, L_, pressure, i, P.rho[i], same, weight, gradX[i], gradY[i]);
    if (!active_[i]) continue;
    // the other-phase neighbours through their FIPs: L_i sum_K V_k (q_k - p_i) grad W_ik
    double sx = 0.0, sy = 0.0;
    const double pi = pressure(i);
    for (std::int64_t k = ctx.pairs.begin(i); k < ctx.pairs.end(i); ++k) {
      const Index j = ctx.pairs.j[k];
      if (direct(P, i, j)) continue;
      const double q = pairContinuation(P, i, j) ? pi + pairGain(ctx, i, j) * (pressure(j) - pi) : contValue_[j];
      const double c = P.V[j] * (q - pi) * ctx.pairs.f[k];
      sx += c * ctx.pairs.dx[k];
      sy += c * ctx.pairs.dy[k];
    }
    gradX[i] += L_.xx[i] * sx + L_.xy[i] * sy;
    gradY[i] += L_.xy[i] * sx + L_.yy[i] * sy;
  }
}

void FipContinuation::pressureGradientTerms(const StepContext& ctx, PressureGradientTerms& terms) const {
  const Particles& P = ctx.particles;
  const bool symmetric = ctx.scheme.gradient == GradientType::CorrectedSymmetric;
  const auto one = [](std::int64_t) { return 1.0; };
  terms.clear(P.size());
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    double sx = 0.0, sy = 0.0;  // the coefficient of p_i
    if (symmetric) {
      const auto all = [](Index, std::int64_t) { return true; };
      addPressureGradientTerms(ctx, L_, i, P.rho[i], all, one, terms, sx, sy);
      terms.add(i, ctx.row[i], sx, sy);
      continue;
    }
    const auto same = [&](Index a, std::int64_t k) { return direct(P, a, ctx.pairs.j[k]); };
    const auto weight = [&](std::int64_t k) { return P.rho[i] * seriesInverseDensity(P, ctx.phi, i, ctx.pairs.j[k]); };
    addPressureGradientTerms(ctx, L_, i, P.rho[i], same, weight, terms, sx, sy);
    if (active_[i]) {
      // L_i sum_K V_k (q_k - p_i) grad W_ik, q_k as pressureGradient reads it
      for (std::int64_t k = ctx.pairs.begin(i); k < ctx.pairs.end(i); ++k) {
        const Index j = ctx.pairs.j[k];
        if (direct(P, i, j)) continue;
        const double c = P.V[j] * ctx.pairs.f[k];
        const double ex = c * (L_.xx[i] * ctx.pairs.dx[k] + L_.xy[i] * ctx.pairs.dy[k]);
        const double ey = c * (L_.xy[i] * ctx.pairs.dx[k] + L_.yy[i] * ctx.pairs.dy[k]);
        if (pairContinuation(P, i, j)) {
          const double g = pairGain(ctx, i, j);
          terms.add(i, ctx.row[j], g * ex, g * ey);
          sx -= g * ex;
          sy -= g * ey;
        } else {
          continuationTerms(j, [&](Index m, double cm) { terms.add(i, ctx.row[m], cm * ex, cm * ey); });
          sx -= ex;
          sy -= ey;
        }
      }
    }
    terms.add(i, ctx.row[i], sx, sy);
  }
}

void FipContinuation::smoothedDensity(const StepContext& ctx, std::span<double> rhoAvg) const {
  fipSmoothedDensity(ctx, aggW_, [&](const Particles& P, Index i, Index j) { return direct(P, i, j); }, rhoAvg);
}

ModelReport FipContinuation::report() const {
  ModelReport r;
  r.extraUnknowns = 0;  // eliminated
  r.interfaceParticles = fips_;
  r.correctionFallbacks = L_.fallbacks;
  return r;
}

}  // namespace fipsph

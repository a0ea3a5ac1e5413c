// The corrected SPH pressure gradient (docs/method.md section 5), shared by every treatment:
//
//   difference:     (grad p)_i = sum_j V_j (p_j - p_i) L_i    grad_i W_ij
//   antisymmetric:  (grad p)_i = sum_j V_j (p_j - p_i) Lbar_ij grad_i W_ij
//   symmetric:      (grad p)_i = sum_j V_j (p_j + p_i) Lbar_ij grad_i W_ij
//
// with Lbar_ij = (L_i + L_j)/2 (an antisymmetric corrected kernel gradient). The difference
// form is exact for linear p on any particle set, free-surface particles included; the
// symmetric form makes pairwise forces equal and opposite (linear momentum conserved to
// round-off) at the price of that consistency; the antisymmetric form (docs/method.md section 5 read
// literally) has neither property and is kept for comparison. Neumann neighbours (dummies, dry
// walls) enter with p_j = p_i + Delta_ij from the wall-pressure treatment and L_j := L_i.
#pragma once

#include <span>

#include "core/gradient_correction.hpp"
#include "core/pressure_gradient_terms.hpp"
#include "core/step_context.hpp"
#include "strategies/conservative_pairs.hpp"
#include "strategies/pressure_poisson_row.hpp"

namespace fipsph {

// Pressure of every particle with a row, from the solution vector (Dirichlet rows solve to 0).
struct SolvedPressure {
  const StepContext& ctx;
  std::span<const double> solution;
  [[nodiscard]] double operator()(Index j) const { return solution[ctx.row[j]]; }
};

// The pair pressure of the symmetric form, P_ij = w_ij p_i + w_ji p_j (conservative_pairs.hpp):
// p_i + p_j in one fluid; across phases weighted so that the lighter particle of a hydrostatic
// pair is in balance (Hu & Adams' weights at theta = 1/2). Symmetric in (i, j), so pair forces
// are equal and opposite.
inline double symmetricPairPressure(const StepContext& ctx, Index i, Index j, double pi, double pj) {
  const double w = conservativePairWeight(ctx, i, j);
  return w * pi + (2.0 - w) * pj;
}

// Adds the contribution of the pairs of i accepted by `include` to (gx, gy). In the difference
// forms each pair is weighted by `weight(k)` (1 for a single fluid; rho_i (1/rho)_ij across
// phases); the symmetric form uses symmetricPairPressure and no weight.
template <class PairFilter, class PairWeight>
void addPressureGradient(const StepContext& ctx, const CorrectionMatrices& L,
                         const SolvedPressure& pressure, Index i, double rhoI,
                         PairFilter include, PairWeight weight, double& gx, double& gy) {
  const Particles& P = ctx.particles;
  const SupportList& pairs = ctx.pairs;
  const bool symmetric = ctx.scheme.gradient == GradientType::CorrectedSymmetric;
  const bool average = ctx.scheme.gradient != GradientType::CorrectedDifference;
  const double pi = pressure(i);
  const double lxxI = L.xx[i], lxyI = L.xy[i], lyyI = L.yy[i];
  double sx = 0.0, sy = 0.0;
  for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
    if (!include(i, k)) continue;
    const Index j = pairs.j[k];
    const bool neumann = ctx.role[j] == PpeRole::Neumann;
    const double pj = neumann ? pi + wallPressureDifference(ctx, i, j, rhoI) : pressure(j);
    const double c = symmetric ? P.V[j] * (neumann ? pj + pi : symmetricPairPressure(ctx, i, j, pi, pj)) * pairs.f[k]
                               : weight(k) * P.V[j] * (pj - pi) * pairs.f[k];  // grad_i W = f (dx, dy)
    if (!average) {  // L_i is applied once, after the sum
      sx += c * pairs.dx[k];
      sy += c * pairs.dy[k];
      continue;
    }
    // Lbar = (L_i + L_j)/2; dummies have no L of their own: L_j := L_i
    const double lxx = neumann ? lxxI : 0.5 * (lxxI + L.xx[j]);
    const double lxy = neumann ? lxyI : 0.5 * (lxyI + L.xy[j]);
    const double lyy = neumann ? lyyI : 0.5 * (lyyI + L.yy[j]);
    sx += c * (lxx * pairs.dx[k] + lxy * pairs.dy[k]);
    sy += c * (lxy * pairs.dx[k] + lyy * pairs.dy[k]);
  }
  if (!average) {
    gx += lxxI * sx + lxyI * sy;
    gy += lxyI * sx + lyyI * sy;
  } else {
    gx += sx;
    gy += sy;
  }
}

// addPressureGradient written as terms (core/pressure_gradient_terms.hpp): the same pairs,
// weights and corrections, each pair's dependence on p_j and p_i emitted instead of summed, the
// wall-pressure differences of Neumann neighbours into the offset. Adds (sx, sy) of i's own
// column to selfX/selfY, which the caller emits once with whatever else multiplies p_i.
template <class PairFilter, class PairWeight>
void addPressureGradientTerms(const StepContext& ctx, const CorrectionMatrices& L, Index i, double rhoI,
                              PairFilter include, PairWeight weight, PressureGradientTerms& terms,
                              double& selfX, double& selfY) {
  const Particles& P = ctx.particles;
  const SupportList& pairs = ctx.pairs;
  const bool symmetric = ctx.scheme.gradient == GradientType::CorrectedSymmetric;
  const bool average = ctx.scheme.gradient != GradientType::CorrectedDifference;
  const double lxxI = L.xx[i], lxyI = L.xy[i], lyyI = L.yy[i];
  for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
    if (!include(i, k)) continue;
    const Index j = pairs.j[k];
    const bool neumann = ctx.role[j] == PpeRole::Neumann;
    const double lxx = !average || neumann ? lxxI : 0.5 * (lxxI + L.xx[j]);
    const double lxy = !average || neumann ? lxyI : 0.5 * (lxyI + L.xy[j]);
    const double lyy = !average || neumann ? lyyI : 0.5 * (lyyI + L.yy[j]);
    const double ex = lxx * pairs.dx[k] + lxy * pairs.dy[k], ey = lxy * pairs.dx[k] + lyy * pairs.dy[k];
    // pair k adds (a_i p_i + a_j p_j + a_0) (ex, ey)
    double ai = 0.0, aj = 0.0, a0 = 0.0;
    const double vf = P.V[j] * pairs.f[k];
    if (neumann) {
      const double delta = wallPressureDifference(ctx, i, j, rhoI);
      if (symmetric) {
        ai = 2.0 * vf;
        a0 = vf * delta;
      } else {
        a0 = weight(k) * vf * delta;
      }
    } else if (symmetric) {
      const double w = conservativePairWeight(ctx, i, j);
      ai = w * vf;
      aj = (2.0 - w) * vf;
    } else {
      aj = weight(k) * vf;
      ai = -aj;
    }
    if (aj != 0.0) terms.add(i, ctx.row[j], aj * ex, aj * ey);
    selfX += ai * ex;
    selfY += ai * ey;
    if (a0 != 0.0) terms.addOffset(i, a0 * ex, a0 * ey);
  }
}

}  // namespace fipsph

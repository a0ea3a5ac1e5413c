// The one PPE loop every treatment shares (docs/method.md section 1, step 5). It writes, for
// every particle row in order,
//   unknown row    sum_j a_ij (p_i - p_j) [+ the treatment's links to its own unknowns] = b_i
//   surface row    S (p_i + delta n . grad p_i) = 0          (half-spacing zero level)
//   Dirichlet row  S p_i = 0                                  (free surface, dry wall)
// and then the treatment's extra unknowns (FIP pressures). What differs between treatments is
// a row recipe, a plain struct that meets the concept PressureRowRecipe below (its members are
// called inside the loop, so keep them inline; see ContinuumModel, FipContinuation and
// FipInterfaceUnknowns). A recipe that misses a member, or gives one the wrong type, does not
// compile.
#pragma once

#include <concepts>
#include <cstdint>
#include <vector>

#include "core/gradient_correction.hpp"
#include "core/step_context.hpp"
#include "solvers/pressure_system.hpp"
#include "strategies/pair_coefficients.hpp"
#include "strategies/pressure_poisson_row.hpp"

namespace fipsph {

template <class R>
concept PressureRowRecipe = requires(R& recipe, const R& view, Index i, std::int64_t k, const RowCoefficients& row,
                                     PressureRowWriter& w) {
  // does pair k enter row i directly?
  { view.sees(i, k) } -> std::same_as<bool>;
  // the density-free weight with which a pair the row does not see still counts in the row's
  // moment (0: it does not; pressure_poisson_row.hpp)
  { view.hiddenKernelCoefficient(k) } -> std::convertible_to<double>;
  // the link's inverse density (1/rho)_ij [m^3/kg]
  { view.beta(i, k) } -> std::convertible_to<double>;
  // the links of row i to the treatment's own unknowns (row: the moment m_i of the row's support)
  recipe.addOwnLinks(i, row, w);
  // b_i of an unknown row (pressureSource) [1/s^2]
  { view.source(i) } -> std::convertible_to<double>;
  // the number of extra unknowns, after the particle rows
  { view.extraRows() } -> std::convertible_to<std::int32_t>;
  // the treatment's own rows are symmetric
  { view.keepsSymmetry() } -> std::same_as<bool>;
  // some links appear in one row only
  { view.oneSidedCouplings() } -> std::same_as<bool>;
  // the extra unknowns moved since the last system
  { view.renumbered() } -> std::same_as<bool>;
  // the extra unknowns' rows, in order
  recipe.writeExtraRows(w);
};

class PressureSystemAssembler {
 public:
  template <PressureRowRecipe RowRecipe>
  void assemble(const StepContext& ctx, const CorrectionMatrices& L, RowRecipe& recipe,
                PressureSystem& system) {
    const Particles& P = ctx.particles;
    const SupportList& pairs = ctx.pairs;
    const std::int32_t extra = recipe.extraRows();
    writer_.begin(system, ctx.particleRows + extra, extra,
                  laplacianKeepsSymmetry(ctx.scheme) && recipe.keepsSymmetry());
    system.oneSidedCouplings = recipe.oneSidedCouplings();
    // a kept preconditioner fits only while every row means the same unknown
    if (recipe.renumbered()) ++system.layout;
    for (Index i = 0; i < P.size(); ++i) {
      if (ctx.row[i] < 0) continue;
      writer_.startRow(ctx.row[i]);
      const auto sees = [&](Index a, std::int64_t k) { return recipe.sees(a, k); };
      const auto weight = [&](std::int64_t k) { return kernelCoefficient(ctx, k); };
      const auto beta = [&](std::int64_t k) { return recipe.beta(i, k); };
      const auto hidden = [&](std::int64_t k) { return recipe.hiddenKernelCoefficient(k); };
      const RowCoefficients row = pressureRowCoefficients(ctx, i, L.xx[i], L.xy[i], L.yy[i],
                                                          weight, beta, sees, hidden, a_);
      for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k)
        if (recipe.sees(i, k)) addPressureLink(writer_, ctx, i, k, a_[k - pairs.begin(i)], P.rho[i]);
      recipe.addOwnLinks(i, row, writer_);
      switch (ctx.role[i]) {
        case PpeRole::Surface: {
          // the treatment's own links are left out of the surface closure (docs/method.md)
          const double scale = writer_.currentDiagonal();
          writer_.resetRow();
          writeSurfaceRow(writer_, ctx, i, L.xx[i], L.xy[i], L.yy[i], scale, sees);
          break;
        }
        case PpeRole::Dirichlet:
        case PpeRole::Neumann:  // a dry wall
          writer_.finishDirichletRow(writer_.currentDiagonal(), P.x[i], P.y[i]);
          break;
        case PpeRole::Solved:
          writer_.diagonal(row.extraDiagonal);
          writer_.addSource(recipe.source(i), P.V[i]);
          writer_.finishRow(P.p[i], P.x[i], P.y[i]);
          break;
      }
    }
    recipe.writeExtraRows(writer_);
    writer_.end();
  }

 private:
  PressureRowWriter writer_;
  std::vector<double> a_;  // coefficients of the row being written
};

}  // namespace fipsph

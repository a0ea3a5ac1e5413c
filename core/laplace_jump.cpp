#include "core/laplace_jump.hpp"

namespace fipsph {

namespace {
double colour(const Particles& P, Index i) { return P.phase[i] == 0 ? 1.0 : 0.0; }
}  // namespace

void LaplaceJump::unknowns(const Particles& P, std::span<const std::int32_t> row,
                           const std::vector<std::int32_t>* extra, std::int32_t numRows, const PressureJump& jump) {
  chi_.assign(static_cast<std::size_t>(numRows), 0.0);
  kappa_.assign(static_cast<std::size_t>(numRows), 0.0);
  const auto set = [&](std::int32_t c, Index i) {
    if (c < 0 || c >= numRows) return;
    chi_[c] = colour(P, i);
    kappa_[c] = jump.kappa[i];
  };
  for (Index i = 0; i < P.size(); ++i) {
    set(row[i], i);
    if (extra && i < static_cast<Index>(extra->size())) set((*extra)[i], i);
  }
}

void LaplaceJump::addToRows(const Particles& P, std::span<const std::int32_t> row,
                            const std::vector<std::int32_t>* extra, const PressureJump& jump, PressureSystem& system) {
  unknowns(P, row, extra, system.numRows, jump);
  for (std::int32_t r = 0; r < system.numRows; ++r) {
    double b = 0.0;
    for (std::int64_t e = system.rowPtr[r]; e < system.rowPtr[r + 1]; ++e) {
      const std::int32_t c = system.col[e];
      if (chi_[c] == chi_[r]) continue;
      b += system.val[e] * jump.sigma * 0.5 * (kappa_[r] + kappa_[c]) * (chi_[c] - chi_[r]);
    }
    system.rhs[r] += b;
  }
}

void LaplaceJump::acceleration(InterfaceModel& model, const StepContext& ctx, const PressureSystem& system,
                               const std::vector<std::int32_t>* extra, const PressureJump& jump,
                               std::span<double> ax, std::span<double> ay) {
  const Particles& P = ctx.particles;
  const Index n = P.size();
  const std::size_t rows = static_cast<std::size_t>(system.numRows);
  unknowns(P, ctx.row, extra, system.numRows, jump);
  g0x_.resize(static_cast<std::size_t>(n));
  g0y_.resize(static_cast<std::size_t>(n));
  gx_.resize(static_cast<std::size_t>(n));
  gy_.resize(static_cast<std::size_t>(n));
  // L(v) = G(v) - G(0): the gradient's linear part (a wall's extrapolated pressure may add a
  // part that does not depend on the solution)
  field_.assign(rows, 0.0);
  model.pressureGradient(ctx, field_, g0x_, g0y_);
  for (Index i = 0; i < n; ++i) {
    ax[i] = 0.0;
    ay[i] = 0.0;
  }
  // sum_c K_ic kappa_ic (chi_c - chi_i)
  //   = (1/2) [kappa_i (L(chi)_i - chi_i L(1)_i) + L(kappa chi)_i - chi_i L(kappa)_i]
  // each field's gradient is added with its particle-wise factor
  const auto addGradientOf = [&](auto value, auto factor) {
    for (std::size_t c = 0; c < rows; ++c) field_[c] = value(c);
    model.pressureGradient(ctx, field_, gx_, gy_);
    for (Index i = 0; i < n; ++i) {
      if (P.kind[i] != Kind::Fluid) continue;
      const double s = factor(i);
      ax[i] += s * (gx_[i] - g0x_[i]);
      ay[i] += s * (gy_[i] - g0y_[i]);
    }
  };
  const auto chiOf = [&](Index i) { return colour(P, i); };
  addGradientOf([&](std::size_t c) { return chi_[c]; }, [&](Index i) { return jump.kappa[i]; });
  addGradientOf([](std::size_t) { return 1.0; }, [&](Index i) { return -chiOf(i) * jump.kappa[i]; });
  addGradientOf([&](std::size_t c) { return kappa_[c] * chi_[c]; }, [](Index) { return 1.0; });
  addGradientOf([&](std::size_t c) { return kappa_[c]; }, [&](Index i) { return -chiOf(i); });
  for (Index i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double s = 0.5 * jump.sigma / P.rho[i];
    ax[i] *= s;
    ay[i] *= s;
  }
}

}  // namespace fipsph

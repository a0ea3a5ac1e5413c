// Uniform gravity f = g.
#pragma once

#include "core/effects/effect.hpp"

namespace fipsph {

class Gravity final : public Effect {
 public:
  Gravity(double gx, double gy) : gx_(gx), gy_(gy) {}
  [[nodiscard]] std::string_view name() const override { return "gravity"; }
  [[nodiscard]] LedgerStage ledgerStage() const override { return LedgerStage::BodyForce; }
  void accumulate(const EffectContext& ctx, std::span<double> ax,
                  std::span<double> ay) const override;
  void addConservativeForce(BodyForce& f) const override {
    f.gx += gx_;
    f.gy += gy_;
  }
  // A particle starting from rest must not fall more than alpha_dt d in one step:
  // dt <= sqrt(2 alpha_dt d / |g|).
  [[nodiscard]] double timeStepLimit(double d, double courant) const override;

 private:
  double gx_, gy_;  // [m/s^2]
};

}  // namespace fipsph

// Central force f = -Omega^2 (x - c) (the oscillating drop of Monaghan & Rafiee 2013).
#pragma once

#include "core/effects/effect.hpp"

namespace fipsph {

class CentralForce final : public Effect {
 public:
  // radius: the largest distance of fluid from the centre at the start [m], for the dt cap.
  CentralForce(double omega, double cx, double cy, double radius)
      : omega2_(omega * omega), cx_(cx), cy_(cy), radius_(radius) {}
  [[nodiscard]] std::string_view name() const override { return "central_force"; }
  [[nodiscard]] LedgerStage ledgerStage() const override { return LedgerStage::BodyForce; }
  void accumulate(const EffectContext& ctx, std::span<double> ax,
                  std::span<double> ay) const override;
  // A scene has at most one central force, so its centre is the body force's.
  void addConservativeForce(BodyForce& f) const override {
    f.omega2 += omega2_;
    f.cx = cx_;
    f.cy = cy_;
  }
  // As for gravity with g -> Omega^2 R (docs/method.md section 1, step 8).
  [[nodiscard]] double timeStepLimit(double d, double courant) const override;

 private:
  double omega2_;    // [1/s^2]
  double cx_, cy_;   // [m]
  double radius_;    // [m]
};

}  // namespace fipsph

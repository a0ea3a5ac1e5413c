// A minimal effect, as a researcher adds one: this one file, nothing else in the library. A
// linear drag a = -k u on every fluid particle, which a scene names as `effects.drag: {k: 2}`.
// The spec's member initialisers are the defaults, the block binds each field to a member
// (its unit, range and doc give the messages, the resolved scene's comments and the docs
// table), and the one registerEffect line makes the parser, the writer, the docs and
// buildEffects know it (core/effects/effect_registry.hpp).
#pragma once

#include <memory>

#include "core/effects/effect_registry.hpp"

namespace fipsph::example {

struct DragSpec {
  double k = 1.0;  // the drag rate [1/s]
};

inline scene_detail::Block<DragSpec> dragBlock() {
  using namespace scene_detail;
  return {.comment = "linear drag a = -k u",
          .fields = {number("k", &DragSpec::k, positive("1/s"), "the drag rate k in a = -k u")}};
}

class Drag final : public Effect {
 public:
  explicit Drag(double k) : k_(k) {}
  [[nodiscard]] std::string_view name() const override { return "drag"; }
  void accumulate(const EffectContext& ctx, std::span<double> ax, std::span<double> ay) const override {
    const Particles& P = ctx.particles;
    for (Index i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::Fluid) continue;
      ax[i] -= k_ * P.u[i];
      ay[i] -= k_ * P.v[i];
    }
  }
  // the predictor's explicit step on du/dt = -k u stays monotone for dt <= 1/k
  [[nodiscard]] double timeStepLimit(double, double) const override { return 1.0 / k_; }

 private:
  double k_;  // [1/s]
};

inline const bool kDragRegistered = registerEffect<DragSpec>(
    "drag", dragBlock(), [](const DragSpec& s, const EffectBuildContext&) { return std::make_unique<Drag>(s.k); });

}  // namespace fipsph::example

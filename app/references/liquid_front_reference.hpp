// reference.type = liquid_front: tracks the dam-break front of the densest fluid
// (liquid_front.hpp) where no published data exist (the gas-liquid dam break, docs/cases.md 3.4:
// the FIP paper shows snapshots only). Columns: front_x [m] and, with reference.column_width a,
// front_Z = (x_front + d/2 - x_wall) / a; front_x_continuous [m]: where the liquid layer along
// the floor ends (floor_front.hpp), less d/2 so that it reads as a particle centre like front_x.
// It compares with nothing, so its "errors" are the
// measures a later comparison needs: the front at the end and the time it reached the far wall.
#pragma once

#include <memory>

#include "app/references/reference.hpp"

namespace fipsph {

class FloorFront;

class LiquidFrontReference final : public Reference {
 public:
  LiquidFrontReference(const Scene& scene, const StateView& state);
  ~LiquidFrontReference() override;
  [[nodiscard]] std::vector<std::string> columns() const override {
    return {"front_x", "front_Z", "front_x_continuous"};
  }
  void sample(const StateView& state, std::vector<double>& values) override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> errors() const override;
  void saveState(StateArchive& archive, const std::string& prefix) const override;
  void restoreState(const StateArchive& archive, const std::string& prefix) override;

 private:
  double a_ = 0.0, xWall_ = 0.0, d_ = 0.0, xFar_ = 0.0;
  std::uint8_t phase_ = 0;
  double frontFinal_ = 0.0, impactTime_ = -1.0;
  std::unique_ptr<FloorFront> floor_;
};

}  // namespace fipsph

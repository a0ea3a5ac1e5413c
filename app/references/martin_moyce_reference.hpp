// Dam-break front against Martin & Moyce (1952), docs/cases.md 3.5: Z = x_front / a against
// T = t sqrt(2 g / a), for a column a wide and 2a high. x_front is measured from the wall the
// column stands against to the leading edge of the densest fluid (liquid_front.hpp) plus d/2,
// so Z(0) = 1. The
// error is max |Z_sim - Z_MM| over the data points with T <= 2.5 that the run has reached.
// A column that is not twice as high as wide, or whose width is not column_width, is refused.
// The continuous front (floor_front.hpp) is reported beside it, with its own error.
#pragma once

#include <memory>

#include "app/references/reference.hpp"

namespace fipsph {

class FloorFront;

class MartinMoyceReference final : public Reference {
 public:
  MartinMoyceReference(const Scene& scene, const StateView& state);
  ~MartinMoyceReference() override;
  // front_Z: the leading particle (liquid_front.hpp); front_Z_continuous: the end of the liquid
  // layer along the floor (floor_front.hpp). front_error_* use the first, *_continuous the second.
  [[nodiscard]] std::vector<std::string> columns() const override {
    return {"front_T", "front_Z", "front_Z_continuous"};
  }
  void sample(const StateView& state, std::vector<double>& values) override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> errors() const override;
  void saveState(StateArchive& archive, const std::string& prefix) const override;
  void restoreState(const StateArchive& archive, const std::string& prefix) override;

  // The published data points (T, Z), a = 2.25 in.
  static const std::vector<std::pair<double, double>>& data();
  [[nodiscard]] const std::vector<double>& sampledT() const { return T_; }
  [[nodiscard]] const std::vector<double>& sampledZ() const { return Z_; }

 private:
  // Refuses a column the data are not for (std::invalid_argument naming the field).
  void checkColumn(double width, double height) const;
  double a_ = 0.0, g_ = 9.81, xWall_ = 0.0, d_ = 0.0;
  std::uint8_t phase_ = 0;
  std::vector<double> T_, Z_, Zc_;
  std::unique_ptr<FloorFront> floor_;
};

}  // namespace fipsph

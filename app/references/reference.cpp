#include "app/references/reference.hpp"

#include <fmt/format.h>
#include <stdexcept>

#include "app/references/bubble_tracker.hpp"
#include "app/references/drop_ellipse_reference.hpp"
#include "app/references/hydrostatic_reference.hpp"
#include "app/references/liquid_front_reference.hpp"
#include "app/references/martin_moyce_reference.hpp"

namespace fipsph {

namespace {
// Reports no error: for scenes without an exact or published reference.
class NoReference final : public Reference {
 public:
  [[nodiscard]] std::string_view name() const override { return "none"; }
  [[nodiscard]] std::vector<std::string> columns() const override { return {}; }
  void sample(const StateView&, std::vector<double>&) override {}
  [[nodiscard]] std::vector<std::pair<std::string, double>> errors() const override { return {}; }
};
}  // namespace

std::unique_ptr<Reference> makeReference(const Scene& scene, const StateView& state) {
  const std::string& t = scene.reference.type;
  if (t == "none") return std::make_unique<NoReference>();
  if (t == "hydrostatic") return std::make_unique<HydrostaticReference>(scene, state);
  if (t == "martin_moyce") return std::make_unique<MartinMoyceReference>(scene, state);
  if (t == "drop_ellipse") return std::make_unique<DropEllipseReference>(scene, state);
  if (t == "liquid_front") return std::make_unique<LiquidFrontReference>(scene, state);
  if (t == "bubbles") return std::make_unique<BubbleTracker>(scene, state);
  throw std::invalid_argument(fmt::format(
      "reference.type = '{}': allowed: none, hydrostatic, martin_moyce, drop_ellipse, "
      "liquid_front, bubbles", t));
}

}  // namespace fipsph

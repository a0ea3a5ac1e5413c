// References are registered once (app/references/reference.cpp): the scene reference's table is
// generated from the registry, and a name it does not have is refused with where the scene
// wrote it, the registered names and the closest one.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "app/references/reference.hpp"
#include "app/run/run.hpp"
#include "core/scene/scene_parser.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/generated_docs.hpp"
#include "tests/support/run_case.hpp"
#include "tests/support/setup_error.hpp"

using namespace fipsph;

namespace {

const std::string kScene = testing::kOneFluidScene + R"(effects:
  gravity: {}
reference:
  type: colagrossi
)";

using testing::setupError;

}  // namespace

TEST_CASE("docs/scene-reference.md carries the generated reference table", "[reference][docs]") {
  const std::string page = std::string(FIPSPH_SOURCE_DIR) + "/docs/scene-reference.md";
  CHECK(testing::checkGeneratedSection(page, "<!-- generated: references (app/references/reference.cpp, referencesMarkdown) -->",
                                       "<!-- end generated: references -->", referencesMarkdown()) == "");
  const std::string written = testing::readWhole(page);
  for (const ReferenceEntry& r : references()) CHECK(written.find("| `" + r.name + "` | " + r.summary + " |") != std::string::npos);
}

TEST_CASE("an unknown reference is refused with where it was written and the names and a suggestion", "[reference]") {
  CHECK(setupError(kScene) ==
        "t.yaml:8:9: reference.type = 'colagrossi': must be one of none, hydrostatic, martin_moyce, "
        "drop_ellipse, liquid_front, bubbles, interfacial_wave, static_drop, rising_bubble");
  CHECK_THAT(setupError(kScene, {"reference.type=hydrostatc"}),
             Catch::StartsWith("--set reference.type=hydrostatc: reference.type = 'hydrostatc'") &&
                 Catch::EndsWith("(did you mean 'hydrostatic'?)"));
}

TEST_CASE("martin_moyce without column_width is refused naming the field", "[reference]") {
  CHECK_THAT(setupError(kScene, {"reference.type=martin_moyce"}),
             Catch::StartsWith("reference.column_width: is missing") && Catch::Contains("martin_moyce"));
}

// Martin & Moyce's data are for a column twice as high as wide (docs/cases.md 3.5): kScene's
// 0.5 m square column is refused, the same fluid as a 0.25 m x 0.5 m column is accepted with
// its own width only (d = 0.05 m: a may be off by 2 % of the width plus one spacing).
TEST_CASE("martin_moyce refuses a column the data are not for", "[reference]") {
  CHECK(setupError(kScene, {"reference.type=martin_moyce", "reference.column_width=0.5"}) ==
        "reference.type = martin_moyce: the liquid column is 0.5 m wide and 0.5 m high (height / width 1); "
        "Martin & Moyce's data in fipsph are for a column twice as high as wide (n^2 = 2: height / width "
        "1.6..2.4 at this spacing); for another column use reference.type = liquid_front (the front without data)");
  const std::vector<std::string> tall = {"reference.type=martin_moyce", "fluids.0.region.rectangle.max=[0.25,0.5]"};
  auto with = [&](std::string width) {
    std::vector<std::string> sets = tall;
    sets.push_back("reference.column_width=" + width);
    return setupError(kScene, sets);
  };
  CHECK(with("0.25") == "(no error)");
  CHECK(with("0.2") == "(no error)");  // 0.05 m off: within 2 % of the width plus d
  CHECK(with("0.15") ==
        "reference.column_width = 0.15 m: the liquid column is 0.25 m wide (its particles span 0.2 m plus one "
        "spacing d = 0.05 m); Z = x_front / a needs the column's own width (allowed: 0.195..0.305 m)");
}

// reference.phase names the fluid a reference measures; a name no fluid has is refused with
// the scene's fluids (the drop of a light core in a heavy annulus is named, not guessed).
TEST_CASE("reference.phase must name one of the scene's fluids", "[reference]") {
  const std::string drop = testing::readWhole(testing::experimentScene("oscillating_drop"));
  CHECK(setupError(drop, {"reference.phase=core"}) == "(no error)");
  CHECK(setupError(drop, {"reference.phase=annulus"}) == "(no error)");
  CHECK(setupError(drop, {"reference.phase=cor"}) ==
        "reference.phase = 'cor': no fluid of this scene has that name (reference.type = drop_ellipse measures "
        "the fluid it names; the fluids: core, annulus)");
  // a drop phase one particle row thick has no semi-axis to measure
  CHECK(setupError(drop, {"reference.phase=core", "fluids.0.region={rectangle: {min: [1.5, 0.0], max: [2.0, 0.04]}}"}) ==
        "reference.type = drop_ellipse: the drop's fluid 'core' has its particles on one line; the semi-axes need a "
        "drop several particles across in x and in y (reference.phase names the drop)");
  CHECK(setupError(kScene, {"reference.type=liquid_front", "reference.phase=air"}) ==
        "reference.phase = 'air': no fluid of this scene has that name (reference.type = liquid_front measures "
        "the fluid it names; the fluids: water)");
}

// interfacial_wave measures the first sloshing mode of a layer under gravity (docs/cases.md
// 3.6): kScene's flat column has no mode to measure, a sideways gravity no linear theory, and
// both are refused naming why; the column's top shaped as 0.05 cos(pi x / 0.5) is accepted.
TEST_CASE("interfacial_wave refuses a flat layer and a sideways gravity", "[reference]") {
  CHECK_THAT(setupError(kScene, {"reference.type=interfacial_wave"}),
             Catch::StartsWith("reference.type = interfacial_wave: the interface is not displaced"));
  CHECK_THAT(setupError(kScene, {"reference.type=interfacial_wave", "effects.gravity.g=[1.0, -9.81]"}),
             Catch::StartsWith("reference.type = interfacial_wave: needs gravity along -y"));
  const std::string wavy = "fluids.0.region={expression: \"y < 0.4 + 0.05*cos(pi*x/0.5)\", bounds: {min: [0, 0], max: [0.5, 0.5]}}";
  CHECK(setupError(kScene, {"reference.type=interfacial_wave", wavy}) == "(no error)");
}

// References are registered once (app/references/reference.cpp): the scene reference's table is
// generated from the registry, and a name it does not have is refused with where the scene
// wrote it, the registered names and the closest one.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "app/references/reference.hpp"
#include "app/run/run.hpp"
#include "core/scene/scene_parser.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/generated_docs.hpp"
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

TEST_CASE("an unknown reference is refused with where it was written, the names and a suggestion", "[reference]") {
  CHECK(setupError(kScene) ==
        "t.yaml:8:9: reference.type = 'colagrossi': must be one of none, hydrostatic, martin_moyce, "
        "drop_ellipse, liquid_front, bubbles");
  CHECK_THAT(setupError(kScene, {"reference.type=hydrostatc"}),
             Catch::StartsWith("--set reference.type=hydrostatc: reference.type = 'hydrostatc'") &&
                 Catch::EndsWith("(did you mean 'hydrostatic'?)"));
}

TEST_CASE("martin_moyce without column_width is refused naming the field", "[reference]") {
  CHECK_THAT(setupError(kScene, {"reference.type=martin_moyce"}),
             Catch::StartsWith("reference.column_width: is missing") && Catch::Contains("martin_moyce"));
  CHECK(setupError(kScene, {"reference.type=martin_moyce", "reference.column_width=0.2"}) == "(no error)");
}

// Treatment options are declared once (strategies/model_options.hpp): the scene reference's
// table is generated from the declarations, and a bad option is reported with where the scene
// wrote it, the value and what is allowed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/scene/scene_parser.hpp"
#include "strategies/registry.hpp"

using namespace fipsph;

namespace {
const char* kBegin = "<!-- generated: model options (strategies/registry.cpp, modelOptionsMarkdown) -->\n";
const char* kEnd = "<!-- end generated: model options -->";

std::string read(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kScene = R"(name: t
resolution: 0.05
fluids:
  - {name: water, density: 1000, region: {rectangle: {min: [0, 0], max: [0.5, 0.5]}}}
  - {name: air, density: 1, region: {rectangle: {min: [0, 0.5], max: [0.5, 1]}}}
interface:
  model: fip
  options: {row: sideways}
)";

std::string modelError(const Scene& s) {
  try {
    (void)makeInterfaceModel(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("docs/scene-reference.md carries the generated model-option table", "[model_options]") {
  const std::string doc = read(std::string(FIPSPH_SOURCE_DIR) + "/docs/scene-reference.md");
  const auto b = doc.find(kBegin), e = doc.find(kEnd);
  REQUIRE(b != std::string::npos);
  REQUIRE(e != std::string::npos);
  const std::string written = doc.substr(b + std::string(kBegin).size(), e - b - std::string(kBegin).size());
  const std::string generated = modelOptionsMarkdown();
  if (written != generated) {
    // what the page should hold, to copy between the markers
    const auto out = std::filesystem::path(FIPSPH_BINARY_DIR) / "model-options.generated.md";
    std::ofstream(out) << generated;
    FAIL("docs/scene-reference.md is out of date: paste " << out.string() << " between its markers");
  }
  for (const TreatmentEntry& t : treatments())
    for (const ModelOption& o : t.options()) CHECK(written.find("| `" + t.name + "` | `" + o.key + "` |") != std::string::npos);
}

TEST_CASE("a bad model option names where it was written, the value and the allowed ones", "[model_options]") {
  const Scene s = loadSceneFromText(kScene, "t.yaml", {});
  const std::string e = modelError(s);
  CHECK_THAT(e, Catch::StartsWith("t.yaml:8:") && Catch::Contains("interface.options.row = 'sideways'") &&
                    Catch::Contains("flux_balance, flux_continuity, split_source, stiff_interface"));
  const Scene o = loadSceneFromText(kScene, "t.yaml", {"interface.options.row=upward"});
  CHECK_THAT(modelError(o), Catch::StartsWith("--set interface.options.row=upward") && Catch::Contains("'upward'"));
  const Scene k = loadSceneFromText(kScene, "t.yaml", {"interface.options={rows: flux_balance}"});
  CHECK_THAT(modelError(k), Catch::Contains("interface.options.rows: unknown option of interface.model = fip") &&
                                Catch::Contains("allowed: row, correction"));
  const Scene n = loadSceneFromText(kScene, "t.yaml", {"interface.options={stiffness: -2}"});
  CHECK_THAT(modelError(n), Catch::Contains("interface.options.stiffness = -2: must be a finite number > 0"));
  const Scene single = loadSceneFromText(kScene, "t.yaml", {"interface.model=single_phase", "interface.options={row: flux_balance}"});
  CHECK_THAT(modelError(single), Catch::Contains("unknown option of interface.model = single_phase; allowed: none"));
}

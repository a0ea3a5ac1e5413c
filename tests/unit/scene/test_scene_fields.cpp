// Every scene field is declared once (core/scene/scene_schema.cpp): the tables of
// docs/scene-reference.md are generated from the declarations, and the parser's messages say
// what the declaration (and so the page) says is allowed.
#include <catch2/catch.hpp>

#include <string>

#include "core/scene/scene_parser.hpp"
#include "tests/support/scenes.hpp"
#include "core/scene/scene_schema.hpp"
#include "tests/support/generated_docs.hpp"
#include "tests/unit/scene/scene_test_util.hpp"

using namespace fipsph;
using namespace fipsph::scene_detail;

namespace {

const std::string& kScene = testing::kOneFluidScene;

// For each number field of `block` with a finite lower bound: --set it far below the bound and
// expect the message to carry the declaration's `allowed` text. Returns the fields tried.
template <class B>
int expectDeclaredRanges(const Block<B>& block) {
  int tried = 0;
  for (const Field<B>& f : block.fields) {
    if (f.type != "number" && f.type != "integer") continue;
    if (f.allowed.find(">") == std::string::npos && f.allowed.find(" in ") == std::string::npos) continue;
    const std::string path = block.path + "." + f.key;
    const std::string errors = test::errorText(kScene, {path + "=-1000000"});
    INFO(path << ": " << errors);
    CHECK(errors.find("--set " + path + "=-1000000: ") != std::string::npos);
    CHECK(errors.find("must be " + f.allowed) != std::string::npos);
    ++tried;
  }
  return tried;
}

}  // namespace

TEST_CASE("docs/scene-reference.md carries the generated field tables", "[scene][docs]") {
  const std::string page = std::string(FIPSPH_SOURCE_DIR) + "/docs/scene-reference.md";
  for (const auto& [section, table] : sceneFieldTables()) {
    INFO(section);
    CHECK(testing::checkGeneratedSection(page, "<!-- generated: scene fields: " + section + " (core/scene/scene_schema.cpp) -->",
                                         "<!-- end generated: scene fields -->", table) == "");
  }
}

TEST_CASE("a value out of a field's declared range is refused with the declared range", "[scene]") {
  int tried = 0;
  tried += expectDeclaredRanges(schemeBlock());
  tried += expectDeclaredRanges(timeBlock());
  tried += expectDeclaredRanges(outputBlock());
  tried += expectDeclaredRanges(guardBlock());
  tried += expectDeclaredRanges(solverBlock());
  CHECK(tried >= 25);  // every bounded number of these blocks
}

TEST_CASE("every declared field of a block is written by toYaml and read back", "[scene]") {
  const Scene s = loadSceneFromText(kScene, "t.yaml");
  const std::string yaml = toYaml(s);
  for (const Field<SchemeSpec>& f : schemeBlock().fields) {
    const auto dot = f.key.find('.');
    const std::string leaf = dot == std::string::npos ? f.key : f.key.substr(dot + 1);
    CHECK(yaml.find("  " + leaf + ": ") != std::string::npos);
  }
  for (const Field<TimeSpec>& f : timeBlock().fields) CHECK(yaml.find("  " + f.key + ": ") != std::string::npos);
  const Scene back = loadSceneFromText(yaml, "resolved.yaml");
  const std::string again = toYaml(back);
  CHECK(again.substr(again.find('\n')) == yaml.substr(yaml.find('\n')));  // the first line names the source
}

TEST_CASE("a renamed choice is read with a note and the allowed list names only current words", "[scene]") {
  const Scene s = loadSceneFromText(kScene + "scheme: {stabilisation: shift}\n", "t.yaml");
  CHECK(s.scheme.stabilisation == StabilisationType::DsPositions);
  const std::string errors = test::errorText(kScene + "scheme: {stabilisation: shove}\n");
  CHECK(errors.find("must be one of none, ds, ads, ds_positions") != std::string::npos);
  CHECK(errors.find("shift") == std::string::npos);
}

// Small inputs cannot cost unbounded memory or time: a scene is at most 1 MiB, expands to at
// most 100,000 YAML nodes (nested aliases multiply), and a resolution whose particles cannot fit
// in the available memory is refused naming `resolution` before anything is allocated.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>

#include "core/scene/scene_parser.hpp"
#include "tests/support/scenes.hpp"
#include "tests/unit/scene/scene_test_util.hpp"

using namespace fipsph;

namespace {
const std::string& kScene = testing::kOneFluidScene;
}  // namespace

TEST_CASE("a scene larger than 1 MiB is refused without being parsed", "[scene][limits]") {
  const std::string big = kScene + "description: \"" + std::string(1u << 20, 'x') + "\"\n";
  CHECK_THAT(test::errorText(big), Catch::Contains("larger than 1048576 bytes (1 MiB)"));
  CHECK_THAT(test::errorText(std::string(2u << 20, '\0')), Catch::Contains("larger than 1048576 bytes"));
}

TEST_CASE("nested aliases that expand past 100000 nodes are refused quickly", "[scene][limits]") {
  std::string s = kScene + "solver:\n  belos:\n    a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i <= 8; ++i) {  // 10^9 nodes once expanded
    s += "    a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) s += (k ? ", *a" : "*a") + std::to_string(i - 1);
    s += "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  CHECK_THAT(test::errorText(s), Catch::Contains("expands to more than 100000 YAML nodes"));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5.0);
  // three levels (1,000 nodes) are fine
  std::string small = kScene + "solver:\n  preconditioner_params:\n    a0: &a0 {x: 1.0}\n    a1: {b: *a0, c: *a0}\n";
  CHECK_NOTHROW(loadSceneFromText(small, "t.yaml"));
}

TEST_CASE("a resolution whose particles cannot fit in memory is refused naming it", "[scene][limits]") {
  // 0.5 m x 0.5 m at d = 1e-5 m: 2.5e9 particles, 10 TB at 4 KiB each
  const std::string e = test::errorText(kScene, {"resolution=1e-5"});
  CHECK_THAT(e, Catch::Contains("--set resolution=1e-5: gives up to 2.5e+09 particles") &&
                    Catch::Contains("GiB of memory is available"));
}

TEST_CASE("a second YAML document in the scene file is refused and not ignored", "[scene][limits]") {
  CHECK_THAT(test::errorText(kScene + "---\nname: other\n"), Catch::Contains("bad.yaml:6:1: the file holds 2 YAML documents"));
}

// yaml-cpp reads a ',' after a top-level flow collection as endless empty documents; collecting
// them all took every byte of memory (24 GB, then the kernel's kill) before the document count
// was checked. Refused at the comma, in bounded memory.
TEST_CASE("a stray comma after a flow collection is refused at the comma", "[scene][limits]") {
  CHECK_THAT(test::errorText("{name: a},\n"), Catch::Contains("bad.yaml:1:10: the file goes on after its first YAML document"));
  // inside a block map the same comma is a syntax error
  CHECK_THAT(test::errorText(kScene + "walls: [{box: {min: [0, 0], max: [1, 1]}}],\n"),
             Catch::Contains("bad.yaml:5:43: YAML syntax error"));
}

TEST_CASE("strings that are not UTF-8 are refused where they were written", "[scene][limits]") {
  CHECK_THAT(test::errorText(kScene + "description: \"caf\xe9\"\n"),
             Catch::Contains("bad.yaml:5:14: field 'description': is not valid UTF-8 text"));
  CHECK_THAT(test::errorText(kScene + "description: \"\xed\xa0\x80\"\n"), Catch::Contains("not valid UTF-8"));  // a surrogate
  CHECK_THAT(test::errorText(kScene + "description: \"\xc0\xaf\"\n"), Catch::Contains("not valid UTF-8"));      // overlong '/'
  CHECK(loadSceneFromText(kScene + "description: \"caf\xc3\xa9, \xe2\x88\x87p\"\n", "t.yaml").description == "caf\xc3\xa9, \xe2\x88\x87p");
}

TEST_CASE("regions nested 30 deep are read and 33 deep are refused as regions", "[scene][limits]") {
  const auto nested = [](int depth) {
    std::string r = "{rectangle: {min: [0, 0], max: [0.5, 0.5]}}";
    for (int k = 0; k < depth; ++k) r = "{union: [" + r + "]}";
    return "name: t\nresolution: 0.05\nfluids:\n  - {name: water, density: 1000, region: " + r + "}\n";
  };
  CHECK_NOTHROW(loadSceneFromText(nested(30), "t.yaml"));
  CHECK_THAT(test::errorText(nested(33)), Catch::Contains("regions nest deeper than 32"));
}

TEST_CASE("a name too long for a file name is refused by validation and not by the run", "[scene][limits]") {
  const std::string scene = "name: " + std::string(250, 'n') + "\nresolution: 0.05\nfluids:\n"
                            "  - {name: water, density: 1000, region: {rectangle: {min: [0, 0], max: [0.5, 0.5]}}}\n";
  CHECK_THAT(test::errorText(scene), Catch::Contains("field 'name'") && Catch::Contains("is 250 characters long: at most 100"));
  CHECK_NOTHROW(loadSceneFromText(kScene, "t.yaml", {"name=" + std::string(100, 'n')}));
}

TEST_CASE("a resolution so large that the particle count overflows is refused naming it", "[scene][limits]") {
  const std::string e = test::errorText(kScene + "walls:\n  - box: {min: [0, 0], max: [0.5, 0.5]}\n", {"resolution=1e308"});
  CHECK_THAT(e, Catch::Contains("--set resolution=1e308: gives a particle count that is not a finite number"));
  CHECK_THAT(e, !Catch::Contains("inf particles"));
}

TEST_CASE("an error in a long expression quotes a short part of it", "[scene][limits]") {
  std::string sum;
  for (int k = 0; k < 3000; ++k) sum += "x+";
  const auto scene = [](const std::string& e) {
    return "name: t\nresolution: 0.05\nfluids:\n  - {name: water, density: 1000, region: {expression: \"" + e +
           "\", bounds: {min: [0, 0], max: [0.5, 0.5]}}}\n";
  };
  const std::string syntax = test::errorText(scene(sum + "*"));
  CHECK_THAT(syntax, Catch::Contains("marked: \"...x+x+x+") && Catch::Contains("[*]\""));
  CHECK(syntax.size() < 600);
  const std::string value = test::errorText(scene(sum + "sqrt(x-1)"));
  CHECK_THAT(value, Catch::Contains("evaluates to nan"));
  CHECK(value.size() < 600);
}

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <limits>
#include <regex>
#include <string>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "app/io/manifest.hpp"
#include "io_test_dir.hpp"

using namespace fipsph::io;
using namespace fipsph::io::test;

namespace {

// A scene with what a naive embedding gets wrong: a comment, quotes, a colon in a value, a
// blank line inside, deeper indentation, a tab in a string, "---" and "..." lines.
const std::string kScene =
    "# oscillating drop\n"
    "name: \"drop: 'two-fluid'\"\n"
    "fluids:\n"
    "  - {name: water, rho: 1000.0}\n"
    "\n"
    "  - name: oil\n"
    "    rho: 800.0   # kg/m^3\n"
    "note: \"a\\tb\"\n"
    "text: |\n"
    "  ---\n"
    "  ...\n";

RunManifest sampleManifest() {
  RunManifest m;
  m.sceneYaml = kScene;
  m.libraryVersions = "Trilinos 13.2.0, Eigen 3.4.0";
  m.buildType = "Release";
  m.commandLine = {"fipsph", "run", "scene file.yaml", "--out", "it's \"here\""};
  m.summary = {{"steps", std::int64_t{1200}},
               {"wall_seconds.ppe_solve", 0.1 + 0.2},
               {"error.L2", 1e-5},
               {"error.max", std::numeric_limits<double>::infinity()},
               {"mismatch", std::numeric_limits<double>::quiet_NaN()},
               {"dt_min", 100.0},
               {"reference", std::string("Monaghan & Rafiee 2013: \"T = 1.24 s\"")}};
  return m;
}

bool isIsoUtc(const std::string& s) {
  static const std::regex re(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z)");
  return std::regex_match(s, re);
}

}  // namespace

TEST_CASE("Manifest: running at start and completed at end with every key parsing", "[io][manifest]") {
  const auto dir = freshDir("manifest");
  const auto file = dir / "manifest.yaml";
  RunManifest m = sampleManifest();

  writeManifest(file, m);
  {
    const YAML::Node y = YAML::LoadFile(file.string());
    CHECK(y["status"].as<std::string>() == "running");
    CHECK(y["end_time"].IsNull());
    CHECK(isIsoUtc(y["start_time"].as<std::string>()));
  }

  m.finish(RunStatus::Broke, "broke at t = 0.5 s, step 100, because dt collapsed");
  writeManifest(file, m);
  CHECK_FALSE(std::filesystem::exists(dir / "manifest.yaml.tmp"));
  const YAML::Node y = YAML::LoadFile(file.string());

  CHECK(y["status"].as<std::string>() == "broke");
  CHECK(y["reason"].as<std::string>() == "broke at t = 0.5 s, step 100, because dt collapsed");
  CHECK(isIsoUtc(y["end_time"].as<std::string>()));
  CHECK(y["wall_seconds"].as<double>() >= 0.0);

  // The scene, verbatim, and still a scene when parsed.
  CHECK(y["scene"].as<std::string>() == kScene);
  const YAML::Node scene = YAML::Load(y["scene"].as<std::string>());
  CHECK(scene["fluids"][1]["rho"].as<double>() == 800.0);
  CHECK(scene["name"].as<std::string>() == "drop: 'two-fluid'");

  CHECK_FALSE(y["fipsph"]["version"].as<std::string>().empty());
  CHECK_FALSE(y["fipsph"]["git_revision"].as<std::string>().empty());
  CHECK(y["build"]["type"].as<std::string>() == "Release");
  CHECK(y["build"]["compiler_version"].as<std::string>() == __VERSION__);
  CHECK(y["build"]["cxx_standard"].as<long>() >= 202002L);
  CHECK(y["libraries"].as<std::string>() ==
        fmt::format("Trilinos 13.2.0, Eigen 3.4.0, fmt {}.{}.{}", FMT_VERSION / 10000,
                    FMT_VERSION / 100 % 100, FMT_VERSION % 100));
  CHECK_FALSE(y["host"].as<std::string>().empty());
  CHECK(y["pid"].as<long>() > 0);

  REQUIRE(y["argv"].size() == 5);
  CHECK(y["argv"][2].as<std::string>() == "scene file.yaml");
  CHECK(y["argv"][4].as<std::string>() == "it's \"here\"");
  CHECK(y["command_line"].as<std::string>() ==
        R"(fipsph run 'scene file.yaml' --out 'it'\''s "here"')");

  const YAML::Node s = y["summary"];
  CHECK(s["steps"].as<long>() == 1200);
  CHECK(std::bit_cast<std::uint64_t>(s["wall_seconds.ppe_solve"].as<double>()) ==
        std::bit_cast<std::uint64_t>(0.1 + 0.2));
  CHECK(s["error.L2"].as<double>() == 1e-5);
  CHECK(std::isinf(s["error.max"].as<double>()));
  CHECK(std::isnan(s["mismatch"].as<double>()));
  CHECK(s["reference"].as<std::string>() == "Monaghan & Rafiee 2013: \"T = 1.24 s\"");

  // Numbers are written so that YAML 1.1 readers (PyYAML) see floats too: always a '.'.
  const std::string text = readFile(file);
  CHECK(text.find("\"dt_min\": 100.0\n") != std::string::npos);
  CHECK(text.find("\"error.L2\": 1.0e-05\n") != std::string::npos);
}

TEST_CASE("Manifest: the scene's trailing line breaks and leading spaces survive", "[io][manifest]") {
  for (const std::string scene : {"a: 1", "a: 1\n", "a: 1\n\n\n", "  a: 1\n  b: 2\n", "", "\n"}) {
    RunManifest m;
    m.sceneYaml = scene;
    m.finish(RunStatus::Completed);
    const YAML::Node y = YAML::Load(formatManifest(m));
    CHECK(y["scene"].as<std::string>() == scene);
    CHECK(y["status"].as<std::string>() == "completed");
    CHECK(y["summary"].size() == 0);
  }
}

TEST_CASE("Manifest: status names and repeated keys", "[io][manifest]") {
  CHECK(toString(RunStatus::Running) == "running");
  CHECK(toString(RunStatus::Completed) == "completed");
  CHECK(toString(RunStatus::Broke) == "broke");
  CHECK(toString(RunStatus::Failed) == "failed");
  RunManifest m;
  m.summary = {{"steps", std::int64_t{1}}, {"steps", std::int64_t{2}}};
  CHECK_THROWS_WITH(formatManifest(m), Catch::Contains("'steps' is given twice"));
}

TEST_CASE("Manifest: bytes that are not UTF-8 are escaped so that the manifest stays UTF-8", "[io][manifest]") {
  RunManifest m;
  m.commandLine = {"fipsph", "run", "--out", "r\xe9sultats", "caf\xc3\xa9", std::string("\xed\xa0\x80", 3)};
  m.finish(RunStatus::Completed);
  const std::string text = formatManifest(m);
  CHECK(text.find("r\\xe9sultats") != std::string::npos);   // Latin-1 'é': escaped
  CHECK(text.find("caf\xc3\xa9") != std::string::npos);      // UTF-8 'é': kept
  CHECK(text.find("\\xed\\xa0\\x80") != std::string::npos);  // a surrogate is not UTF-8: escaped
  CHECK(text.find('\xe9') == std::string::npos);
  const YAML::Node y = YAML::Load(text);
  CHECK(y["status"].as<std::string>() == "completed");
}

// Fuzz test of the scene reader: thousands of mutants of every example scene
// (tests/support/scene_mutations.hpp), each read as `fipsph validate` reads it. Every one must
// either be read, or be refused with a SceneError that names the file and, for all but the
// file-level reasons, a line; nothing may crash, hang (each case is timed) or throw anything
// else. CI runs it once more built with AddressSanitizer and UBSan (quickstart.sh test).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>

#include "core/scene/scene_parser.hpp"
#include "tests/support/scene_mutations.hpp"

using namespace fipsph;

TEST_CASE("fuzz: mutated scenes are read or refused with file:line and never crash or hang", "[scene][fuzz]") {
  const std::vector<std::string> bases = testing::exampleScenes();
  REQUIRE(bases.size() >= 10);
  std::mt19937 rng(20261216);
  int accepted = 0, refused = 0, cases = 0;
  double slowest = 0.0;
  for (const std::string& base : bases)
    for (int k = 0; k < 250; ++k) {
      std::string text = testing::mutate(base, rng);
      if (k % 3 == 0) text = testing::mutate(text, rng);  // some get two mutations
      ++cases;
      const auto start = std::chrono::steady_clock::now();
      try {
        (void)loadSceneFromText(text, "fuzz.yaml");
        ++accepted;
      } catch (const SceneError& e) {
        ++refused;
        bool located = false, allFileLevel = true;
        for (const SceneIssue& issue : e.issues()) {
          INFO(text << "\n--- " << issue.format());
          CHECK(issue.file == "fuzz.yaml");
          CHECK_FALSE(issue.message.empty());
          located = located || issue.line > 0;
          allFileLevel = allFileLevel && testing::fileLevel(issue.message);
        }
        INFO(text << "\n--- " << e.what());
        CHECK((located || allFileLevel));
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      slowest = std::max(slowest, seconds);
      INFO(text);
      CHECK(seconds < 10.0);
    }
  WARN("accepted " << accepted << ", refused " << refused << ", slowest " << slowest << " s");
  CHECK(cases >= 3000);
  CHECK(refused > cases / 4);    // most mutations break something
  CHECK(accepted > cases / 20);  // and some do not (a test that refused everything would prove little)
}

// The publish protocol (docs/output.md, "publishing") killed at each of its steps: whatever
// moment a power loss hits, the previous output and the new one are each complete somewhere,
// every file of the user's is in exactly one place, and no leftover folder could be continued
// by `fipsph resume` into the run folder (each holds a ledger).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <csignal>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/io/output_directory.hpp"
#include "io_test_dir.hpp"

using fipsph::io::OutputDirectory;
using namespace fipsph::io::test;
namespace fs = std::filesystem;

namespace {

const char* kManifest = "# fipsph run manifest: written when the run starts, rewritten when it ends\nstatus: ";

// The previous run folder: an interrupted run with a user's note beside its files and a
// user's file among its frames.
void writePreviousRun(const fs::path& dir, bool withLedger) {
  fs::create_directories(dir / "frames");
  writeText(dir / "manifest.yaml", std::string(kManifest) + "interrupted\n");
  writeText(dir / "diagnostics.csv", "old rows");
  writeText(dir / "checkpoint.bin", "old state");
  writeText(dir / "frames" / "r_000000.vtu", "old frame");
  // (a run folder of an older version has no ledger: its files are known by their names)
  if (withLedger) writeText(dir / ".fipsph-outputs", "checkpoint.bin\ndiagnostics.csv\nframes/r_000000.vtu\nmanifest.yaml\n");
  writeText(dir / "notes.txt", "user note");
  writeText(dir / "frames" / "picked.vtu", "user frame");
}

// Runs a publish of a new output into `final` in a child process that the test hook kills at
// publish step `step` (0: not killed). Returns the child's wait status.
int publishKilledAt(const fs::path& final, int step) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (step > 0) ::setenv("FIPSPH_TEST_PUBLISH_STOP", std::to_string(step).c_str(), 1);
    try {
      OutputDirectory out(final);
      writeText(out.path("manifest.yaml"), std::string(kManifest) + "completed\n");
      writeText(out.path("diagnostics.csv"), "new rows");
      writeText(out.path("frames/r_000000.vtu"), "new frame");
      out.publish();
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

// The folders that hold `file` with `text`: final and the leftovers beside it.
std::vector<std::string> holders(const fs::path& root, const std::string& file, const std::string& text) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(root))
    if (fs::is_directory(e) && fs::exists(e.path() / file) && readFile(e.path() / file) == text)
      found.push_back(e.path().filename().string());
  return found;
}

}  // namespace

TEST_CASE("Publish protocol: killed at every step no output and no user file is lost", "[io][outdir][publish]") {
  for (const int kind : {0, 1, 2}) {  // no previous folder, a previous run folder, one without a ledger
    const bool previous = kind > 0;
    for (const int step : {0, 1, 3, 4}) {
      CAPTURE(kind, step);
      const auto root = freshDir(fmt::format("publish_kill_{}_{}", kind, step));
      const auto final = root / "r";
      if (previous) writePreviousRun(final, kind == 1);
      const int status = publishKilledAt(final, step);
      // the hook's steps (docs/output.md): 1 ledger written, 3 swapped, 4 user files moved (a new
      // folder has no step 4)
      const bool killed = step > 0 && (previous || step < 4);
      if (killed) {
        CHECK(WIFSIGNALED(status));
        CHECK(WTERMSIG(status) == SIGKILL);
      } else {
        REQUIRE(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 0);
      }
      // the new output, complete, in exactly one folder; the published one once it was swapped
      const auto fresh = holders(root, "manifest.yaml", std::string(kManifest) + "completed\n");
      REQUIRE(fresh.size() == 1);
      CHECK(readFile(root / fresh[0] / "frames" / "r_000000.vtu") == "new frame");
      CHECK(readFile(root / fresh[0] / "diagnostics.csv") == "new rows");
      if (step == 0 || step >= 3) CHECK(fresh[0] == "r");
      if (previous) {
        // the previous output complete in one folder until it is deleted (step 5)
        const auto old = holders(root, "manifest.yaml", std::string(kManifest) + "interrupted\n");
        CHECK(old.size() == (step == 0 ? 0u : 1u));
        for (const auto& o : old) {
          CHECK(readFile(root / o / "checkpoint.bin") == "old state");
          CHECK(readFile(root / o / "frames" / "r_000000.vtu") == "old frame");
        }
        // the user's two files, each in one place
        CHECK(holders(root, "notes.txt", "user note").size() == 1);
        CHECK(holders(root, "frames/picked.vtu", "user frame").size() == 1);
        if (step == 0 || step == 4) {
          CHECK(readFile(final / "notes.txt") == "user note");
          CHECK(readFile(final / "frames" / "picked.vtu") == "user frame");
        }
      }
      // every leftover is a finished output (its ledger says so): resume never continues it
      for (const auto& e : fs::directory_iterator(root)) {
        if (e.path() == final) continue;
        CAPTURE(e.path().string());
        CHECK(fs::exists(e.path() / ".fipsph-outputs"));
      }
    }
  }
}

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/io/output_directory.hpp"
#include "io_test_dir.hpp"

using fipsph::io::OutputDirectory;
using namespace fipsph::io::test;
namespace fs = std::filesystem;

namespace {

const char* kManifest = "# fipsph run manifest: written when the run starts, rewritten when it ends\nstatus: completed\n";

// Only the entries of `dir` (not recursive), as names.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Opens an OutputDirectory for `final` without root's permission override, and returns the
// error message (empty if it opened). As root this runs in a forked child as "nobody".
std::string openAsUnprivileged(const fs::path& final) {
  auto attempt = [&]() -> std::string {
    try {
      OutputDirectory out(final);
      return {};
    } catch (const std::exception& e) {
      return e.what();
    }
  };
  if (::geteuid() != 0) return attempt();

  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    std::string msg = (::setgid(65534) == 0 && ::setuid(65534) == 0) ? attempt() : "setuid failed";
    if (::write(fds[1], msg.data(), msg.size()) < 0) ::_exit(2);
    ::_exit(0);
  }
  REQUIRE(child > 0);
  ::close(fds[1]);
  std::string msg;
  char buf[512];
  for (ssize_t got; (got = ::read(fds[0], buf, sizeof buf)) > 0;) msg.append(buf, static_cast<std::size_t>(got));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  return msg;
}

}  // namespace

TEST_CASE("OutputDirectory: an exception before publish leaves the old output untouched",
          "[io][outdir]") {
  const auto root = freshDir("outdir_exception");
  const auto final = root / "run";
  fs::create_directories(final);
  writeText(final / "manifest.yaml", kManifest);
  writeText(final / "marker.txt", "earlier run");

  fs::path staging;
  try {
    OutputDirectory out(final);
    staging = out.stagingPath();
    CHECK(fs::is_directory(staging));
    writeText(out.path("frames/f_000000.vtu"), "half a run");
    throw std::runtime_error("run failed");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "run failed");
  }
  CHECK_FALSE(fs::exists(staging));
  CHECK(entries(root) == std::vector<std::string>{"run"});
  CHECK(entries(final) == (std::vector<std::string>{"manifest.yaml", "marker.txt"}));
  CHECK(readFile(final / "marker.txt") == "earlier run");
}

TEST_CASE("OutputDirectory: publish replaces what the earlier run wrote and keeps the user's files", "[io][outdir]") {
  const auto root = freshDir("outdir_replace");
  const auto final = root / "run";
  fs::create_directories(final / "frames");
  writeText(final / "manifest.yaml", kManifest);
  writeText(final / "diagnostics.csv", "old");
  writeText(final / "frames" / "old_000000.vtu", "old");
  // a ledger as older versions wrote it: top-level names only (its frames are the frame files)
  writeText(final / ".fipsph-outputs", "manifest.yaml\ndiagnostics.csv\nframes\n");
  writeText(final / "frames" / "picked.vtu", "the user's");
  writeText(final / "notes.txt", "the user's");  // not written by the earlier run
  fs::create_directories(final / "figures");
  writeText(final / "figures" / "a.png", "png");

  OutputDirectory out(final);
  CHECK(out.stagingPath() == root / fmt::format("run.partial-{}", ::getpid()));
  writeText(out.path("frames/new.vtu"), "new");
  writeText(out.path("manifest.yaml"), kManifest);
  // Until publish the old output is what readers see.
  CHECK(readFile(final / "diagnostics.csv") == "old");
  out.publish();

  CHECK(out.isPublished());
  CHECK_FALSE(out.isOpen());
  CHECK(entries(root) == std::vector<std::string>{"run"});  // staging and the old one are gone
  CHECK(entries(final) == (std::vector<std::string>{".fipsph-outputs", "figures", "frames", "manifest.yaml", "notes.txt"}));
  CHECK(readFile(final / "notes.txt") == "the user's");
  CHECK(readFile(final / "figures" / "a.png") == "png");
  CHECK(readFile(final / ".fipsph-outputs") == "frames/new.vtu\nmanifest.yaml\n");
  CHECK(entries(final / "frames") == (std::vector<std::string>{"new.vtu", "picked.vtu"}));
  CHECK(readFile(final / "frames" / "picked.vtu") == "the user's");
  CHECK(readFile(final / "frames" / "new.vtu") == "new");
  CHECK_THROWS_AS(out.publish(), std::logic_error);
  CHECK_THROWS_AS(out.path("late.txt"), std::logic_error);
}

TEST_CASE("OutputDirectory: publish creates a final directory that did not exist",
          "[io][outdir]") {
  const auto root = freshDir("outdir_new");
  const auto final = root / "deeper" / "still" / "run";  // parents are created too
  {
    OutputDirectory out(final.string() + "/");  // a trailing separator names the same directory
    CHECK(out.finalPath() == final);
    writeText(out.path("diagnostics.csv"), "t\n0\n");
    out.publish();
  }
  CHECK(readFile(final / "diagnostics.csv") == "t\n0\n");
  CHECK(entries(final.parent_path()) == std::vector<std::string>{"run"});
}

TEST_CASE("OutputDirectory: discard removes staging; a second open of the same output is refused",
          "[io][outdir]") {
  const auto root = freshDir("outdir_discard");
  OutputDirectory out(root / "run");
  writeText(out.path("a.txt"), "a");
  CHECK_THROWS_WITH(OutputDirectory(root / "run"), Catch::Contains("already writing"));
  out.discard();
  CHECK(entries(root).empty());
  OutputDirectory again(root / "run");  // free again after discard
  OutputDirectory moved(std::move(again));
  CHECK(moved.isOpen());
  moved.publish();
  CHECK(fs::is_directory(root / "run"));
}

TEST_CASE("OutputDirectory: unusable paths give errors naming the path", "[io][outdir]") {
  const auto root = freshDir("outdir_errors");

  // Final path is a file.
  writeText(root / "plainfile", "x");
  CHECK_THROWS_WITH(OutputDirectory(root / "plainfile"),
                    Catch::Contains((root / "plainfile").string()) &&
                        Catch::Contains("is not a directory"));

  // The parent cannot hold directories (a component is a file): no staging can be made.
  CHECK_THROWS_WITH(OutputDirectory(root / "plainfile" / "run"),
                    Catch::Contains((root / "plainfile").string()));

  // A read-only parent (mode 0555). Root ignores permission bits, so as root the attempt is
  // made by a forked child that has dropped to user "nobody".
  fs::create_directories(root / "readonly");
  fs::permissions(root / "readonly", fs::perms::owner_read | fs::perms::owner_exec |
                                         fs::perms::group_read | fs::perms::group_exec |
                                         fs::perms::others_read | fs::perms::others_exec);
  const std::string message = openAsUnprivileged(root / "readonly" / "run");
  fs::permissions(root / "readonly", fs::perms::owner_all);
  CHECK_THAT(message, Catch::Contains((root / "readonly" / "run").string()) &&
                          Catch::Contains("ermission denied"));
  CHECK(entries(root / "readonly").empty());

  // File names must stay inside.
  OutputDirectory out(root / "run");
  CHECK_THROWS_AS(out.path("../escape.txt"), std::invalid_argument);
  CHECK_THROWS_AS(out.path("/etc/passwd"), std::invalid_argument);
  CHECK_THROWS_AS(out.path(""), std::invalid_argument);
  CHECK(out.path("a/../b.txt") == out.stagingPath() / "b.txt");
}

TEST_CASE("OutputDirectory: a non-empty folder that is not a run folder is refused and --force adds to it",
          "[io][outdir]") {
  const auto root = freshDir("outdir_foreign");
  const auto final = root / "project";
  fs::create_directories(final);
  writeText(final / "scene.yaml", "mine");
  writeText(final / "manifest.yaml", "apiVersion: v1\n");  // someone else's manifest
  CHECK_THROWS_WITH(OutputDirectory(final), Catch::Contains("is not empty and is not a fipsph run folder") &&
                                                Catch::Contains("--force"));
  CHECK(entries(final) == (std::vector<std::string>{"manifest.yaml", "scene.yaml"}));
  {
    // --force: the run's files are added, nothing there is touched; a taken name fails the publish
    OutputDirectory out(final, true);
    writeText(out.path("diagnostics.csv"), "t\n");
    writeText(out.path("frames/a.vtu"), "a");
    out.publish();
  }
  CHECK(entries(final) == (std::vector<std::string>{".fipsph-outputs", "diagnostics.csv", "frames", "manifest.yaml", "scene.yaml"}));
  CHECK(readFile(final / "scene.yaml") == "mine");
  CHECK(readFile(final / "manifest.yaml") == "apiVersion: v1\n");
  {
    OutputDirectory out(final, true);
    writeText(out.path("manifest.yaml"), kManifest);
    CHECK_THROWS_WITH(out.publish(), Catch::Contains("already has 'manifest.yaml'") &&
                                         Catch::Contains("kept, complete, in '" + out.stagingPath().string() + "'"));
  }
  CHECK(readFile(final / "manifest.yaml") == "apiVersion: v1\n");
  // the refused output is where the message says
  CHECK(readFile(root / fmt::format("project.partial-{}", ::getpid()) / "manifest.yaml") == kManifest);
}

TEST_CASE("OutputDirectory: the current folder and the home folder and a project root are refused", "[io][outdir]") {
  const auto root = freshDir("outdir_special");
  const auto project = root / "checkout";
  fs::create_directories(project);
  writeText(project / "CMakeLists.txt", "project(x)\n");
  CHECK_THROWS_WITH(OutputDirectory(project), Catch::Contains("a project root"));
  const fs::path before = fs::current_path();
  fs::current_path(root);
  CHECK_THROWS_WITH(OutputDirectory("."), Catch::Contains("the current folder"));
  CHECK_THROWS_WITH(OutputDirectory("checkout/.."), Catch::Contains("the current folder"));
  fs::current_path(before);
  const char* home = std::getenv("HOME");
  if (home != nullptr && fs::is_directory(home))
    CHECK_THROWS_WITH(OutputDirectory(home), Catch::Contains("the home folder"));
  CHECK(entries(project) == std::vector<std::string>{"CMakeLists.txt"});
}

TEST_CASE("OutputDirectory: a symbolic link names its target and the target receives the output", "[io][outdir]") {
  const auto root = freshDir("outdir_symlink");
  fs::create_directories(root / "real");
  fs::create_directory_symlink(root / "real", root / "link");
  {
    OutputDirectory out(root / "link");
    CHECK(out.finalPath() == root / "real");
    writeText(out.path("manifest.yaml"), kManifest);
    out.publish();
  }
  CHECK(fs::is_symlink(root / "link"));
  CHECK(readFile(root / "link" / "manifest.yaml") == kManifest);
  CHECK(readFile(root / "real" / "manifest.yaml") == kManifest);
}

TEST_CASE("OutputDirectory: a symbolic link to a folder that does not exist yet names that folder", "[io][outdir]") {
  const auto root = freshDir("outdir_dangling");
  fs::create_symlink("later/target", root / "dangle");
  {
    OutputDirectory out(root / "dangle");
    CHECK(out.finalPath() == root / "later" / "target");
    writeText(out.path("manifest.yaml"), kManifest);
    out.publish();
  }
  CHECK(fs::is_symlink(root / "dangle"));
  CHECK(readFile(root / "dangle" / "manifest.yaml") == kManifest);
  fs::create_symlink("loop_b", root / "loop_a");
  fs::create_symlink("loop_a", root / "loop_b");
  CHECK_THROWS_WITH(OutputDirectory(root / "loop_a"), Catch::Contains("too many levels of symbolic links"));
}

TEST_CASE("OutputDirectory: a refused publish keeps the new output where the message says", "[io][outdir]") {
  const auto root = freshDir("outdir_refused");
  const auto final = root / "e";
  fs::create_directories(final);
  std::string message;
  fs::path staging;
  {
    OutputDirectory out(final);
    staging = out.stagingPath();
    writeText(out.path("manifest.yaml"), kManifest);
    writeText(out.path("frames/e_000000.vtu"), "frame");
    writeText(final / "notes.txt", "n");  // a file appears in the (empty) folder during the run
    try {
      out.publish();
    } catch (const std::exception& e) {
      message = e.what();
    }
    CHECK_FALSE(out.isOpen());
    CHECK_FALSE(out.isPublished());
  }  // the destructor must not delete it
  CHECK_THAT(message, Catch::Contains("no longer empty") && Catch::Contains("kept, complete, in '" + staging.string() + "'"));
  CHECK(readFile(staging / "manifest.yaml") == kManifest);
  CHECK(readFile(staging / "frames" / "e_000000.vtu") == "frame");
  CHECK(fs::exists(staging / ".fipsph-outputs"));  // a finished output: never continued
  CHECK(entries(final) == std::vector<std::string>{"notes.txt"});
}

TEST_CASE("OutputDirectory: a staging folder a killed process with the same pid left is not deleted", "[io][outdir]") {
  const auto root = freshDir("outdir_pid_reuse");
  const auto leftover = root / fmt::format("run.partial-{}", ::getpid());
  fs::create_directories(leftover);
  writeText(leftover / "diagnostics.csv", "an interrupted run's rows");
  {
    OutputDirectory out(root / "run");
    CHECK(out.stagingPath() == root / fmt::format("run.partial-{}-2", ::getpid()));
    writeText(out.path("manifest.yaml"), kManifest);
    out.publish();
  }
  CHECK(readFile(leftover / "diagnostics.csv") == "an interrupted run's rows");
  CHECK(readFile(root / "run" / "manifest.yaml") == kManifest);
}

TEST_CASE("OutputDirectory: a manifest or ledger that is a device is not read", "[io][outdir]") {
  const auto root = freshDir("outdir_devices");
  fs::create_directories(root / "m");
  fs::create_symlink("/dev/zero", root / "m" / "manifest.yaml");
  CHECK_FALSE(fipsph::io::isRunFolder(root / "m"));
  CHECK_THROWS_WITH(OutputDirectory(root / "m"), Catch::Contains("is not empty and is not a fipsph run folder"));
  fs::create_directories(root / "r");
  writeText(root / "r" / "manifest.yaml", kManifest);
  writeText(root / "r" / "notes.txt", "mine");
  fs::create_symlink("/dev/zero", root / "r" / ".fipsph-outputs");
  {
    OutputDirectory out(root / "r");
    writeText(out.path("manifest.yaml"), kManifest);
    CHECK_THROWS_WITH(out.publish(), Catch::Contains("is not a list the program wrote") && Catch::Contains("kept, complete, in"));
  }
  CHECK(readFile(root / "r" / "notes.txt") == "mine");
}

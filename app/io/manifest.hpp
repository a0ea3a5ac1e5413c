// The run manifest (`manifest.yaml`): what ran, where, built how, with which scene, and how
// it ended. Written when the run starts (status running) and rewritten at the end, each time
// whole, through a .tmp file and a rename.
//
// The writer fills in by itself: fipsph version and git revision, fmt's version, compiler
// id and version, whether the build is optimised / has assertions, host name, pid, working
// directory, and the UTC ISO 8601 start / end times. The caller gives everything else.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace fipsph::io {

enum class RunStatus { Running, Completed, Broke, Failed, Interrupted, Stopped };

// "running", "completed", "broke", "failed", "interrupted" (a signal stopped it after a step),
// "stopped" (time.max_steps reached before time.end)
[[nodiscard]] std::string_view toString(RunStatus status);

// One free summary value: text, a number, or a count.
struct SummaryEntry {
  std::string key;                                      // e.g. "wall_seconds.ppe_solve"
  std::variant<std::string, double, std::int64_t> value;
};

struct RunManifest {
  // The resolved scene as YAML text, embedded verbatim (a literal block under `scene:`).
  std::string sceneYaml;
  // Versions of the libraries the caller links, e.g. "Trilinos 13.2.0, Eigen 3.4.0,
  // yaml-cpp 0.7.0" (fmt's is appended by the writer).
  std::string libraryVersions;
  // CMAKE_BUILD_TYPE; empty: the FIPSPH_BUILD_TYPE definition if set, else "unknown". Whether
  // the code is optimised and has assertions is recorded in any case.
  std::string buildType;
  std::vector<std::string> commandLine;  // argv, as given
  int mpiRanks = 1;                      // the MPI ranks the run was decomposed over
  std::chrono::system_clock::time_point startTime = std::chrono::system_clock::now();
  std::optional<std::chrono::system_clock::time_point> endTime;  // unset while running
  RunStatus status = RunStatus::Running;
  std::string reason;  // why the run broke or failed ("broke at t = ..., because ...")
  // Free key/values for the end of the run: wall time per stage, steps, errors, ...
  // Keys must be unique.
  std::vector<SummaryEntry> summary;

  // Sets status, reason and endTime = now.
  void finish(RunStatus finalStatus, std::string finalReason = {});
};

// This build's fipsph version and git revision ("unknown" when not configured): the one place
// the program, the manifest and the checkpoints take them from.
[[nodiscard]] std::string_view fipsphVersion();
[[nodiscard]] std::string_view fipsphGitRevision();

// The manifest as YAML text. Throws std::invalid_argument for a repeated summary key.
[[nodiscard]] std::string formatManifest(const RunManifest& manifest);

// Writes formatManifest(manifest) to `file` through `file`.tmp and a rename. Throws
// std::runtime_error naming the file on I/O failure.
void writeManifest(const std::filesystem::path& file, const RunManifest& manifest);

}  // namespace fipsph::io

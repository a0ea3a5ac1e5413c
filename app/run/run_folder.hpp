// Run folders and what is read back from them: the checkpoint a resumed run starts from, the
// output it carries over, staging folders and manifests. Internal to app/run (the public part
// is in run.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/io/output_directory.hpp"
#include "app/run/checkpoint.hpp"
#include "app/run/run_frames.hpp"
#include "core/state_archive.hpp"

namespace fipsph {

// Where a resumed run comes from: the checkpoint and the folder that holds it (a run folder,
// or the staging folder a killed run left behind).
struct ResumePoint {
  StateArchive archive;
  CheckpointHeader header;
  std::filesystem::path source;
};

// Does VTU file `file` end as the program ends one (a frame cut short by a full disk or an edit
// does not)?
bool frameIsWhole(const std::filesystem::path& file);

// The files of the checkpointed run that the continued run keeps: its first frames (hard
// links: frames are never rewritten, and a link costs no space) and the first rows of
// diagnostics.csv, each checked against the checkpoint (a frame cut short, a row duplicated,
// missing or not a row is refused: the continued run would carry it forward).
void carryOverOutput(const ResumePoint& from, const io::OutputDirectory& out, const FrameWriter& frames,
                     const std::string& sceneName, std::int64_t rows);

// "runs/drop.partial-1234" (or "...partial-1234-2") -> "runs/drop"; empty: not a staging folder name
std::filesystem::path stagingTarget(const std::filesystem::path& dir);

// The staging folders `<dir>.partial-*` next to `dir` (a killed run's output), at most a few.
std::vector<std::filesystem::path> stagingFoldersOf(const std::filesystem::path& dir);

// A manifest.yaml read whole; refused (StateError) when it is larger than a manifest can be.
YAML::Node loadManifest(const std::filesystem::path& manifest);

// The scene text embedded in a run folder's manifest.yaml.
std::string manifestScene(const std::filesystem::path& manifest);

// start_time ("2026-12-24T05:40:50Z": ISO 8601 UTC, so it orders as text); empty if unknown.
std::string manifestStartTime(const std::filesystem::path& manifest);

// status ("completed", "interrupted", ...); empty if unknown.
std::string manifestStatus(const std::filesystem::path& manifest);

}  // namespace fipsph

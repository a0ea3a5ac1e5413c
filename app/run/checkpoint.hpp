// The checkpoint file of a run folder (`checkpoint.bin`, docs/output.md): a readable text
// header, the state archive (core/state_archive.hpp) and a checksum.
//
//   fipsph checkpoint
//   format: 1
//   fipsph: 0.1.0 (git 1a2b3c4)
//   time: 0.1           simulated time of the state [s]
//   step: 1234
//   bytes: N            length of the archive that follows the "---" line
//   ---
//   <N bytes of archive><8 bytes: FNV-1a 64 of everything before>
//
// Written through a .tmp file and a rename, so a kill at any moment leaves the previous
// checkpoint or the new one, never half of one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/state_archive.hpp"

namespace fipsph {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";

struct CheckpointHeader {
  std::string program;      // "0.1.0 (git 1a2b3c4)": the build that wrote it
  double time = 0.0;        // [s]
  std::int64_t step = 0;
};

// "0.1.0 (git ...)" of this build: a checkpoint continues bit-identically only in the build
// that wrote it, so resume refuses any other.
std::string checkpointProgram();

// Throws std::runtime_error naming the file on an I/O error (the previous checkpoint stays).
void writeCheckpoint(const std::filesystem::path& file, const CheckpointHeader& header,
                     const StateArchive& archive);

// Reads and checks a checkpoint: throws StateError naming the file when it is not one, is
// truncated or corrupt (checksum), or was written by another build than `expectedProgram`.
StateArchive readCheckpoint(const std::filesystem::path& file, CheckpointHeader& header,
                            const std::string& expectedProgram = checkpointProgram());

}  // namespace fipsph

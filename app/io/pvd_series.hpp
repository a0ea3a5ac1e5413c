// The ParaView collection (.pvd) of a frame series: time -> frame file.
//
// Rewritten whole (through a .tmp file and a rename) after every frame, so it is a valid,
// complete file at every moment, also when the run stops early. Frame paths are stored
// relative to the .pvd's directory, so the series stays valid when the output directory is
// published (renamed) or copied.
#pragma once

#include <cstddef>
#include <filesystem>

#include <fmt/format.h>

namespace fipsph::io {

class PvdSeries {
 public:
  // `file`: the .pvd to (re)write, e.g. OutputDirectory::path("drop.pvd"). Nothing is
  // written before the first add().
  explicit PvdSeries(std::filesystem::path file);

  // Records frame `frameFile` at simulated time `time` [s] and rewrites the .pvd. `frameFile`
  // is absolute or relative to the current directory (as returned by OutputDirectory::path)
  // and must be inside the .pvd's directory. Throws std::invalid_argument for a non-finite
  // time, a time earlier than the previous frame's, or a frame outside the directory;
  // std::runtime_error naming the file on I/O failure.
  // `rewrite` false: record only (a resumed run re-adding its earlier frames); the next add
  // writes them all.
  void add(double time, const std::filesystem::path& frameFile, bool rewrite = true);

  [[nodiscard]] std::size_t size() const { return frames_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::filesystem::path dir_;     // absolute directory of file_
  fmt::memory_buffer entries_;    // the <DataSet .../> lines so far
  fmt::memory_buffer document_;   // reused for the whole file text
  std::size_t frames_ = 0;
  double lastTime_ = 0.0;
};

}  // namespace fipsph::io

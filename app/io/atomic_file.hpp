// A file that appears under its name only once it is complete.
//
// Bytes go to `<target>.tmp` in the same directory; commit() flushes, closes and renames it
// over `<target>` (rename is atomic within a filesystem), so a reader (ParaView polling a
// series, a script tailing a run) sees the previous version or the new one, never half of
// one. Not fsync'ed: the guarantee is against readers and crashes of this process, not
// against power loss.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string_view>

namespace fipsph::io {

class AtomicFile {
 public:
  // Opens `<target>.tmp` for writing. Throws std::runtime_error naming it on failure.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the .tmp file unless committed

  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Appends bytes. Throws std::runtime_error naming the file on a write error.
  void write(const void* data, std::size_t bytes);
  void write(std::string_view text) { write(text.data(), text.size()); }

  // Flushes, closes and renames onto the target. Throws std::runtime_error on failure (the
  // target then keeps its previous content).
  void commit();

  [[nodiscard]] std::size_t bytesWritten() const { return bytes_; }
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

 private:
  [[noreturn]] void fail(const char* what, int err);

  std::filesystem::path target_;
  std::filesystem::path tmp_;
  std::FILE* file_ = nullptr;
  std::size_t bytes_ = 0;
};

// Writes `content` to `target` through AtomicFile.
void writeFileAtomically(const std::filesystem::path& target, std::string_view content);

}  // namespace fipsph::io

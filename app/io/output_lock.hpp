// One writer per output folder: an advisory lock held by a run, a resume or an ablation for
// as long as it may write the folder or its staging folders.
//
// The lock is flock(2) on `<parent>/.<name>.fipsph-lock`, next to the folder (the folder itself
// is swapped when a run publishes, so it cannot hold its own lock). The file records the
// holder's PID, host and boot id, so that a second writer is refused with a message naming
// them. A lock cannot go stale on a local filesystem: the kernel releases it when its holder
// dies (kill -9 and power loss included); a lock file left behind by such a holder is taken
// over by the next writer. The holder deletes the file when it releases the lock.
#pragma once

#include <filesystem>
#include <string>

namespace fipsph::io {

class OutputLock {
 public:
  // Takes the lock of output folder `finalDir` (absolute, resolved: resolveOutputFolder), or
  // throws std::runtime_error naming the folder and the holder; with `wait`, waits for the
  // holder to release it instead. Creates the parent folder.
  explicit OutputLock(const std::filesystem::path& finalDir, bool wait = false);
  ~OutputLock();  // releases it
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

  // Deletes the lock files this process holds; async-signal-safe (unlink only), for a signal
  // handler that ends the process at once (app/run/interrupt.hpp).
  static void removeHeldFilesForExit() noexcept;

  // The lock file of output folder `finalDir`.
  [[nodiscard]] static std::filesystem::path fileFor(const std::filesystem::path& finalDir);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  int slot_ = -1;  // in the table removeHeldFilesForExit reads (-1: the path did not fit)
};

}  // namespace fipsph::io

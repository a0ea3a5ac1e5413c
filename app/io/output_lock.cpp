#include "app/io/output_lock.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace fipsph::io {
namespace {

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown host";
  return name;
}

std::string bootId() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  if (!(in >> id)) id = "unknown";
  return id;
}

// What a lock file says about its holder (at most one short line: it is ours, but bounded all
// the same).
std::string holderOf(int fd) {
  char buf[512] = {};
  const ssize_t got = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text = got > 0 ? std::string(buf, static_cast<std::size_t>(got)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text.empty() ? std::string("a process that has not yet written its name") : text;
}

// The lock files held, for removeHeldFilesForExit: fixed storage, as a signal handler reads it.
constexpr int kSlots = 8;
constexpr std::size_t kPathBytes = 4096;
char heldPath[kSlots][kPathBytes];
volatile std::sig_atomic_t heldUsed[kSlots] = {};

}  // namespace

void OutputLock::removeHeldFilesForExit() noexcept {
  for (int k = 0; k < kSlots; ++k)
    if (heldUsed[k] != 0) (void)::unlink(heldPath[k]);
}

fs::path OutputLock::fileFor(const fs::path& finalDir) {
  return finalDir.parent_path() / fmt::format(".{}.fipsph-lock", finalDir.filename().string());
}

OutputLock::OutputLock(const fs::path& finalDir, bool wait) : file_(fileFor(finalDir)) {
  std::error_code ec;
  fs::create_directories(file_.parent_path(), ec);
  // The holder deletes the file when it is done: a writer that opened the old file then locks
  // a deleted one, so it checks that the locked file is still the one at the path, else retries.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw std::runtime_error(fmt::format("output directory '{}': cannot create its lock file '{}': {}",
                                           finalDir.string(), file_.string(), std::strerror(errno)));
    }
    int locked = -1;
    do locked = ::flock(fd, wait ? LOCK_EX : LOCK_EX | LOCK_NB);
    while (locked != 0 && errno == EINTR && wait);
    if (locked != 0) {
      const int err = errno;
      const std::string holder = holderOf(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw std::runtime_error(fmt::format(
            "output directory '{}' is being written by {} (lock file '{}'): wait until it ends, or give "
            "another --out",
            finalDir.string(), holder, file_.string()));
      }
      throw std::runtime_error(fmt::format("output directory '{}': cannot lock '{}': {}", finalDir.string(),
                                           file_.string(), std::strerror(err)));
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      const std::string me = fmt::format("process {} on host {} (boot id {})\n", ::getpid(), hostName(), bootId());
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
        // the lock holds without the note: a refused writer then reads "a process that has not
        // yet written its name"
      }
      fd_ = fd;
      const std::string& path = file_.native();
      for (int k = 0; k < kSlots && path.size() < kPathBytes; ++k) {
        if (heldUsed[k] != 0) continue;
        std::memcpy(heldPath[k], path.c_str(), path.size() + 1);
        std::atomic_signal_fence(std::memory_order_release);  // the path is whole before a handler sees the slot
        heldUsed[k] = 1;
        slot_ = k;
        break;
      }
      return;
    }
    ::close(fd);  // the file was deleted by its previous holder after we opened it
  }
  throw std::runtime_error(
      fmt::format("output directory '{}': cannot lock '{}': it is created and deleted faster than it can be locked",
                  finalDir.string(), file_.string()));
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  if (slot_ >= 0) heldUsed[slot_] = 0;
  // delete while still holding it: a waiting writer sees a deleted file and retries
  std::error_code ec;
  fs::remove(file_, ec);
  ::close(fd_);
}

}  // namespace fipsph::io

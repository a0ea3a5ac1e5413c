#include "app/io/output_directory.hpp"

#include <cerrno>
#include <cstdio>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <fcntl.h>  // AT_FDCWD
#include <unistd.h>

namespace fs = std::filesystem;

namespace fipsph::io {
namespace {

// Staging paths claimed by live OutputDirectory objects of this process: two objects staging
// the same final directory would delete each other's files.
std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::set<fs::path>& registry() {
  static std::set<fs::path> claimed;
  return claimed;
}

// Swaps two existing directories atomically. Returns 0 on success, else the errno value;
// ENOSYS when the platform has no such call.
int exchangeDirectories(const fs::path& a, const fs::path& b) {
#if defined(__linux__) && defined(RENAME_EXCHANGE)
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return 0;
  return errno;
#else
  (void)a;
  (void)b;
  return ENOSYS;
#endif
}

// Paths in messages: quoted, so that spaces and empty names show.
std::string q(const fs::path& p) { return fmt::format("'{}'", p.string()); }

}  // namespace

OutputDirectory::OutputDirectory(fs::path finalDir) {
  if (finalDir.empty()) throw std::invalid_argument("output directory: the path is empty");
  std::error_code ec;
  final_ = fs::absolute(finalDir, ec).lexically_normal();
  if (ec) {
    throw std::runtime_error(
        fmt::format("output directory {}: cannot make the path absolute: {}", q(finalDir), ec.message()));
  }
  if (!final_.has_filename()) final_ = final_.parent_path();  // "out/" -> "out"
  if (!final_.has_filename() || final_ == final_.root_path()) {
    throw std::invalid_argument(
        fmt::format("output directory {}: a filesystem root cannot be replaced", q(finalDir)));
  }

  const fs::file_status st = fs::status(final_, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw std::runtime_error(
        fmt::format("output directory {} exists and is not a directory", q(final_)));
  }

  const fs::path parent = final_.parent_path();
  fs::create_directories(parent, ec);
  if (ec) {
    throw std::runtime_error(fmt::format("output directory {}: cannot create its parent {}: {}",
                                         q(final_), q(parent), ec.message()));
  }

  staging_ = parent / fmt::format("{}.partial-{}", final_.filename().string(), ::getpid());
  {
    std::lock_guard lock(registryMutex());
    if (!registry().insert(staging_).second) {
      throw std::runtime_error(fmt::format(
          "output directory {}: this process is already writing it (staging {})", q(final_), q(staging_)));
    }
  }
  // A leftover with our pid is from a killed process that had the same pid (common in
  // containers): nobody else can own it.
  fs::remove_all(staging_, ec);
  if (!ec) fs::create_directory(staging_, ec);
  if (ec) {
    release();
    throw std::runtime_error(fmt::format("output directory {}: cannot create staging directory {}: {}",
                                         q(final_), q(staging_), ec.message()));
  }
  open_ = true;
}

OutputDirectory::~OutputDirectory() { discard(); }

OutputDirectory::OutputDirectory(OutputDirectory&& other) noexcept
    : final_(std::move(other.final_)),
      staging_(std::move(other.staging_)),
      open_(std::exchange(other.open_, false)),
      published_(other.published_) {
  other.staging_.clear();
}

OutputDirectory& OutputDirectory::operator=(OutputDirectory&& other) noexcept {
  if (this != &other) {
    discard();
    release();
    final_ = std::move(other.final_);
    staging_ = std::move(other.staging_);
    open_ = std::exchange(other.open_, false);
    published_ = other.published_;
    other.staging_.clear();
  }
  return *this;
}

fs::path OutputDirectory::path(std::string_view name) const {
  const fs::path rel = fs::path(name).lexically_normal();
  if (name.empty() || rel.is_absolute() || rel.has_root_name() || rel.has_root_directory() ||
      (!rel.empty() && *rel.begin() == "..") || rel == ".") {
    throw std::invalid_argument(fmt::format(
        "output file name '{}' in {}: must be a relative path inside the directory", name, q(final_)));
  }
  if (!open_) {
    throw std::logic_error(fmt::format("output file '{}': output directory {} is already {}", name,
                                       q(final_), published_ ? "published" : "discarded"));
  }
  fs::path full = staging_ / rel;
  if (rel.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(full.parent_path(), ec);
    if (ec) {
      throw std::runtime_error(fmt::format("output directory {}: cannot create {}: {}", q(final_),
                                           q(full.parent_path()), ec.message()));
    }
  }
  return full;
}

void OutputDirectory::publish() {
  if (!open_) {
    throw std::logic_error(fmt::format("output directory {}: publish() after it was already {}",
                                       q(final_), published_ ? "published" : "discarded"));
  }
  std::error_code ec;
  const fs::file_status st = fs::status(final_, ec);

  if (!fs::exists(st)) {
    fs::rename(staging_, final_, ec);
    if (ec) {
      throw std::runtime_error(fmt::format("output directory {}: cannot rename staging {} into place: {}",
                                           q(final_), q(staging_), ec.message()));
    }
    open_ = false;
    published_ = true;
    release();
    return;
  }
  if (!fs::is_directory(st)) {
    throw std::runtime_error(fmt::format(
        "output directory {} exists and is not a directory: cannot publish staging {} there",
        q(final_), q(staging_)));
  }

  // Where the previous output goes before it is deleted.
  fs::path old;
  const int err = exchangeDirectories(staging_, final_);
  if (err == 0) {
    old = staging_;  // now holds the previous final directory
  } else if (err == EINVAL || err == ENOSYS || err == ENOTSUP) {
    // No atomic exchange here: rename the old one aside, then the new one into place.
    old = final_.parent_path() / fmt::format("{}.old-{}", final_.filename().string(), ::getpid());
    fs::remove_all(old, ec);
    fs::rename(final_, old, ec);
    if (ec) {
      throw std::runtime_error(fmt::format("output directory {}: cannot move the previous output aside to {}: {}",
                                           q(final_), q(old), ec.message()));
    }
    fs::rename(staging_, final_, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, final_, back);
      throw std::runtime_error(fmt::format(
          "output directory {}: cannot rename staging {} into place: {}{}", q(final_), q(staging_),
          ec.message(), back ? fmt::format(" (and the previous output is left at {})", q(old)) : ""));
    }
  } else {
    throw std::runtime_error(fmt::format("output directory {}: cannot exchange it with staging {}: {}",
                                         q(final_), q(staging_), std::generic_category().message(err)));
  }

  open_ = false;
  published_ = true;
  release();
  fs::remove_all(old, ec);
  if (ec) {
    throw std::runtime_error(fmt::format(
        "output directory {} is published, but the previous output left at {} could not be deleted: {}",
        q(final_), q(old), ec.message()));
  }
}

void OutputDirectory::discard() noexcept {
  if (!open_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);  // best effort: nothing useful to do on failure
  open_ = false;
  release();
}

void OutputDirectory::release() noexcept {
  if (staging_.empty()) return;
  try {
    std::lock_guard lock(registryMutex());
    registry().erase(staging_);
  } catch (...) {
    // lock failure: the claim stays, which only blocks reuse of this path in this process
  }
}

}  // namespace fipsph::io

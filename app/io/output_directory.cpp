#include "app/io/output_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <fstream>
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

std::vector<std::string> entriesOf(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    names.push_back(it->path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// What the program wrote in run folder `dir`: its ledger, or for a run folder from before the
// ledger existed, the names a run writes.
std::vector<std::string> programEntries(const fs::path& dir) {
  std::ifstream in(dir / kOutputsLedger);
  std::vector<std::string> names;
  if (in) {
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) names.push_back(line);
    return names;
  }
  for (const std::string& e : entriesOf(dir))
    if (e == "manifest.yaml" || e == "diagnostics.csv" || e == "frames" || e == "last_good.vtu" ||
        e == "failing.vtu" || e == "failing_ppe.mtx" || e == "failing_ppe_rhs.txt" ||
        (e.size() > 4 && e.compare(e.size() - 4, 4, ".pvd") == 0))
      names.push_back(e);
  return names;
}

void writeLedger(const fs::path& file, const std::vector<std::string>& names) {
  std::ofstream out(file);
  for (const std::string& n : names)
    if (n != kOutputsLedger) out << n << "\n";
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", q(file)));
}

}  // namespace

bool isRunFolder(const fs::path& dir) {
  std::ifstream in(dir / "manifest.yaml");
  std::string first;
  return in && std::getline(in, first) && first.rfind("# fipsph run manifest", 0) == 0;
}

fs::path resolveOutputFolder(const fs::path& given) {
  if (given.empty()) throw std::invalid_argument("output directory: the path is empty");
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(given, ec), ec);  // follows symbolic links
  if (ec) {
    throw std::runtime_error(
        fmt::format("output directory {}: cannot resolve the path: {}", q(given), ec.message()));
  }
  if (!p.has_filename()) p = p.parent_path();  // "out/" -> "out"
  const auto refuse = [&](const std::string& what) {
    return std::invalid_argument(fmt::format(
        "--out {}: {} is never used as an output folder (a run would mix its files with what is "
        "there); give a new folder, e.g. --out runs/NAME",
        q(given), what));
  };
  if (!p.has_filename() || p == p.root_path()) throw refuse("a filesystem root");
  if (fs::equivalent(p, fs::current_path(ec), ec)) throw refuse(fmt::format("{}, the current folder,", q(p)));
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    std::error_code hec;
    if (fs::equivalent(p, fs::path(home), hec)) throw refuse(fmt::format("{}, the home folder,", q(p)));
  }
  if (fs::exists(p / ".git", ec) || fs::exists(p / "CMakeLists.txt", ec))
    throw refuse(fmt::format("{}, a project root (it has .git or CMakeLists.txt),", q(p)));
  return p;
}

fs::path checkOutputTarget(const fs::path& given, bool force) {
  const fs::path final = resolveOutputFolder(given);
  std::error_code ec;
  const fs::file_status st = fs::status(final, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw std::runtime_error(fmt::format("output directory {} exists and is not a directory", q(final)));
  }
  if (fs::is_directory(st) && !force && !isRunFolder(final) && !entriesOf(final).empty()) {
    throw std::runtime_error(fmt::format(
        "output directory {} is not empty and is not a fipsph run folder (no manifest.yaml written "
        "by fipsph): give --out a new or empty folder, or add --force to write this run's files "
        "into it (nothing already in it is deleted or overwritten)",
        q(final)));
  }
  return final;
}

OutputDirectory::OutputDirectory(fs::path finalDir, bool force) : force_(force) {
  final_ = checkOutputTarget(finalDir, force);
  std::error_code ec;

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
  const std::vector<std::string> ours = entriesOf(staging_);
  writeLedger(staging_ / kOutputsLedger, ours);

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

  if (!isRunFolder(final_) && !entriesOf(final_).empty()) {
    if (!force_) {
      throw std::runtime_error(fmt::format(
          "output directory {} is no longer empty and is not a run folder: the new output is kept "
          "in {}",
          q(final_), q(staging_)));
    }
    publishInto();
    return;
  }
  // Files in the previous run folder that the program did not write move into the new output.
  const std::vector<std::string> previous = programEntries(final_);
  std::vector<std::string> carried;
  for (const std::string& e : entriesOf(final_)) {
    if (e == kOutputsLedger || contains(previous, e)) continue;
    if (contains(ours, e)) {
      throw std::runtime_error(fmt::format(
          "output directory {}: {} there was not written by the previous run, and this run writes a "
          "file of that name; nothing was changed, the new output is kept in {}",
          q(final_), q(e), q(staging_)));
    }
    carried.push_back(e);
  }
  auto moveCarried = [&](const fs::path& from, const fs::path& to) {
    for (const std::string& e : carried) {
      std::error_code mec;
      fs::rename(from / e, to / e, mec);
      if (mec) return e + ": " + mec.message();
    }
    return std::string();
  };
  if (const std::string failed = moveCarried(final_, staging_); !failed.empty()) {
    (void)moveCarried(staging_, final_);
    throw std::runtime_error(fmt::format("output directory {}: cannot keep the file {} of the previous folder; "
                                         "nothing was changed, the new output is kept in {}",
                                         q(final_), failed, q(staging_)));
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
      (void)moveCarried(staging_, final_);
      throw std::runtime_error(fmt::format("output directory {}: cannot move the previous output aside to {}: {}",
                                           q(final_), q(old), ec.message()));
    }
    fs::rename(staging_, final_, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, final_, back);
      if (!back) (void)moveCarried(staging_, final_);
      throw std::runtime_error(fmt::format(
          "output directory {}: cannot rename staging {} into place: {}{}", q(final_), q(staging_),
          ec.message(), back ? fmt::format(" (and the previous output is left at {})", q(old)) : ""));
    }
  } else {
    (void)moveCarried(staging_, final_);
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

void OutputDirectory::publishInto() {
  const std::vector<std::string> ours = entriesOf(staging_);
  for (const std::string& e : ours) {
    std::error_code ec;
    if (e != kOutputsLedger && fs::exists(fs::symlink_status(final_ / e, ec))) {
      throw std::runtime_error(fmt::format(
          "output directory {} (--force): it already has {}, which this run writes; nothing in it was "
          "changed, the new output is kept in {}",
          q(final_), q(e), q(staging_)));
    }
  }
  for (const std::string& e : ours) {
    if (e == kOutputsLedger) continue;
    std::error_code ec;
    fs::rename(staging_ / e, final_ / e, ec);
    if (ec) {
      throw std::runtime_error(fmt::format("output directory {} (--force): cannot move {} into it: {}; "
                                           "the rest of the new output is in {}",
                                           q(final_), q(e), ec.message(), q(staging_)));
    }
  }
  // the folder is a run folder now: the ledger says which of its files the run wrote
  std::error_code ec;
  if (!fs::exists(final_ / kOutputsLedger, ec)) fs::rename(staging_ / kOutputsLedger, final_ / kOutputsLedger, ec);
  open_ = false;
  published_ = true;
  release();
  fs::remove_all(staging_, ec);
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

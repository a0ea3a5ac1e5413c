#include "app/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace fipsph::io {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  tmp_ = target_;
  tmp_ += ".tmp";
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) fail("cannot open", errno);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::write(const void* data, std::size_t bytes) {
  if (file_ == nullptr) {
    throw std::logic_error(fmt::format("file '{}': write after commit", target_.string()));
  }
  if (bytes == 0) return;
  if (std::fwrite(data, 1, bytes, file_) != bytes) fail("cannot write", errno);
  bytes_ += bytes;
}

void AtomicFile::commit() {
  if (file_ == nullptr) {
    throw std::logic_error(fmt::format("file '{}': committed twice", target_.string()));
  }
  if (std::fflush(file_) != 0 || std::ferror(file_) != 0) fail("cannot write", errno);
  std::FILE* f = std::exchange(file_, nullptr);
  if (std::fclose(f) != 0) {
    const int err = errno;
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    throw std::runtime_error(
        fmt::format("cannot close '{}': {}", tmp_.string(), std::strerror(err)));
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, target_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", tmp_.string(),
                                         target_.string(), ec.message()));
  }
}

void AtomicFile::fail(const char* what, int err) {
  // The destructor removes the partial .tmp file.
  throw std::runtime_error(fmt::format("{} '{}': {}", what, tmp_.string(),
                                       err != 0 ? std::strerror(err) : "I/O error"));
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile file(target);
  file.write(content);
  file.commit();
}

}  // namespace fipsph::io

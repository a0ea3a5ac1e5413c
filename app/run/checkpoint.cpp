#include "app/run/checkpoint.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <fmt/format.h>

#include "app/io/atomic_file.hpp"
#include "app/io/manifest.hpp"


namespace fipsph {

namespace {

constexpr std::string_view kMagic = "fipsph checkpoint\n";
constexpr int kFormat = 1;

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::string checkpointProgram() { return fmt::format("{} (git {})", io::fipsphVersion(), io::fipsphGitRevision()); }

void writeCheckpoint(const std::filesystem::path& file, const CheckpointHeader& header, const StateArchive& archive) {
  const std::string body = archive.serialize();
  std::string text(kMagic);
  text += fmt::format("format: {}\nfipsph: {}\ntime: {}\nstep: {}\nbytes: {}\n---\n", kFormat, header.program,
                      header.time, header.step, body.size());
  text += body;
  const std::uint64_t sum = fnv1a(text);
  char b[8];
  std::memcpy(b, &sum, 8);
  text.append(b, 8);
  io::writeFileAtomically(file, text);
}

StateArchive readCheckpoint(const std::filesystem::path& file, CheckpointHeader& header,
                            const std::string& expectedProgram) {
  const std::string name = file.string();
  // The header first, from its first few hundred bytes; the body only once the header and the
  // file's size agree, so a wrong file (a device, a huge file, another format) costs nothing.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw StateError(fmt::format("{}: {}", name, std::filesystem::exists(file, ec) ? "not a regular file: not a fipsph checkpoint"
                                                                                    : "cannot be read (no checkpoint there?)"));
  const std::uintmax_t fileBytes = std::filesystem::file_size(file, ec);
  std::ifstream in(file, std::ios::binary);
  if (!in || ec) throw StateError(fmt::format("{}: cannot be read (no checkpoint there?)", name));
  constexpr std::size_t kHeaderBytesMax = 4096;
  std::string data(kHeaderBytesMax, '\0');
  in.read(data.data(), static_cast<std::streamsize>(data.size()));
  data.resize(static_cast<std::size_t>(in.gcount()));
  if (data.compare(0, kMagic.size(), kMagic) != 0) throw StateError(fmt::format("{}: not a fipsph checkpoint", name));
  const std::size_t sep = data.find("\n---\n");
  if (sep == std::string::npos) throw StateError(fmt::format("{}: truncated checkpoint (no header end)", name));
  std::istringstream lines(data.substr(kMagic.size(), sep - kMagic.size()));
  std::string line, program;
  long long format = -1, bytes = -1;
  while (std::getline(lines, line)) {
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    if (key == "format") format = std::atoll(value.c_str());
    else if (key == "fipsph") program = value;
    else if (key == "time") header.time = std::strtod(value.c_str(), nullptr);
    else if (key == "step") header.step = std::atoll(value.c_str());
    else if (key == "bytes") bytes = std::atoll(value.c_str());
  }
  const std::size_t start = sep + 5;
  if (format == kFormat && (bytes < 0 || fileBytes != start + static_cast<std::uintmax_t>(bytes) + 8))
    throw StateError(fmt::format("{}: truncated or damaged checkpoint ({} bytes, the header announces {} + 8 after "
                                 "byte {})",
                                 name, fileBytes, bytes, start));
  if (format == kFormat) {
    data.resize(static_cast<std::size_t>(fileBytes));
    const std::size_t have = std::min<std::size_t>(kHeaderBytesMax, static_cast<std::size_t>(fileBytes));
    in.clear();
    in.seekg(static_cast<std::streamoff>(have));
    in.read(data.data() + have, static_cast<std::streamsize>(data.size() - have));
    if (static_cast<std::size_t>(in.gcount()) != data.size() - have)
      throw StateError(fmt::format("{}: truncated checkpoint (it shrank while being read)", name));
  }
  header.program = program;
  if (format != kFormat)
    throw StateError(fmt::format("{}: checkpoint format {}, this build reads format {}", name, format, kFormat));
  std::uint64_t sum;
  std::memcpy(&sum, data.data() + data.size() - 8, 8);
  if (sum != fnv1a(std::string_view(data).substr(0, data.size() - 8)))
    throw StateError(fmt::format("{}: damaged checkpoint (checksum mismatch)", name));
  if (program != expectedProgram)
    throw StateError(fmt::format(
        "{}: written by fipsph {}, this is fipsph {}: a checkpoint continues bit-identically only in the "
        "build that wrote it (resume with that build, or run the scene again)",
        name, program, expectedProgram));
  return StateArchive::parse(std::string_view(data).substr(start, static_cast<std::size_t>(bytes)), name);
}

}  // namespace fipsph

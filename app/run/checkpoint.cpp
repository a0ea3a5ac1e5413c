#include "app/run/checkpoint.hpp"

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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StateError(fmt::format("{}: cannot be read (no checkpoint there?)", name));
  std::ostringstream all;
  all << in.rdbuf();
  const std::string data = all.str();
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
  header.program = program;
  if (format != kFormat)
    throw StateError(fmt::format("{}: checkpoint format {}, this build reads format {}", name, format, kFormat));
  const std::size_t start = sep + 5;
  if (bytes < 0 || data.size() != start + static_cast<std::size_t>(bytes) + 8)
    throw StateError(fmt::format("{}: truncated or damaged checkpoint ({} bytes, the header announces {} + 8 after "
                                 "byte {})",
                                 name, data.size(), bytes, start));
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

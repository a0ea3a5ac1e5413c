#include "app/run/run_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "app/run/run.hpp"
#include "core/scene/scene_parser.hpp"
#include "strategies/registry.hpp"

namespace fipsph {

bool frameIsWhole(const std::filesystem::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) return false;
  char tail[32] = {};
  const bool sought = std::fseek(f, -static_cast<long>(sizeof tail), SEEK_END) == 0;
  const std::size_t got = sought ? std::fread(tail, 1, sizeof tail, f) : 0;
  std::fclose(f);
  return std::string_view(tail, got).find("</VTKFile>") != std::string_view::npos;
}

void carryOverOutput(const ResumePoint& from, const io::OutputDirectory& out, const FrameWriter& frames,
                     const std::string& sceneName, std::int64_t rows) {
  std::vector<double> sizes;
  from.archive.get("run.frame_bytes", sizes);
  for (int k = 0; k < frames.frames(); ++k) {
    const auto name = fmt::format("frames/{}_{:06d}.vtu", sceneName, k);
    const auto source = from.source / name;
    if (!std::filesystem::is_regular_file(source))
      throw StateError(fmt::format("{}: frame {} of the checkpointed run is missing", source.string(), k));
    std::error_code sec;
    const auto bytes = std::filesystem::file_size(source, sec);
    if (static_cast<std::size_t>(k) < sizes.size() && static_cast<double>(bytes) != sizes[static_cast<std::size_t>(k)])
      throw StateError(fmt::format("{}: frame {} of the checkpointed run has {} bytes, the checkpoint recorded {:.0f}: "
                                   "it was changed or cut short; the run cannot be continued bit-identically from "
                                   "this folder",
                                   source.string(), k, bytes, sizes[static_cast<std::size_t>(k)]));
    if (!frameIsWhole(source))
      throw StateError(fmt::format("{}: frame {} of the checkpointed run is cut short or damaged (it does not end "
                                   "with </VTKFile>); the run cannot be continued bit-identically from this folder",
                                   source.string(), k));
    const auto target = out.path(name);
    std::error_code ec;
    std::filesystem::create_hard_link(source, target, ec);
    if (ec) std::filesystem::copy_file(source, target);
  }
  const auto csv = from.source / "diagnostics.csv";
  std::FILE* in = std::fopen(csv.c_str(), "rb");
  if (in == nullptr) throw StateError(fmt::format("{}: cannot be read", csv.string()));
  const auto written = out.path("diagnostics.csv");
  std::FILE* outFile = std::fopen(written.c_str(), "wb");
  if (outFile == nullptr) {
    std::fclose(in);
    throw std::runtime_error(fmt::format("{}: cannot be written: {}", written.string(), std::strerror(errno)));
  }
  // line by line, each at most a few kilobytes per column: a row far longer is not a row
  constexpr std::size_t kLineBytesMax = 1u << 20;
  std::string line;
  std::int64_t lines = 0;  // the header and `rows` rows
  std::size_t fields = 0;  // the header's
  std::string problem;
  for (int c = 0; lines <= rows && problem.empty() && (c = std::fgetc(in)) != EOF;) {
    line.push_back(static_cast<char>(c));
    if (line.size() > kLineBytesMax) problem = fmt::format("line {} is longer than {} bytes", lines + 1, kLineBytesMax);
    if (c != '\n') continue;
    const std::size_t commas = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (lines == 0) {
      fields = commas;
    } else {
      std::string step = line.substr(0, std::min(line.find(','), line.size() - 1)).substr(0, 24);
      for (char& ch : step)
        if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) > 0x7e) ch = '?';
      if (commas != fields || step != std::to_string(lines))
        problem = fmt::format("line {} is not the row of step {} (it begins '{}', with {} of the header's {} "
                              "columns): a row was duplicated, lost or edited",
                              lines + 1, lines, step, commas + 1, fields + 1);
    }
    if (problem.empty() && std::fwrite(line.data(), 1, line.size(), outFile) != line.size()) break;
    line.clear();
    ++lines;
  }
  std::fclose(in);
  const bool writeFailed = std::ferror(outFile) != 0;
  const int writeErrno = errno;
  const bool closed = std::fclose(outFile) == 0;
  if (writeFailed || !closed)
    throw std::runtime_error(fmt::format("{}: cannot be written: {}", written.string(),
                                         std::strerror(writeFailed ? writeErrno : errno)));
  if (!problem.empty())
    throw StateError(fmt::format("{}: {}; the run cannot be continued bit-identically from this folder",
                                 csv.string(), problem));
  if (lines != rows + 1)
    throw StateError(fmt::format("{}: has {} rows, the checkpoint was written after {}", csv.string(),
                                 std::max<std::int64_t>(lines - 1, 0), rows));
}

std::filesystem::path stagingTarget(const std::filesystem::path& dir) {
  const std::string name = dir.filename().string();
  const auto at = name.rfind(".partial-");
  if (at == std::string::npos || at == 0) return {};
  const std::string tail = name.substr(at + 9);
  const auto dash = tail.find('-');
  const std::string pid = tail.substr(0, dash), k = dash == std::string::npos ? "1" : tail.substr(dash + 1);
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 18 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(pid) || !digits(k)) return {};
  return dir.parent_path() / name.substr(0, at);
}

std::vector<std::filesystem::path> stagingFoldersOf(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::absolute(dir, ec).parent_path();
  const std::string prefix = dir.filename().string() + ".partial-";
  for (std::filesystem::directory_iterator it(parent, ec), end; !ec && it != end && found.size() < 10000; it.increment(ec))
    if (it->path().filename().string().rfind(prefix, 0) == 0 && !stagingTarget(it->path()).empty())
      found.push_back(dir.parent_path() / it->path().filename());
  std::sort(found.begin(), found.end());
  return found;
}

// A manifest.yaml is a few kilobytes plus the scene: anything far larger is not one (and is not
// parsed, so a file linked to /dev/zero cannot fill the memory).
constexpr std::uintmax_t kManifestBytesMax = 64u << 20;

YAML::Node loadManifest(const std::filesystem::path& manifest) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(manifest, ec);
  if (ec) throw StateError(fmt::format("{}: cannot be read: {}", manifest.string(), ec.message()));
  if (size > kManifestBytesMax)
    throw StateError(fmt::format("{}: {} bytes, more than a manifest has ({} at most): not a run manifest",
                                 manifest.string(), size, kManifestBytesMax));
  return YAML::LoadFile(manifest.string());
}

std::string manifestScene(const std::filesystem::path& manifest) {
  try {
    const YAML::Node m = loadManifest(manifest);
    if (!m["scene"]) throw StateError(fmt::format("{}: has no scene", manifest.string()));
    return m["scene"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw StateError(fmt::format("{}: cannot be read: {}", manifest.string(), e.what()));
  }
}

std::string manifestStartTime(const std::filesystem::path& manifest) {
  try {
    if (!std::filesystem::exists(manifest)) return {};
    const YAML::Node m = loadManifest(manifest);
    return m["start_time"] ? m["start_time"].as<std::string>() : std::string();
  } catch (const std::exception&) {
    return {};
  }
}

std::string manifestStatus(const std::filesystem::path& manifest) {
  try {
    const YAML::Node m = loadManifest(manifest);
    return m["status"] ? m["status"].as<std::string>() : std::string();
  } catch (const std::exception&) {
    return {};
  }
}

RunSummary summaryFromRunFolder(const std::string& dir) {
  const std::filesystem::path file = std::filesystem::path(dir) / "manifest.yaml";
  RunSummary s;
  s.outDir = dir;
  try {
    const YAML::Node m = loadManifest(file);
    const std::string status = m["status"] ? m["status"].as<std::string>() : std::string();
    s.completed = status == "completed" || status == "stopped";
    s.stoppedAtMaxSteps = status == "stopped";
    if (status == "broke" && m["reason"]) s.breakReason = m["reason"].as<std::string>();
    const YAML::Node summary = m["summary"];
    if (!summary || !summary.IsMap()) throw StateError(fmt::format("{}: has no summary (the run did not end)", file.string()));
    for (const auto& kv : summary) {
      const std::string key = kv.first.as<std::string>();
      const auto number = [&] { return kv.second.as<double>(); };
      if (key == "steps") s.steps = kv.second.as<std::int64_t>();
      else if (key == "simulated_time") s.simulatedTime = number();
      else if (key == "wall_seconds") s.wallSeconds = number();
      else if (key == "particle_steps_per_second") s.particleStepsPerSecond = number();
      else if (key == "reference") s.referenceName = kv.second.as<std::string>();
      else if (key == "checkpoint_time") s.checkpointTime = number();
      else if (key == "checkpoint_step") s.checkpointStep = kv.second.as<std::int64_t>();
      else if (key.rfind("error.", 0) == 0) s.errors.emplace_back(key.substr(6), number());
      else if (key.rfind("statistics.", 0) == 0) s.statistics.emplace_back(key.substr(11), number());
      else if (key.rfind("stage_seconds.", 0) == 0) {
        std::string stage = key.substr(14);
        for (char& c : stage)
          if (c == '_') c = ' ';
        s.stages.push_back({stage, number()});
      }
    }
  } catch (const YAML::Exception& e) {
    throw StateError(fmt::format("{}: cannot be read: {}", file.string(), e.what()));
  }
  return s;
}

bool runFolderHoldsScene(const std::string& dir, const Scene& scene) {
  try {
    const std::string folderScene = manifestScene(std::filesystem::path(dir) / "manifest.yaml");
    // compared as resolved scenes, both read under one name (toYaml names its source)
    return toYaml(loadSceneFromText(folderScene, "scene")) ==
           toYaml(loadSceneFromText(toYaml(withTreatmentDefaults(scene)), "scene"));
  } catch (const std::exception&) {
    return false;
  }
}

std::string runFolderStatus(const std::string& dir) {
  return manifestStatus(std::filesystem::path(dir) / "manifest.yaml");
}

std::vector<std::string> continuableStagingFolders(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& p : stagingFoldersOf(dir))
    if (!std::filesystem::exists(p / io::kOutputsLedger)) found.push_back(p.string());
  return found;
}

}  // namespace fipsph

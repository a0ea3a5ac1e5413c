#include "app/run/ablation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

#include <optional>

#include <yaml-cpp/yaml.h>

#include "app/io/atomic_file.hpp"
#include "app/io/output_directory.hpp"
#include "app/io/output_lock.hpp"
#include "app/run/interrupt.hpp"
#include "core/parallel/distributed_domain.hpp"
#include "core/scene/scene_parser.hpp"
#include "core/state_archive.hpp"

namespace fipsph {

namespace {

std::string number(double v) {
  if (std::isnan(v)) return "-";
  return fmt::format("{:.4g}", v);
}

// Every key that appears in any row, in first-seen order.
std::vector<std::string> keysOf(const std::vector<AblationRow>& rows, bool errors) {
  std::vector<std::string> keys;
  for (const AblationRow& r : rows)
    for (const auto& [k, v] : errors ? r.summary.errors : r.summary.statistics) {
      (void)v;
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    }
  return keys;
}

double valueOf(const std::vector<std::pair<std::string, double>>& list, const std::string& key) {
  for (const auto& [k, v] : list)
    if (k == key) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

// The ablation folder may be new, empty or an earlier ablation's (its ablation.csv); with
// --force a non-empty other folder, unless a file the ablation writes is there.
void checkAblationFolder(const AblationOptions& options) {
  namespace fs = std::filesystem;
  const fs::path dir = io::resolveOutputFolder(options.outDir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || fs::is_empty(dir, ec) || fs::exists(dir / "ablation.csv", ec) ||
      fs::exists(dir / "ablation.yaml", ec))
    return;
  if (!options.force)
    throw std::runtime_error(fmt::format(
        "ablation folder '{}' is not empty and is not an ablation folder (no ablation.csv): give --out a "
        "new or empty folder, or add --force to write the ablation into it (nothing in it is deleted or "
        "overwritten)",
        dir.string()));
  for (const char* name : {"ablation.md", "ablation.png", "ablation.yaml"})
    if (fs::exists(dir / name, ec))
      throw std::runtime_error(fmt::format("ablation folder '{}' (--force): it already has {}, which the "
                                           "ablation writes; nothing was changed", dir.string(), name));
}

}  // namespace

namespace {

// What a continued ablation needs: the scene as the ablation resolved it and its treatments.
constexpr const char* kAblationRecord = "ablation.yaml";
constexpr std::uintmax_t kAblationRecordBytesMax = 64u << 20;

// The scene treatment `spec` runs: "model" or "model:key=value+key=value" (options of that
// treatment; the scene's own options belong to the scene's model).
Scene sceneFor(const Scene& scene, const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string model = spec.substr(0, colon);
  Scene s = scene;
  if (s.interface.model != model || colon != std::string::npos) s.interface.options = {};
  s.interface.model = model;
  if (colon != std::string::npos) {
    std::size_t start = colon + 1;
    while (start < spec.size()) {
      const std::size_t plus = spec.find('+', start);
      const std::string kv = spec.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument(
            fmt::format("ablate --models '{}': '{}' is not key=value (e.g. fip:row=split_source)", spec, kv));
      s.interface.options.set(kv.substr(0, eq), ParamValue{kv.substr(eq + 1)});
      if (plus == std::string::npos) break;
      start = plus + 1;
    }
  }
  return s;
}

// DIR/<spec with : + = as _>
std::string runFolderFor(const std::string& ablationDir, const std::string& spec) {
  std::string name = spec;
  for (char& c : name)
    if (c == ':' || c == '+' || c == '=') c = '_';
  return (std::filesystem::path(ablationDir) / name).string();
}

// `continuing`: an ablation continued (resumeAblation): a treatment whose run ended is read
// from its folder, an interrupted or killed one is resumed, the others run.
std::vector<AblationRow> runTreatments(const Scene& scene, const AblationOptions& options, bool continuing) {
  std::vector<AblationRow> rows;
  for (const std::string& spec : options.models) {
    // a signal that came while the previous treatment published (after its last check) stops
    // the ablation here, before the next treatment starts
    if (interruptSignal() != 0) break;
    AblationRow row;
    row.model = spec;
    RunOptions ro;
    ro.outDir = runFolderFor(options.outDir, spec);
    ro.progress = options.progress;
    ro.commandLine = options.commandLine;
    ro.force = options.force;
    try {
      const Scene s = sceneFor(scene, spec);
      const std::string status = continuing ? runFolderStatus(ro.outDir) : std::string();
      const auto staged = continuing ? continuableStagingFolders(ro.outDir) : std::vector<std::string>{};
      if (continuing && !status.empty() && !runFolderHoldsScene(ro.outDir, s))
        throw StateError(fmt::format("{} holds a run of another scene than this ablation's record ({}): move it "
                                     "away, then continue the ablation again (nothing was changed)",
                                     ro.outDir, kAblationRecord));
      if (status == "completed" || status == "broke" || status == "stopped") {
        row.summary = summaryFromRunFolder(ro.outDir);
      } else if (!staged.empty() && std::filesystem::exists(std::filesystem::path(staged.front()) / "checkpoint.bin")) {
        row.summary = resumeRun(staged.front(), {}, ro);  // killed during this treatment
      } else if (status == "interrupted" && std::filesystem::exists(std::filesystem::path(ro.outDir) / "checkpoint.bin")) {
        row.summary = resumeRun(ro.outDir, {}, ro);
      } else {
        row.summary = runScene(s, ro);
      }
      row.ran = true;
    } catch (const std::exception& e) {
      // several ranks: an error may be one rank's alone (the writer's lock, its files), and the
      // others would wait for it in the next treatment's exchanges: the ablation stops on all
      if (DistributedDomain::launchedRanks() > 1) throw;
      row.error = e.what();
      if (const std::string left = outputAfterFailure(); !left.empty()) row.error += "; " + left;
    }
    const bool interrupted = row.ran && row.summary.interruptedBy != 0;
    rows.push_back(std::move(row));
    if (interrupted) break;  // a signal stops the ablation, not only this treatment
  }
  return rows;
}


void writeRecord(const std::filesystem::path& dir, const Scene& scene, const AblationOptions& options) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "models" << YAML::Value << YAML::Flow << options.models;
  e << YAML::Key << "force" << YAML::Value << options.force;
  e << YAML::Key << "scene" << YAML::Value << YAML::Literal << toYaml(scene) << YAML::EndMap;
  io::writeFileAtomically(dir / kAblationRecord, std::string("# fipsph ablation: continue it with fipsph resume DIR\n") +
                                                     e.c_str() + "\n");
}

void writeTables(const std::filesystem::path& dir, const Scene& scene, const std::vector<AblationRow>& rows) {
  io::writeFileAtomically(dir / "ablation.md", ablationMarkdown(scene, rows));
  io::writeFileAtomically(dir / "ablation.csv", ablationCsv(rows));
}

}  // namespace

std::vector<AblationRow> runAblation(const Scene& scene, const AblationOptions& options) {
  if (options.models.empty()) throw std::invalid_argument("ablate: --models names no treatment");
  for (std::size_t i = 0; i < options.models.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (options.models[i] == options.models[j])
        throw std::invalid_argument(fmt::format("ablate: treatment '{}' is named twice", options.models[i]));
  for (const std::string& spec : options.models) (void)sceneFor(scene, spec);  // malformed specs before anything runs
  checkAblationFolder(options);
  const bool writer = DistributedDomain::launchedRank() == 0;  // several ranks: the first writes
  const std::filesystem::path dir = io::resolveOutputFolder(options.outDir);
  std::optional<io::OutputLock> lock;
  if (writer) {
    lock.emplace(dir);
    std::filesystem::create_directories(dir);
    writeRecord(dir, scene, options);
  }
  const std::vector<AblationRow> rows = runTreatments(scene, options, false);
  if (writer) writeTables(dir, scene, rows);
  return rows;
}

bool isAblationFolder(const std::string& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(std::filesystem::path(dir) / kAblationRecord, ec);
}

std::vector<AblationRow> resumeAblation(const std::string& dirName, AblationOptions& options, Scene& scene) {
  namespace fs = std::filesystem;
  const fs::path dir = io::resolveOutputFolder(dirName);
  const fs::path record = dir / kAblationRecord;
  std::error_code ec;
  const auto size = fs::file_size(record, ec);
  if (ec || size > kAblationRecordBytesMax)
    throw StateError(fmt::format("resume {}: {} cannot be read{}", dirName, record.string(),
                                 ec ? ": " + ec.message() : fmt::format(" ({} bytes: not an ablation record)", size)));
  std::optional<io::OutputLock> lock;
  const bool writer = DistributedDomain::launchedRank() == 0;
  if (writer) lock.emplace(dir);
  try {
    const YAML::Node r = YAML::LoadFile(record.string());
    options.models = r["models"].as<std::vector<std::string>>();
    options.force = r["force"] && r["force"].as<bool>();
    scene = loadSceneFromText(r["scene"].as<std::string>(), record.string());
  } catch (const YAML::Exception& e) {
    throw StateError(fmt::format("resume {}: {} cannot be read: {}", dirName, record.string(), e.what()));
  }
  options.outDir = dir.string();
  const std::vector<AblationRow> rows = runTreatments(scene, options, true);
  if (writer) writeTables(dir, scene, rows);
  return rows;
}

std::string ablationMarkdown(const Scene& scene, const std::vector<AblationRow>& rows) {
  const auto errorKeys = keysOf(rows, true), statKeys = keysOf(rows, false);
  std::string t = fmt::format("# Ablation: {}\n\nScene `{}` ({}), reference `{}`, identical initial particles.\n\n",
                              scene.name, scene.sourceFile, scene.description, scene.reference.type);
  t += "| treatment | status | steps | simulated [s] |";
  for (const auto& k : errorKeys) t += fmt::format(" {} |", k);
  for (const auto& k : statKeys) t += fmt::format(" {} |", k);
  t += "\n|---|---|---|---|";
  for (std::size_t k = 0; k < errorKeys.size() + statKeys.size(); ++k) t += "---|";
  t += "\n";
  for (const AblationRow& r : rows) {
    if (!r.ran) {
      t += fmt::format("| {} | not run: {} |\n", r.model, r.error);
      continue;
    }
    t += fmt::format("| {} | {} | {} | {} |", r.model,
                     r.summary.interruptedBy      ? "interrupted"
                     : r.summary.stoppedAtMaxSteps ? "stopped at max_steps"
                     : r.summary.completed         ? "completed"
                                                   : "broke",
                     r.summary.steps, number(r.summary.simulatedTime));
    for (const auto& k : errorKeys) t += fmt::format(" {} |", number(valueOf(r.summary.errors, k)));
    for (const auto& k : statKeys) t += fmt::format(" {} |", number(valueOf(r.summary.statistics, k)));
    t += "\n";
  }
  for (const AblationRow& r : rows)
    if (r.ran && !r.summary.breakReason.empty()) t += fmt::format("\n{}: {}\n", r.model, r.summary.breakReason);
  if (!scene.interface.options.empty())
    for (const AblationRow& r : rows)
      if (r.model == scene.interface.model)
        t += fmt::format("\n{} ran with the scene's interface.options (the scene's own model keeps them).\n", r.model);
  return t;
}

std::string ablationCsv(const std::vector<AblationRow>& rows) {
  const auto errorKeys = keysOf(rows, true), statKeys = keysOf(rows, false);
  std::string t = "model,ran,completed,steps,simulated_time";
  for (const auto& k : errorKeys) t += ",error." + k;
  for (const auto& k : statKeys) t += "," + k;
  t += "\n";
  for (const AblationRow& r : rows) {
    t += fmt::format("{},{},{},{},{}", r.model, r.ran ? 1 : 0, r.ran && r.summary.completed ? 1 : 0,
                     r.summary.steps, r.summary.simulatedTime);
    for (const auto& k : errorKeys) t += fmt::format(",{}", valueOf(r.summary.errors, k));
    for (const auto& k : statKeys) t += fmt::format(",{}", valueOf(r.summary.statistics, k));
    t += "\n";
  }
  return t;
}

}  // namespace fipsph

// fipsph: the command-line program. A thin layer over the scene parser and app/run/run.hpp:
// parse arguments, load and validate the scene, run or describe it, report.
//
// Exit codes: 0 success, 1 scene or setup error, 2 usage error, 3 the run broke.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/cli/arguments.hpp"
#include "app/run/ablation.hpp"
#include "app/run/growth.hpp"
#include "app/io/shell_quote.hpp"
#include "app/run/interrupt.hpp"
#include "app/run/run.hpp"
#include "app/io/manifest.hpp"
#include "core/memory_policy.hpp"
#include "core/parallel/distributed_domain.hpp"
#include "core/scene/builtin_scenes.hpp"
#include "core/scene/scene_parser.hpp"
#include "solvers/pressure_solver.hpp"
#include "strategies/registry.hpp"

namespace {

using namespace fipsph;

constexpr int kOk = 0;
constexpr int kSceneError = 1;
constexpr int kUsageError = 2;
constexpr int kRunBroke = 3;

// Errors every rank meets alike (usage, the scene) are printed by the first rank only when
// mpirun started several; a runtime error may be one rank's own and is printed by each.
bool firstRank() { return DistributedDomain::launchedRank() == 0; }

int usageError(const std::string& message, const std::string& topic) {
  if (!firstRank()) return kUsageError;
  const std::string command = topic.empty() ? "fipsph" : "fipsph " + topic;
  fmt::print(stderr, "fipsph: {}\nTry '{} --help'.\n", message, command);
  return kUsageError;
}

int sceneError(const SceneError& e, const std::string& source) {
  if (!firstRank()) return kSceneError;
  fmt::print(stderr, "{}\n", e.what());
  const std::size_t n = e.issues().size();
  fmt::print(stderr, "fipsph: {} error{} in scene {}\n", n, n == 1 ? "" : "s", source);
  return kSceneError;
}

// Text for stdout. A closed stdout (`| head`) loses the text, never the run: SIGPIPE is ignored
// (app/run/interrupt.hpp) and a failed write is not an error of the run. Started on several
// MPI ranks: the first rank prints, the others compute with it silently.
void printOut(const std::string& text) {
  if (DistributedDomain::launchedRank() != 0) return;
  (void)std::fwrite(text.data(), 1, text.size(), stdout);
  (void)std::fflush(stdout);
}

// Several MPI ranks: an error may be this rank's alone (a full disk on the writing rank), and
// the others would wait for it in the next exchange: every rank is stopped with the code.
int stopAllRanks(int code) {
  if (DistributedDomain::launchedRanks() > 1) DistributedDomain::abortAll(code);
  return code;
}

int runtimeError(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr)
    fmt::print(stderr, "fipsph: error: out of memory (std::bad_alloc): the scene needs more memory than this "
                       "machine has; use a coarser resolution or smaller fluid regions\n");
  else if (DistributedDomain::launchedRanks() > 1)
    fmt::print(stderr, "fipsph: error (rank {} of {}): {}\n", DistributedDomain::launchedRank(),
               DistributedDomain::launchedRanks(), e.what());
  else
    fmt::print(stderr, "fipsph: error: {}\n", e.what());
  if (const std::string left = outputAfterFailure(); !left.empty() && DistributedDomain::launchedRank() == 0)
    fmt::print(stderr, "fipsph: {}\n", left);
  return stopAllRanks(kSceneError);
}

// The scene named on the command line, or the built-in one (the dam break; for `ablate` the
// two-phase drop). A missing file is a usage error (the caller checks first); anything wrong
// inside it throws SceneError.
Scene loadRequestedScene(const cli::Arguments& args) {
  if (args.scenePath.empty())
    return loadSceneFromText(args.command == cli::Command::Ablate ? builtinAblationSceneText() : builtinDefaultSceneText(),
                             "<built-in>", args.overrides);
  return loadScene(args.scenePath, args.overrides);
}

// The summary, the one line saying how an interrupted or broken run ended, the exit code.
int runEnded(const RunSummary& summary) {
  printOut(formatSummary(summary));
  if (summary.interruptedBy != 0) {
    if (summary.rank == 0)
      fmt::print(stderr,
                 "fipsph: interrupted by {} at t = {} s (step {}); its frames, diagnostics.csv, {}manifest (status: "
                 "interrupted) are in {}{}\n",
                 signalName(summary.interruptedBy), summary.simulatedTime, summary.steps,
                 summary.checkpointStep >= 0 ? "checkpoint and " : "", summary.outDir,
                 summary.checkpointStep >= 0 ? fmt::format("; continue with: fipsph resume {}", io::shellQuote(summary.outDir))
                                             : std::string());
    return 128 + summary.interruptedBy;
  }
  if (!summary.breakReason.empty()) {
    if (summary.rank == 0) fmt::print(stderr, "fipsph: the run broke: {}\n", summary.breakReason);
    return kRunBroke;
  }
  return kOk;
}

int run(const cli::Arguments& args, const std::vector<std::string>& commandLine) {
  const std::string source = args.scenePath.empty() ? "<built-in>" : args.scenePath;
  Scene scene;
  try {
    scene = loadRequestedScene(args);
  } catch (const SceneError& e) {
    return sceneError(e, source);  // nothing was written: runScene never saw this scene
  }
  RunOptions options;
  options.outDir = args.outDir.empty() ? (std::filesystem::path("runs") / scene.name).string()
                                       : args.outDir;
  options.progress = !args.quiet;
  options.commandLine = commandLine;
  options.force = args.force;
  RunSummary summary;
  try {
    summary = runScene(scene, options);
  } catch (const SceneError& e) {
    return stopAllRanks(sceneError(e, source));
  } catch (const std::exception& e) {
    return runtimeError(e);
  }
  return runEnded(summary);
}

int ablationEnded(const Scene& scene, const AblationOptions& options, const std::vector<AblationRow>& rows);

int resume(const cli::Arguments& args, const std::vector<std::string>& commandLine) {
  if (isAblationFolder(args.runDir)) {
    // an ablation: its remaining treatments, then its table anew
    if (!args.overrides.empty())
      return usageError(fmt::format("resume {}: an ablation is continued as it was recorded; --set is not allowed",
                                    args.runDir), "resume");
    AblationOptions options;
    options.progress = !args.quiet;
    options.commandLine = commandLine;
    Scene scene;
    std::vector<AblationRow> rows;
    try {
      rows = resumeAblation(args.runDir, options, scene);
    } catch (const std::exception& e) {
      return runtimeError(e);
    }
    options.outDir = args.runDir;
    return ablationEnded(scene, options, rows);
  }
  RunOptions options;
  options.progress = !args.quiet;
  options.commandLine = commandLine;
  RunSummary summary;
  try {
    summary = resumeRun(args.runDir, args.overrides, options);
  } catch (const SceneError& e) {
    return sceneError(e, args.runDir);
  } catch (const std::exception& e) {
    return runtimeError(e);
  }
  return runEnded(summary);
}

int validate(const cli::Arguments& args) {
  Scene scene;
  std::string description;
  try {
    scene = loadRequestedScene(args);
    description = checkSceneSetup(scene);
  } catch (const SceneError& e) {
    return sceneError(e, args.scenePath);
  } catch (const std::exception& e) {
    return runtimeError(e);
  }
  // The description as YAML comments, so that stdout stays a scene file.
  std::string comment = "# ";
  for (const char c : description) comment += c == '\n' ? std::string("\n# ") : std::string(1, c);
  printOut(fmt::format("{}\n# What a run would build:\n{}\n", toYaml(withTreatmentDefaults(scene)), comment));
  fmt::print(stderr, "fipsph: scene {} is valid\n", args.scenePath);
  return kOk;
}

// The table, the figure, the line saying how an interrupted ablation ended, the exit code.
int ablationEnded(const Scene& scene, const AblationOptions& options, const std::vector<AblationRow>& rows) {
  printOut(ablationMarkdown(scene, rows));
  // The figure, from the runs' own output, with Debian's matplotlib when it is installed.
#ifdef FIPSPH_SOURCE_DIR
  const std::filesystem::path script =
      std::filesystem::path(FIPSPH_SOURCE_DIR) / "experiments" / "ablation" / "plot_ablation.py";
  std::error_code ec;
  if (DistributedDomain::launchedRank() == 0 && std::filesystem::exists("/usr/bin/python3", ec) &&
      std::filesystem::exists(script, ec)) {
    const std::string cmd = fmt::format("/usr/bin/python3 {} {} > /dev/null 2>&1", io::shellQuote(script.string()),
                                        io::shellQuote(options.outDir));
    if (std::system(cmd.c_str()) == 0)
      printOut(fmt::format("figure: {}/ablation.png\n", options.outDir));
    else
      fmt::print(stderr, "fipsph: note: the figure was not made ({} failed)\n", script.string());
  }
#endif
  bool allRan = true;
  for (const AblationRow& r : rows) {
    allRan = allRan && r.ran;
    if (r.ran && r.summary.interruptedBy != 0) {
      if (r.summary.rank == 0)
        fmt::print(stderr,
                   "fipsph: interrupted by {} during {} at t = {} s; the treatments after it did not run; continue "
                   "the ablation with: fipsph resume {}\n",
                   signalName(r.summary.interruptedBy), r.model, r.summary.simulatedTime,
                   io::shellQuote(options.outDir));
      return 128 + r.summary.interruptedBy;
    }
  }
  if (const int sig = interruptSignal(); sig != 0 && rows.size() < options.models.size()) {
    // the signal came as a treatment published: the ablation stopped before the next one
    fmt::print(stderr, "fipsph: interrupted by {} after {}; the treatments after it did not run; continue the "
                       "ablation with: fipsph resume {}\n",
               signalName(sig), rows.empty() ? std::string("the start") : rows.back().model, io::shellQuote(options.outDir));
    return 128 + sig;
  }
  return allRan ? kOk : kSceneError;
}

int ablate(const cli::Arguments& args, const std::vector<std::string>& commandLine) {
  const std::string source = args.scenePath.empty() ? "<built-in>" : args.scenePath;
  Scene scene;
  try {
    scene = loadRequestedScene(args);
  } catch (const SceneError& e) {
    return sceneError(e, source);
  }
  AblationOptions options;
  if (!args.models.empty()) options.models = args.models;
  options.outDir = args.outDir.empty()
                       ? (std::filesystem::path("runs") / (scene.name + "-ablation")).string()
                       : args.outDir;
  options.progress = !args.quiet;
  options.commandLine = commandLine;
  options.force = args.force;
  std::vector<AblationRow> rows;
  try {
    rows = runAblation(scene, options);
  } catch (const std::exception& e) {
    return runtimeError(e);
  }
  return ablationEnded(scene, options, rows);
}

int growth(const cli::Arguments& args) {
  Scene scene;
  try {
    scene = loadRequestedScene(args);
  } catch (const SceneError& e) {
    return sceneError(e, args.scenePath);
  }
  GrowthOptions options;
  options.iterations = args.iterations;
  options.amplitude = args.amplitude;
  options.restPositions = args.restPositions;
  options.outDir = args.outDir.empty() ? (std::filesystem::path("runs") / (scene.name + "-growth")).string()
                                       : args.outDir;
  try {
    const GrowthResult r = measureGrowth(scene, options);
    printOut(fmt::format("{}output: {}\n", formatGrowth(scene, r), options.outDir));
  } catch (const std::exception& e) {
    return runtimeError(e);
  }
  return kOk;
}

int version() {
  printOut(fmt::format("fipsph {} (git {})\n", io::fipsphVersion(), io::fipsphGitRevision()));
  try {
    printOut(fmt::format("{}\n", solverLibraryVersions()));
  } catch (const std::exception&) {
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> commandLine(argv, argv + argc);
  const std::vector<std::string> args(commandLine.begin() + (argc > 0 ? 1 : 0), commandLine.end());
  installInterruptHandlers();
  try {
    keepFreedMemoryMapped();
  } catch (const std::invalid_argument& e) {
    return usageError(e.what(), "");
  }
  try {
    cli::Arguments parsed;
    try {
      parsed = cli::parseArguments(args);
    } catch (const cli::UsageError& e) {
      return usageError(e.what(), e.topic());
    }
    const std::string topic = parsed.command == cli::Command::Validate ? "validate"
                              : parsed.command == cli::Command::Ablate ? "ablate"
                              : parsed.command == cli::Command::Growth ? "growth"
                              : parsed.command == cli::Command::Resume ? "resume"
                                                                       : "run";
    if ((parsed.command == cli::Command::Run || parsed.command == cli::Command::Validate ||
         parsed.command == cli::Command::Ablate || parsed.command == cli::Command::Growth) &&
        !parsed.scenePath.empty()) {
      std::error_code ec;
      if (!std::filesystem::exists(parsed.scenePath, ec))
        return usageError(fmt::format("scene file '{}' not found", parsed.scenePath), topic);
    }
    // Started by mpirun with several ranks: `run`, `ablate` and `resume` decompose the step over
    // them (docs/parallel.md); `validate` and `growth` are one-process work.
    if (const int ranks = DistributedDomain::launchedRanks();
        ranks > 1 && (parsed.command == cli::Command::Validate || parsed.command == cli::Command::Growth)) {
      if (DistributedDomain::launchedRank() == 0)
        fmt::print(stderr,
                   "fipsph {}: started on {} MPI ranks: only 'run', 'ablate' and 'resume' run on several ranks "
                   "('{}' is one-process work); run it without mpirun\n",
                   topic, ranks, topic);
      return kUsageError;
    }
    switch (parsed.command) {
      case cli::Command::Help:
        printOut(cli::usage(parsed.helpTopic));
        return kOk;
      case cli::Command::Version:
        return version();
      case cli::Command::Run:
        return run(parsed, commandLine);
      case cli::Command::Validate:
        return validate(parsed);
      case cli::Command::Ablate:
        return ablate(parsed, commandLine);
      case cli::Command::Growth:
        return growth(parsed);
      case cli::Command::Resume:
        return resume(parsed, commandLine);
    }
  } catch (const std::exception& e) {
    return runtimeError(e);
  }
  return kOk;
}

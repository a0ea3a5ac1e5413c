// Running a scene end to end: particles, effects, interface model, solver, the time loop,
// diagnostics and output. The command-line program is a thin layer over these two calls.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"

namespace fipsph {

struct RunOptions {
  std::string outDir;                    // final output directory (created or replaced on success)
  bool progress = true;                  // print progress lines to stderr
  std::vector<std::string> commandLine;  // recorded in the manifest
  bool force = false;                    // write into a non-empty folder that is not a run folder
  // another process writing outDir: wait until it is done (else: refused, naming it). For test
  // suites and scripts that run the same case from several processes.
  bool waitForOutput = false;
};

struct StageTime {
  std::string stage;       // e.g. "neighbour search", "ppe solve"
  double seconds = 0.0;    // total wall time [s]
};

struct RunSummary {
  bool completed = false;        // ran to time.end or time.max_steps; false: it broke (breakReason) or was interrupted
  std::string breakReason;       // "broke at t = ..., step ..., because ..."
  int interruptedBy = 0;         // the signal that stopped the run after a step (0: none)
  bool stoppedAtMaxSteps = false;  // time.max_steps reached before time.end
  std::int64_t steps = 0;
  double simulatedTime = 0.0;    // [s]
  double wallSeconds = 0.0;      // [s]
  std::int64_t particles = 0;    // fluid + wall + dummy
  std::int64_t fluidParticles = 0;
  double particleStepsPerSecond = 0.0;  // fluid particles x steps / wall time
  std::vector<StageTime> stages;
  std::string referenceName;     // what the error is measured against ("none" if nothing)
  std::vector<std::pair<std::string, double>> errors;  // named error measures against it
  // Run statistics from the per-step diagnostics (energy_drift_final, volume_error_max,
  // scattered_max, mixed_final, ppe_iterations_mean, extra_unknowns_mean, seconds_per_step, ...)
  std::vector<std::pair<std::string, double>> statistics;
  int ranks = 1;                 // MPI ranks the run was decomposed over
  int rank = 0;                  // this process's rank (only rank 0 wrote the output)
  std::string model;             // interface treatment that ran
  std::string outDir;
  // the last checkpoint in outDir (fipsph resume continues from it); NaN / -1: none
  double checkpointTime = std::numeric_limits<double>::quiet_NaN();
  std::int64_t checkpointStep = -1;
  // a resumed run: the checkpoint it continued from (NaN / -1: it started at t = 0)
  double resumedFromTime = std::numeric_limits<double>::quiet_NaN();
  std::int64_t resumedFromStep = -1;
};

// Checks everything a run would check before its first step (particle generation, the
// interface model against the scene's phases, the solver names) without running or writing
// anything. Returns a one-paragraph description (particle counts, n0, model, solver).
// Throws SceneError (core/scene/scene_parser.hpp) or std::invalid_argument with the field.
std::string checkSceneSetup(const Scene& scene);

// Runs the scene. Setup errors throw before anything is written; a run that breaks returns
// completed = false with the reason and keeps its frames.
RunSummary runScene(const Scene& scene, const RunOptions& options);

// Continues the run in folder `dir` from its checkpoint (docs/output.md, "checkpoints and
// resume"), into the same folder; bit-identical to the run that would not have stopped
// (diagnostics rows, frames). `dir` is a run folder, or the staging folder `<dir>.partial-PID`
// a killed run left. `overrides` may set only resumeSettableFields(). Throws StateError
// (core/state_archive.hpp) naming the folder and the reason when it cannot continue: no
// checkpoint, another build or scene, a broken run, a time.end not after the checkpoint.
RunSummary resumeRun(const std::string& dir, const std::vector<std::string>& overrides, const RunOptions& options);

// The summary of a finished run from its folder's manifest.yaml (status, reason, steps, times,
// errors, statistics, stage times), as runScene returned it; for an ablation continued after
// some of its treatments finished. Throws StateError naming the file if it cannot be read.
RunSummary summaryFromRunFolder(const std::string& dir);

// Does the run in folder `dir` (its manifest.yaml) run `scene`, as runScene would resolve it?
bool runFolderHoldsScene(const std::string& dir, const Scene& scene);

// The status a run folder's manifest.yaml records ("completed", "interrupted", ...; empty if
// there is none or it cannot be read).
std::string runFolderStatus(const std::string& dir);

// The staging folders `<dir>.partial-*` next to `dir` that a killed run left and that can be
// continued (no ledger), first few, sorted.
std::vector<std::string> continuableStagingFolders(const std::string& dir);

// After runScene or resumeRun threw while the run was writing: where the user's results are
// ("'runs/drop' is as it was before this run ..."); empty otherwise.
std::string outputAfterFailure();

// The fields `fipsph resume --set` may change: time.end, time.max_steps and the output cadence.
const std::vector<std::string>& resumeSettableFields();

// Human-readable end-of-run summary (steps, wall time per stage, particle-steps per second,
// error against the reference).
std::string formatSummary(const RunSummary& summary);

}  // namespace fipsph

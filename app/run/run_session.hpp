// One run, from its set-up to its published folder, in the stages a reader looks for:
//   RunSession session(scene, options, resume);   // set-up, the staging folder, the first frame
//   while (session.step()) {}                     // a step: diagnostics, guard, frame, checkpoint
//   RunSummary summary = session.finish();        // the last frame and checkpoint, manifest, publish
// (runScene and resumeRun in run.cpp). Internal to app/run.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/diagnostics.hpp"
#include "app/io/manifest.hpp"
#include "app/io/output_directory.hpp"
#include "app/io/output_lock.hpp"
#include "app/references/reference.hpp"
#include "app/run/checkpoint.hpp"
#include "app/run/diagnostics_table.hpp"
#include "app/run/interrupt.hpp"
#include "app/run/progress_line.hpp"
#include "app/run/run.hpp"
#include "app/run/run_folder.hpp"
#include "app/run/run_frames.hpp"
#include "app/run/run_guard.hpp"
#include "app/run/run_setup.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/run_summary.hpp"
#include "app/run/wall_clock.hpp"

namespace fipsph {

// What a run that failed with an exception left (outputAfterFailure): set when such an
// exception leaves a RunSession while the run writes its staging folder, which is then kept (a
// run that failed after hours, on a full disk say, is continued from its last checkpoint as a
// killed one is).
std::string& failureNoteText();

// Keeps the staging folder, and says where it is, when an exception leaves the session
// between the folder's creation and its publish.
class FailureNote {
 public:
  FailureNote(std::optional<io::OutputDirectory>& out, std::filesystem::path dir, bool resumed);
  ~FailureNote();
  void note() const;
  FailureNote(const FailureNote&) = delete;
  FailureNote& operator=(const FailureNote&) = delete;

 private:
  std::optional<io::OutputDirectory>& out_;
  std::filesystem::path dir_;
  bool resumed_;
  int exceptions_;
};

// The signal that asked the run to stop (0: none); several ranks: any rank's, the same on
// every rank (a signal may reach one rank only). Collective.
int signalOnAnyRank(const IsphStepper& stepper);

class RunSession {
 public:
  // Refuses the output folder before anything is built, takes its lock (unless `held`: the
  // caller, resume, took it), builds the run (from a checkpoint when `resume`), opens the
  // staging folder and writes the manifest and the first frame. From here a signal stops the
  // run after a step, until finish() has published.
  RunSession(const Scene& scene, const RunOptions& options, const ResumePoint* resume,
             const io::OutputLock* held = nullptr);
  // One step and what follows it: the diagnostics row, the guard, the last good state, the
  // frame and the checkpoint when due. False when the run is over: time.end or time.max_steps
  // reached before the step, the guard stopped it, or a signal came.
  bool step();
  // The end: the checkpoint and frame of a stopped run, the failing state of a broken one, the
  // summary, the manifest, the publish.
  RunSummary finish();

 private:
  void writeCheckpointNow();
  // Only states whose next step time.end did not shorten are checkpointed: a run continued to
  // a later end starts from one of those and takes the steps the longer run took.
  void checkpointIfDue(bool force);

  const Scene& scene_;
  const RunOptions& options_;
  const ResumePoint* resume_;
  Clock::time_point wallStart_;
  std::chrono::system_clock::time_point startTime_;  // the manifest's start_time
  std::string outDir_;
  std::optional<io::OutputLock> lock_;
  int ranks_ = 1;
  Setup setup_;
  IsphStepper* stepper_ = nullptr;
  bool writer_ = true;  // several ranks: the first writes every file, the others compute with it
  std::unique_ptr<Reference> reference_;
  std::optional<Diagnostics> diagnostics_;
  std::optional<RunGuard> guard_;
  RunStatistics statistics_;
  std::optional<FrameSchedule> schedule_;
  double checkpointNext_ = 1.0;  // index of the next checkpoint time, checkpointNext_ * checkpoint_every
  std::optional<InterruptsDeferred> deferred_;
  std::optional<io::OutputDirectory> outFolder_;
  std::optional<FailureNote> failureNote_;
  const io::OutputDirectory* out_ = nullptr;
  io::RunManifest manifest_;
  std::optional<FrameWriter> frames_;
  std::optional<DiagnosticsTable> table_;
  std::optional<ProgressLine> progress_;
  std::optional<CheckpointHeader> checkpoint_;
  Clock::time_point lastCheckpointWall_;
  std::string breakReason_;
  bool lastSolveConverged_ = true;
  LastGoodState lastGood_;
  bool frameWritten_ = true;  // the initial frame (resumed: the checkpointed state, already written or not needed)
  // Only a state that an unshortened step produced can be continued to a later time.end:
  // checkpoints are taken after such steps only (the first state whose successor time.end
  // shortens is the last one, and a completed run's checkpoint).
  bool lastStepShortened_ = false;
};

}  // namespace fipsph

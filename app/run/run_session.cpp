#include "app/run/run_session.hpp"

#include <cmath>
#include <exception>

#include <fmt/format.h>

#include "app/io/shell_quote.hpp"
#include "core/parallel/distributed_domain.hpp"
#include "core/scene/scene_parser.hpp"

namespace fipsph {

int signalOnAnyRank(const IsphStepper& stepper) {
  const int mine = interruptSignal();
  return stepper.distributed() ? static_cast<int>(stepper.domain()->max(static_cast<double>(mine))) : mine;
}

std::string& failureNoteText() {
  static std::string text;
  return text;
}

FailureNote::FailureNote(std::optional<io::OutputDirectory>& out, std::filesystem::path dir, bool resumed)
    : out_(out), dir_(std::move(dir)), resumed_(resumed), exceptions_(std::uncaught_exceptions()) {
  failureNoteText().clear();
}

FailureNote::~FailureNote() {
  if (std::uncaught_exceptions() == exceptions_ || !out_ || !out_->isOpen()) return;
  out_->keepStaging();
  try {
    note();
  } catch (...) {
    // out of memory while unwinding (a bad_alloc of the run): the staging folder is kept, unnamed
  }
}

void FailureNote::note() const {
  const std::filesystem::path staging = out_->stagingPath();
  std::error_code ec;
  const bool checkpoint = std::filesystem::exists(staging / kCheckpointFile, ec);
  failureNoteText() = fmt::format(
      "{} is as it was before this {}; what this one wrote is kept in {}{}", io::shellQuote(dir_.string()),
      resumed_ ? "resume" : "run", io::shellQuote(staging.string()),
      checkpoint ? fmt::format(": once the cause is fixed, continue it with: fipsph resume {}",
                               io::shellQuote(staging.string()))
                 : " (it has no checkpoint yet: look at its frames and diagnostics, then delete it)");
}

RunSession::RunSession(const Scene& scene, const RunOptions& options, const ResumePoint* resume,
                       const io::OutputLock* held)
    : scene_(scene), options_(options), resume_(resume) {
  failureNoteText().clear();  // (a note of an earlier run of this process, an ablation's, is not this run's)
  wallStart_ = Clock::now();
  startTime_ = std::chrono::system_clock::now();
  outDir_ = options.outDir.empty() ? "runs/" + scene.name : options.outDir;
  // refuse a folder before building anything; one writer at a time (the writing rank holds it)
  const std::filesystem::path target = io::checkOutputTarget(outDir_, options.force);
  if (held == nullptr && DistributedDomain::launchedRank() == 0) lock_.emplace(target, options.waitForOutput);
  // started by mpirun with several ranks: the step is decomposed over them (docs/parallel.md)
  ranks_ = DistributedDomain::launchedRanks();
  setup_ = buildSetup(scene, ranks_ > 1);
  IsphStepper& stepper = *setup_.stepper;
  stepper_ = &stepper;
  writer_ = !stepper.distributed() || stepper.domain()->rank() == 0;
  stepper.refreshGeometry();
  // the reference and the diagnostics take their constants from the initial state, also in a
  // resumed run (which then restores what they accumulated)
  reference_ = makeReference(scene, stepper);
  diagnostics_.emplace(stepper);
  guard_.emplace(scene);
  statistics_.availableEnergy = setup_.energy.available();
  schedule_.emplace(scene);
  if (resume) {
    stepper.restoreState(resume->archive);
    reference_->restoreState(resume->archive, "reference.");
    statistics_.restore(resume->archive);
    schedule_->resumeAt(resume->archive.real("run.frame_schedule_next"));
    checkpointNext_ = resume->archive.real("run.checkpoint_next");
  }

  // Nothing has been written before this point: a scene that fails to set up leaves any
  // earlier output untouched.
  // from here a signal stops the run after a step (app/run/interrupt.hpp), until it has published
  deferred_.emplace();
  if (writer_) outFolder_.emplace(outDir_, options.force);
  // an exception from here to the publish keeps the staging folder and says where it is
  failureNote_.emplace(outFolder_, outFolder_ ? outFolder_->finalPath() : std::filesystem::path(outDir_),
                       resume != nullptr);
  out_ = outFolder_ ? &*outFolder_ : nullptr;
  manifest_.startTime = startTime_;
  manifest_.sceneYaml = toYaml(scene);
  manifest_.libraryVersions = solverLibraryVersions();
  manifest_.commandLine = options.commandLine;
  manifest_.mpiRanks = ranks_ > 1 ? ranks_ : 1;
#ifdef FIPSPH_BUILD_TYPE
  manifest_.buildType = FIPSPH_BUILD_TYPE;
#endif
  if (out_) io::writeManifest(out_->path("manifest.yaml"), manifest_);
  frames_.emplace(out_, scene.name, scene.output.vtu);
  if (resume) {
    std::vector<double> times;
    resume->archive.get("run.frame_times", times);
    frames_->resumeAt(times);
    // a folder whose rows or frames do not match its checkpoint is refused: nothing of this
    // resume is kept (the staging folder holds only copies)
    if (out_) {
      try {
        carryOverOutput(*resume, *out_, *frames_, scene.name, resume->archive.integer("run.rows"));
      } catch (...) {
        outFolder_->discard();
        throw;
      }
    }
  }
  table_.emplace(out_, scene, *reference_, resume != nullptr);
  if (!resume) {
    auto t = stepper.timer().scope(Stage::Output);
    frames_->write(stepper);
  }
  progress_.emplace(scene, stepper);

  // A checkpoint of the state after the last step (docs/output.md, checkpoints).
  if (resume) checkpoint_ = resume->header;
  lastCheckpointWall_ = Clock::now();
  lastGood_.keep(stepper);
  lastStepShortened_ = stepper.nextDtShapedByEnd();
}

void RunSession::writeCheckpointNow() {
  IsphStepper& stepper = *stepper_;
  auto t = stepper.timer().scope(Stage::Output);
  table_->flush();  // the rows up to this state are on disk before the checkpoint names them
  StateArchive a;
  a.putText("run.scene", toYaml(scene_));
  stepper.saveState(a);
  reference_->saveState(a, "reference.");
  statistics_.save(a);
  a.put("run.frame_times", std::span<const double>(frames_->times()));
  a.put("run.frame_bytes", std::span<const double>(frames_->sizes()));  // checked when resumed
  a.put("run.frame_schedule_next", schedule_->next());
  a.put("run.checkpoint_next", checkpointNext_);
  a.put("run.rows", static_cast<std::int64_t>(table_->rows()));
  const CheckpointHeader h{checkpointProgram(), stepper.time(), stepper.steps()};
  if (out_) writeCheckpoint(out_->path(kCheckpointFile), h, a);  // several ranks: the state gathered on rank 0
  checkpoint_ = h;
  lastCheckpointWall_ = Clock::now();
}

void RunSession::checkpointIfDue(bool force) {
  IsphStepper& stepper = *stepper_;
  if (lastStepShortened_ || (checkpoint_ && checkpoint_->step == stepper.steps())) return;
  const double every = scene_.output.checkpointEvery, wallEvery = scene_.output.checkpointWallSeconds;
  bool due = force;
  if (every > 0.0 && stepper.time() >= checkpointNext_ * every - schedule_->tolerance()) {
    checkpointNext_ = std::floor((stepper.time() + schedule_->tolerance()) / every) + 1.0;
    due = true;
  }
  // (wall time is each rank's own: several ranks decide together, the checkpoint is collective)
  bool wallDue = wallEvery > 0.0 && seconds(lastCheckpointWall_, Clock::now()) >= wallEvery;
  if (stepper.distributed()) wallDue = stepper.domain()->any(wallDue);
  due = due || wallDue;
  due = due || stepper.nextDtShapedByEnd();  // the last state a later time.end continues from
  if (due) writeCheckpointNow();
}

bool RunSession::step() {
  IsphStepper& stepper = *stepper_;
  if (!(stepper.time() < scene_.time.end - schedule_->tolerance() && stepper.steps() < scene_.time.maxSteps))
    return false;
  lastStepShortened_ = stepper.nextDtShapedByEnd();
  const StepReport rep = stepper.step();
  StepDiagnostics diag;
  {
    auto t = stepper.timer().scope(Stage::Diagnostics);
    diag = diagnostics_->compute(stepper);
    table_->writeRow(stepper, *reference_, rep, diag);
  }
  statistics_.add(diag, rep, stepper.modelReport(), diagnostics_->initialEnergy());
  lastSolveConverged_ = rep.solve.converged;
  breakReason_ = guard_->check(stepper, rep, diag);
  if (!breakReason_.empty()) return false;
  {
    auto t = stepper.timer().scope(Stage::Diagnostics);
    lastGood_.keep(stepper);
  }
  frameWritten_ = schedule_->due(stepper.time());
  if (frameWritten_) {
    auto t = stepper.timer().scope(Stage::Output);
    frames_->write(stepper);
  }
  checkpointIfDue(false);
  if (writer_ && options_.progress && scene_.output.progressSeconds > 0.0) progress_->maybePrint(stepper, rep);
  // SIGINT/TERM/HUP: stop after this step (app/run/interrupt.hpp); on every rank when one got it
  return signalOnAnyRank(stepper) == 0;
}

RunSummary RunSession::finish() {
  IsphStepper& stepper = *stepper_;
  const Scene& scene = scene_;
  const int interrupted = breakReason_.empty() ? signalOnAnyRank(stepper) : 0;
  const bool stopped = breakReason_.empty() && !interrupted && stepper.time() < scene.time.end - schedule_->tolerance();
  if (interrupted || stopped) checkpointIfDue(true);  // before the extra frame below, which a continued run drops
  if ((interrupted || stopped) && !frameWritten_) {
    // the state the run stopped at is its last frame
    auto t = stepper.timer().scope(Stage::Output);
    frames_->write(stepper);
  }
  if (!breakReason_.empty()) {
    // keep the failing state as the last frame: it shows where and how the run broke
    auto t = stepper.timer().scope(Stage::Output);
    frames_->write(stepper);
    lastGood_.write(out_, stepper);
    writeFailingState(out_, stepper, !lastSolveConverged_);
  }
  table_->close();

  RunSummary summary = summarise(stepper, *reference_, statistics_, breakReason_, wallStart_);
  summary.outDir = out_ ? out_->finalPath().string() : outDir_;
  summary.referenceName = scene.reference.type;
  summary.interruptedBy = interrupted;
  summary.stoppedAtMaxSteps = stopped;
  if (checkpoint_) {
    summary.checkpointTime = checkpoint_->time;
    summary.checkpointStep = checkpoint_->step;
  }
  if (resume_) {
    summary.resumedFromTime = resume_->header.time;
    summary.resumedFromStep = resume_->header.step;
  }
  if (interrupted) {
    summary.completed = false;
    manifest_.finish(io::RunStatus::Interrupted,
                     fmt::format("interrupted by {} at t = {} s (step {}) of time.end = {} s", signalName(interrupted),
                                stepper.time(), stepper.steps(), scene.time.end));
  } else if (stopped) {
    manifest_.finish(io::RunStatus::Stopped,
                    fmt::format("stopped at time.max_steps = {}, t = {} s of time.end = {} s", scene.time.maxSteps,
                                stepper.time(), scene.time.end));
  } else {
    manifest_.finish(summary.completed ? io::RunStatus::Completed : io::RunStatus::Broke, breakReason_);
  }
  // one wall time: the manifest's end_time - start_time (the whole run, set-up included)
  summary.wallSeconds = std::chrono::duration<double>(*manifest_.endTime - manifest_.startTime).count();
  addToManifest(manifest_, summary);
  if (!out_) return summary;
  io::writeManifest(out_->path("manifest.yaml"), manifest_);
  outFolder_->publish();  // (its errors say where the outputs are)
  if (resume_ && resume_->source != out_->finalPath()) {
    // the staging folder a killed run left: its output is now in the run folder
    std::error_code ec;
    std::filesystem::remove_all(resume_->source, ec);
  }
  return summary;
}

}  // namespace fipsph

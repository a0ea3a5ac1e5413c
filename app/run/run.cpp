// runScene: the scene -> particles + effects + InterfaceModel + PressureSolver -> the ISPH
// loop -> diagnostics and output. Part of the program (fipsph_app); the run is put together by
// strategies/run_parts.hpp, the same way as for growth, the benchmark and the tests.
#include "app/run/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <fmt/format.h>
#include <stdexcept>
#include <variant>

#include "app/diagnostics.hpp"
#include "app/diagnostics_columns.hpp"
#include "app/io/csv_writer.hpp"
#include "app/io/manifest.hpp"
#include "app/io/output_directory.hpp"
#include "app/io/pvd_series.hpp"
#include "app/io/vtu_writer.hpp"
#include "app/pressure_probe.hpp"
#include "app/references/reference.hpp"
#include "app/run/run_guard.hpp"
#include "core/isph_stepper.hpp"
#include "core/particle_generation.hpp"
#include "core/scene/scene_parser.hpp"
#include "app/run/interrupt.hpp"
#include "strategies/registry.hpp"
#include "strategies/run_parts.hpp"

namespace fipsph {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string formatDuration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 60.0) return fmt::format("{:.0f} s", s);
  if (s < 3600.0) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60.0), std::fmod(s, 60.0));
  return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600.0), std::fmod(s / 60.0, 60.0));
}

// The particle arrays every written state carries: positions, velocity, pressure, density,
// phase, kind and the global id.
void addParticleFields(io::VtuWriter& vtu, const Particles& P) {
  vtu.setPoints(P.x, P.y);
  vtu.addVector("velocity", P.u, P.v);
  vtu.addScalar("pressure", std::span<const double>(P.p));
  vtu.addScalar("density", std::span<const double>(P.rho));
  vtu.addScalar("phase", std::span<const std::uint8_t>(P.phase));
  vtu.addScalar("kind", P.kind);
  vtu.addScalar("gid", std::span<const std::int64_t>(P.gid));
}

// Writes one VTU frame of the stepper's state and records it in the series.
class FrameWriter {
 public:
  FrameWriter(const io::OutputDirectory& out, const std::string& name)
      : out_(out), name_(name), pvd_(out.path(name + ".pvd")) {}

  void write(const IsphStepper& s) {
    const Particles& P = s.particles();
    nOverN0_.resize(static_cast<std::size_t>(P.size()));
    const auto& n = s.numberDensity();
    for (Index i = 0; i < P.size(); ++i)
      nOverN0_[i] = n.size() == nOverN0_.size() ? n[i] / s.lattice().n0 : 0.0;
    addParticleFields(vtu_, P);
    vtu_.addScalar("n_over_n0", std::span<const double>(nOverN0_));
    if (s.freeSurface().size() == nOverN0_.size())
      vtu_.addScalar("free_surface", std::span<const std::uint8_t>(s.freeSurface()));
    if (s.roles().size() == nOverN0_.size()) vtu_.addScalar("ppe_role", s.roles());
    vtu_.setTime(s.time());
    const auto file = out_.path(fmt::format("frames/{}_{:06d}.vtu", name_, frame_++));
    vtu_.write(file);
    pvd_.add(s.time(), file);
  }
  [[nodiscard]] int frames() const { return frame_; }

 private:
  const io::OutputDirectory& out_;
  std::string name_;
  io::PvdSeries pvd_;
  io::VtuWriter vtu_;
  std::vector<double> nOverN0_;
  int frame_ = 0;
};

// A PressureSystem as a Matrix Market coordinate file, and its right-hand side, initial guess
// and row coordinates as text columns (for solver studies on the exact failing system).
void writeMatrixMarket(const std::string& matrixFile, const std::string& rhsFile, const PressureSystem& A) {
  std::FILE* f = std::fopen(matrixFile.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "%%%%MatrixMarket matrix coordinate real general\n%% fipsph PPE, %d rows (%d extra)\n%d %d %lld\n",
               A.numRows, A.numExtraRows, A.numRows, A.numRows, static_cast<long long>(A.nonZeros()));
  for (std::int32_t r = 0; r < A.numRows; ++r)
    for (std::int64_t q = A.rowPtr[r]; q < A.rowPtr[r + 1]; ++q)
      std::fprintf(f, "%d %d %.17g\n", r + 1, A.col[q] + 1, A.val[q]);
  std::fclose(f);
  f = std::fopen(rhsFile.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "# rhs guess x y\n");
  for (std::int32_t r = 0; r < A.numRows; ++r)
    std::fprintf(f, "%.17g %.17g %.17g %.17g\n", A.rhs[r], A.guess[r], A.coordX[r], A.coordY[r]);
  std::fclose(f);
}

// One state as a VTU file outside the series (the last good and the failing state of a run
// that broke): the fields a post-mortem needs.
void writeState(const std::string& file, const Particles& P, double time) {
  io::VtuWriter vtu;
  addParticleFields(vtu, P);
  vtu.setTime(time);
  vtu.write(file);
}

// The state of a run that broke, with what a post-mortem needs: the acceleration of every
// particle in the failing step by cause, and the PPE of that step (Matrix Market) when the
// solve is what failed.
void writeFailingState(const io::OutputDirectory& out, const IsphStepper& s, bool ppeFailed) {
  io::VtuWriter vtu;
  addParticleFields(vtu, s.particles());
  const auto parts = s.accelerationSplit();
  for (const auto& a : parts) vtu.addVector(a.name, a.ax, a.ay);
  vtu.setTime(s.time());
  vtu.write(out.path("failing.vtu"));
  if (ppeFailed) writeMatrixMarket(out.path("failing_ppe.mtx"), out.path("failing_ppe_rhs.txt"), s.lastSystem());
}

// Everything a run builds before its first step; checkSceneSetup builds the same and stops.
struct Setup {
  std::unique_ptr<IsphStepper> stepper;
  std::string description;
};

Setup buildSetup(const Scene& scene) {
  Setup s;
  RunParts parts = buildRunParts(scene);
  const std::string modelName(parts.model->name());
  const std::string solverName = parts.solver->describe();
  s.stepper = std::make_unique<IsphStepper>(scene, std::move(parts));
  const Particles& P = s.stepper->particles();
  std::int64_t fluid = 0, wall = 0, dummy = 0;
  for (Index i = 0; i < P.size(); ++i) {
    fluid += P.kind[i] == Kind::Fluid;
    wall += P.kind[i] == Kind::Wall;
    dummy += P.kind[i] == Kind::Dummy;
  }
  std::string effects;
  for (const auto& e : s.stepper->effects()) effects += fmt::format("{}{}", effects.empty() ? "" : ", ", e->name());
  const LatticeConstants& L = s.stepper->lattice();
  s.description = fmt::format(
      "scene '{}': {} particles ({} fluid, {} wall, {} dummy), d = {} m, h = {} m\n"
      "lattice: n0 = {:.6f}, c_S = {:.6f}, c_K = {:.6f}\n"
      "effects: {}\ninterface model: {}\nsolver: {}\nreference: {}",
      scene.name, P.size(), fluid, wall, dummy, scene.d, s.stepper->kernel().h(), L.n0, L.cS, L.cK,
      effects.empty() ? "none" : effects, modelName, solverName, scene.reference.type);
  return s;
}

// Running statistics of a run, for the summary, the manifest and the ablation table.
struct RunStatistics {
  double volumeErrorMax = 0.0, energyDrift = 0.0, ppeIterations = 0.0, extraUnknowns = 0.0;
  double energyGrowthMax = 0.0, volumeErrorMeanMax = 0.0;
  std::int64_t scatteredMax = 0, mixedMax = 0, mixedFinal = 0;

  void add(const StepDiagnostics& diag, const StepReport& rep, const ModelReport& model) {
    volumeErrorMax = std::max(volumeErrorMax, diag.volumeErrorMax);
    energyDrift = diag.energyDrift;
    energyGrowthMax = std::max(energyGrowthMax, diag.energyDrift);
    volumeErrorMeanMax = std::max(volumeErrorMeanMax, diag.volumeErrorMean);
    ppeIterations += rep.solve.iterations;
    extraUnknowns += static_cast<double>(model.extraUnknowns);
    scatteredMax = std::max(scatteredMax, diag.scattered);
    mixedMax = std::max(mixedMax, diag.mixed);
    mixedFinal = diag.mixed;
  }
  [[nodiscard]] std::vector<std::pair<std::string, double>> list(const RunSummary& s, double loopSeconds) const {
    const double steps = std::max<double>(1.0, static_cast<double>(s.steps));
    return {{"diagnostics_energy_drift_final", energyDrift},
            {"energy_growth_max", energyGrowthMax},
            {"volume_error_max", volumeErrorMax},
            {"volume_error_mean_max", volumeErrorMeanMax},
            {"scattered_max", static_cast<double>(scatteredMax)},
            {"mixed_final", static_cast<double>(mixedFinal)},
            {"mixed_max", static_cast<double>(mixedMax)},
            {"ppe_iterations_mean", ppeIterations / steps},
            {"extra_unknowns_mean", extraUnknowns / steps},
            {"seconds_per_step", loopSeconds / steps},
            {"broke_at", s.completed ? std::numeric_limits<double>::quiet_NaN() : s.simulatedTime}};
  }
};

// max |<rho_i> / (rho_i n_i) - 1| over fluid particles (FIP eqs. 3 and 5): zero with FIP, not
// without; computed only when there are several fluids (rhoAvg: scratch, reused)
double densityMismatch(const Scene& scene, const IsphStepper& stepper, std::vector<double>& rhoAvg) {
  double mismatch = 0.0;
  if (scene.fluids.size() < 2) return mismatch;
  const Particles& P = stepper.particles();
  rhoAvg.resize(static_cast<std::size_t>(P.size()));
  stepper.model().smoothedDensity(stepper.context(), rhoAvg);
  for (Index i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::Fluid)
      mismatch = std::max(mismatch, std::abs(rhoAvg[i] / (P.rho[i] * stepper.numberDensity()[i]) - 1.0));
  return mismatch;
}

// One line on stderr every output.progress_seconds of wall time: where the run is, how fast
// it goes, and when it will end.
class ProgressLine {
 public:
  explicit ProgressLine(const Scene& scene) : scene_(scene), last_(Clock::now()) {}
  void maybePrint(const IsphStepper& stepper, const StepReport& rep) {
    const auto now = Clock::now();
    const double since = seconds(last_, now);
    if (since < scene_.output.progressSeconds) return;
    const double rate = (stepper.time() - lastTime_) / since;  // simulated s per wall s
    const double stepsPerSecond = static_cast<double>(stepper.steps() - lastStep_) / since;
    std::fprintf(stderr, "%s\n",
                 fmt::format("t = {:.4f} / {:.4f} s  step {}  dt = {:.3e} s  {:.1f} steps/s  "
                             "PPE {} it  ETA {}",
                             stepper.time(), scene_.time.end, stepper.steps(), rep.dt,
                             stepsPerSecond, rep.solve.iterations,
                             formatDuration((scene_.time.end - stepper.time()) / rate))
                     .c_str());
    last_ = now;
    lastTime_ = stepper.time();
    lastStep_ = stepper.steps();
  }

 private:
  const Scene& scene_;
  Clock::time_point last_;
  double lastTime_ = 0.0;
  std::int64_t lastStep_ = 0;
};

// The run's summary as the manifest's `summary` block.
void addToManifest(io::RunManifest& manifest, const RunSummary& summary) {
  manifest.summary.push_back({"steps", summary.steps});
  manifest.summary.push_back({"simulated_time", summary.simulatedTime});
  manifest.summary.push_back({"wall_seconds", summary.wallSeconds});
  manifest.summary.push_back({"particle_steps_per_second", summary.particleStepsPerSecond});
  for (const auto& st : summary.stages) {
    std::string key = st.stage;
    for (char& c : key)
      if (c == ' ') c = '_';
    manifest.summary.push_back({"stage_seconds." + key, st.seconds});
  }
  manifest.summary.push_back({"reference", summary.referenceName});
  for (const auto& [k, v] : summary.errors) manifest.summary.push_back({"error." + k, v});
  for (const auto& [k, v] : summary.statistics) manifest.summary.push_back({"statistics." + k, v});
}

// diagnostics.csv: the columns of app/diagnostics_columns.hpp, the per-fluid ones (several
// fluids only), the probe's and the reference's; one row per step.
class DiagnosticsTable {
 public:
  DiagnosticsTable(const io::OutputDirectory& out, const Scene& scene, const Reference& reference)
      : scene_(scene),
        phaseColumns_(scene.fluids.size() > 1
                          ? static_cast<int>(std::min<std::size_t>(scene.fluids.size(), StepDiagnostics::kPhaseSlots))
                          : 0),
        csv_(out.path("diagnostics.csv"), columns(scene, reference, phaseColumns_)) {
    if (scene.reference.hasProbe) probe_.emplace(scene.reference.probe.x, scene.reference.probe.y);
  }

  void writeRow(const IsphStepper& stepper, Reference& reference, const StepReport& rep, const StepDiagnostics& diag) {
    refValues_.clear();
    reference.sample(stepper, refValues_);
    const ModelReport model = stepper.model().report();
    const StepRecord record{rep, diag, model, densityMismatch(scene_, stepper, rhoAvg_), scene_.d};
    const auto write = [&](const ColumnValue& v) { std::visit([&](auto x) { csv_.add(x); }, v); };
    for (const DiagnosticsColumn& c : diagnosticsColumns()) write(c.value(record));
    for (const PerFluidColumn& c : perFluidColumns())
      for (int f = 0; f < phaseColumns_; ++f) write(c.value(record, f));
    if (probe_) csv_.add(probe_->sample(stepper));
    for (double v : refValues_) csv_.add(v);
    csv_.endRow();
  }
  void close() { csv_.close(); }

 private:
  static std::vector<std::string> columns(const Scene& scene, const Reference& reference, int phaseColumns) {
    std::vector<std::string> names;
    for (const DiagnosticsColumn& c : diagnosticsColumns()) names.emplace_back(c.name);
    for (const PerFluidColumn& c : perFluidColumns())
      for (int f = 0; f < phaseColumns; ++f) names.push_back(std::string(c.prefix) + scene.fluids[f].name);
    if (scene.reference.hasProbe) names.push_back("probe_pressure");
    for (const auto& c : reference.columns()) names.push_back(c);
    return names;
  }

  const Scene& scene_;
  int phaseColumns_;
  io::CsvWriter csv_;
  std::optional<PressureProbe> probe_;
  std::vector<double> refValues_, rhoAvg_;  // scratch, reused every row
};

// When frames are written: at the first step at or after each k * output.every of simulated
// time (0: the first and last only), and always at the end. Integer-indexed, so a tiny `every`
// costs one comparison per step, never a loop, and a step writes at most one frame.
class FrameSchedule {
 public:
  explicit FrameSchedule(const Scene& scene)
      : every_(scene.output.every > 0.0 ? scene.output.every : scene.time.end),
        end_(scene.time.end),
        eps_(1e-12 * std::max(1.0, scene.time.end)) {}
  [[nodiscard]] double tolerance() const { return eps_; }
  // Is a frame due at time t? If so, the schedule moves to the first frame time after t.
  bool due(double t) {
    if (!(t >= next_ * every_ - eps_ || t >= end_ - eps_)) return false;
    next_ = std::floor((t + eps_) / every_) + 1.0;
    return true;
  }

 private:
  double every_, end_, eps_;  // [s]
  double next_ = 1.0;         // index of the next frame time, next_ * every_
};

// The state after the last step that passed the guard, written if the next one breaks (copy
// assignment reuses the buffers: no allocation after the first step).
struct LastGoodState {
  Particles particles;
  double time = 0.0;
  void keep(const IsphStepper& s) {
    particles = s.particles();
    time = s.time();
  }
};

// The summary of a finished (or broken) run: counts, times per stage, errors, statistics.
RunSummary summarise(const IsphStepper& stepper, const Reference& reference, const RunStatistics& statistics,
                     const std::string& breakReason, Clock::time_point wallStart) {
  RunSummary summary;
  const Particles& P = stepper.particles();
  summary.particles = P.size();
  for (Index i = 0; i < P.size(); ++i) summary.fluidParticles += P.kind[i] == Kind::Fluid;
  summary.completed = breakReason.empty();
  summary.breakReason = breakReason;
  summary.steps = stepper.steps();
  summary.simulatedTime = stepper.time();
  summary.wallSeconds = seconds(wallStart, Clock::now());
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    summary.stages.push_back({std::string(kStageNames[s]), stepper.timer().seconds(static_cast<Stage>(s))});
  const double loopSeconds = stepper.timer().total();
  summary.particleStepsPerSecond =
      loopSeconds > 0.0 ? static_cast<double>(summary.fluidParticles) * static_cast<double>(summary.steps) / loopSeconds : 0.0;
  summary.errors = reference.errors();
  summary.model = std::string(stepper.model().name());
  summary.statistics = statistics.list(summary, loopSeconds);
  return summary;
}

}  // namespace

std::string checkSceneSetup(const Scene& input) {
  const Scene scene = withTreatmentDefaults(input);
  Setup s = buildSetup(scene);
  // the reference is checked against the initial state as a run would
  s.stepper->refreshGeometry();
  (void)makeReference(scene, *s.stepper);
  return s.description;
}

RunSummary runScene(const Scene& input, const RunOptions& options) {
  const auto wallStart = Clock::now();
  const auto startTime = std::chrono::system_clock::now();  // the manifest's start_time
  const std::string outDir = options.outDir.empty() ? "runs/" + input.name : options.outDir;
  (void)io::checkOutputTarget(outDir, options.force);  // refuse a folder before building anything
  const Scene scene = withTreatmentDefaults(input);
  Setup setup = buildSetup(scene);
  IsphStepper& stepper = *setup.stepper;
  stepper.refreshGeometry();
  auto reference = makeReference(scene, stepper);
  Diagnostics diagnostics(stepper);
  RunGuard guard(scene);

  // Nothing has been written before this point: a scene that fails to set up leaves any
  // earlier output untouched.
  io::OutputDirectory out(outDir, options.force);
  io::RunManifest manifest;
  manifest.startTime = startTime;
  manifest.sceneYaml = toYaml(scene);
  manifest.libraryVersions = solverLibraryVersions();
  manifest.commandLine = options.commandLine;
#ifdef FIPSPH_BUILD_TYPE
  manifest.buildType = FIPSPH_BUILD_TYPE;
#endif
  io::writeManifest(out.path("manifest.yaml"), manifest);
  DiagnosticsTable table(out, scene, *reference);
  FrameWriter frames(out, scene.name);
  {
    auto t = stepper.timer().scope(Stage::Output);
    frames.write(stepper);
  }
  FrameSchedule schedule(scene);
  ProgressLine progress(scene);

  std::string breakReason;
  bool lastSolveConverged = true;
  LastGoodState lastGood;
  lastGood.keep(stepper);
  RunStatistics statistics;
  bool frameWritten = true;  // the initial frame
  while (stepper.time() < scene.time.end - schedule.tolerance() && stepper.steps() < scene.time.maxSteps) {
    const StepReport rep = stepper.step();
    StepDiagnostics diag;
    {
      auto t = stepper.timer().scope(Stage::Diagnostics);
      diag = diagnostics.compute(stepper);
      table.writeRow(stepper, *reference, rep, diag);
    }
    statistics.add(diag, rep, stepper.model().report());
    lastSolveConverged = rep.solve.converged;
    breakReason = guard.check(stepper, rep, diag);
    if (!breakReason.empty()) break;
    {
      auto t = stepper.timer().scope(Stage::Diagnostics);
      lastGood.keep(stepper);
    }
    frameWritten = schedule.due(stepper.time());
    if (frameWritten) {
      auto t = stepper.timer().scope(Stage::Output);
      frames.write(stepper);
    }
    if (options.progress && scene.output.progressSeconds > 0.0) progress.maybePrint(stepper, rep);
    if (interruptSignal() != 0) break;  // SIGINT/TERM/HUP: stop after this step (app/run/interrupt.hpp)
  }
  const int interrupted = breakReason.empty() ? interruptSignal() : 0;
  const bool stopped = breakReason.empty() && !interrupted && stepper.time() < scene.time.end - schedule.tolerance();
  if ((interrupted || stopped) && !frameWritten) {
    // the state the run stopped at is its last frame
    auto t = stepper.timer().scope(Stage::Output);
    frames.write(stepper);
  }
  if (!breakReason.empty()) {
    // keep the failing state as the last frame: it shows where and how the run broke
    auto t = stepper.timer().scope(Stage::Output);
    frames.write(stepper);
    writeState(out.path("last_good.vtu"), lastGood.particles, lastGood.time);
    writeFailingState(out, stepper, !lastSolveConverged);
  }
  table.close();

  RunSummary summary = summarise(stepper, *reference, statistics, breakReason, wallStart);
  summary.outDir = out.finalPath().string();
  summary.referenceName = scene.reference.type;
  summary.interruptedBy = interrupted;
  summary.stoppedAtMaxSteps = stopped;
  if (interrupted) {
    summary.completed = false;
    manifest.finish(io::RunStatus::Interrupted,
                    fmt::format("interrupted by {} at t = {} s (step {}) of time.end = {} s", signalName(interrupted),
                                stepper.time(), stepper.steps(), scene.time.end));
  } else if (stopped) {
    manifest.finish(io::RunStatus::Stopped,
                    fmt::format("stopped at time.max_steps = {}, t = {} s of time.end = {} s", scene.time.maxSteps,
                                stepper.time(), scene.time.end));
  } else {
    manifest.finish(summary.completed ? io::RunStatus::Completed : io::RunStatus::Broke, breakReason);
  }
  // one wall time: the manifest's end_time - start_time (the whole run, set-up included)
  summary.wallSeconds = std::chrono::duration<double>(*manifest.endTime - manifest.startTime).count();
  addToManifest(manifest, summary);
  io::writeManifest(out.path("manifest.yaml"), manifest);
  out.publish();
  return summary;
}

std::string formatSummary(const RunSummary& s) {
  std::string text;
  text += fmt::format("{}: {} steps, simulated {:.4f} s in {:.2f} s wall\n",
                      s.interruptedBy   ? fmt::format("INTERRUPTED by {}", signalName(s.interruptedBy))
                      : s.stoppedAtMaxSteps ? std::string("stopped at time.max_steps")
                      : s.completed         ? std::string("completed")
                                            : std::string("BROKE"),
                      s.steps, s.simulatedTime, s.wallSeconds);
  if (!s.breakReason.empty()) text += fmt::format("  {}\n", s.breakReason);
  text += fmt::format("  {} particles ({} fluid), {:.3g} particle-steps/s (fluid particles x steps / loop time)\n",
                      s.particles, s.fluidParticles, s.particleStepsPerSecond);
  double total = 0.0;
  for (const auto& st : s.stages) total += st.seconds;
  text += "  wall time per stage:\n";
  for (const auto& st : s.stages) {
    if (st.seconds <= 0.0) continue;
    const double perParticleStep =
        s.fluidParticles > 0 && s.steps > 0
            ? 1e6 * st.seconds / (static_cast<double>(s.fluidParticles) * static_cast<double>(s.steps))
            : 0.0;
    text += fmt::format("    {:<18} {:9.3f} s  {:5.1f} %  {:8.3f} us/particle-step\n", st.stage,
                        st.seconds, total > 0 ? 100.0 * st.seconds / total : 0.0, perParticleStep);
  }
  text += "  run statistics:\n";
  for (const auto& [k, v] : s.statistics) text += fmt::format("    {:<28} {:.6g}\n", k, v);
  text += fmt::format("  reference: {}\n", s.referenceName);
  for (const auto& [k, v] : s.errors) text += fmt::format("    {:<28} {:.6g}\n", k, v);
  text += fmt::format("  output: {}\n", s.outDir);
  return text;
}

}  // namespace fipsph

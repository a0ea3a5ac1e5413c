// runScene: the scene -> particles + effects + InterfaceModel + PressureSolver -> the ISPH
// loop -> diagnostics and output. Part of the program (fipsph_app); the run is put together by
// strategies/run_parts.hpp, the same way as for growth, the benchmark and the tests.
#include "app/run/run.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <yaml-cpp/yaml.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <limits>
#include <optional>
#include <fmt/format.h>
#include <stdexcept>
#include <variant>

#include "app/available_energy.hpp"
#include "app/diagnostics.hpp"
#include "app/diagnostics_columns.hpp"
#include "app/io/csv_writer.hpp"
#include "app/io/manifest.hpp"
#include "app/io/output_directory.hpp"
#include "app/io/output_lock.hpp"
#include "app/io/shell_quote.hpp"
#include "app/io/pvd_series.hpp"
#include "app/io/vtu_writer.hpp"
#include "app/pressure_probe.hpp"
#include "app/references/reference.hpp"
#include "app/run/gathered_state.hpp"
#include "app/run/run_guard.hpp"
#include "core/isph_stepper.hpp"
#include "core/parallel/distributed_domain.hpp"
#include "core/particle_generation.hpp"
#include "core/scene/scene_parser.hpp"
#include "app/run/interrupt.hpp"
#include "app/run/checkpoint.hpp"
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

// Writes one VTU frame of the stepper's state and records it in the series. Several ranks: the
// frame is the owned particles of every rank gathered on the first, in global-id order (one
// .vtu per frame, as on one rank: docs/parallel.md, "output"); only that rank writes (`out`
// null on the others, which take part in the gather).
class FrameWriter {
 public:
  // `enabled` false (output.vtu: false): writes nothing
  FrameWriter(const io::OutputDirectory* out, const std::string& name, bool enabled)
      : out_(out), name_(name), enabled_(enabled) {
    if (out_) pvd_.emplace(out_->path(name + ".pvd"));
  }

  void write(const IsphStepper& s) {
    if (!enabled_) return;
    if (s.distributed()) {
      gathered_.gather(s);
      if (out_) write(gathered_.particles, gathered_.nOverN0, gathered_.freeSurface, gathered_.roles, s.time());
    } else {
      const Particles& P = s.particles();
      nOverN0_.resize(static_cast<std::size_t>(P.size()));
      const auto& n = s.numberDensity();
      for (Index i = 0; i < P.size(); ++i)
        nOverN0_[i] = n.size() == nOverN0_.size() ? n[i] / s.lattice().n0 : 0.0;
      write(P, nOverN0_, s.freeSurface(), s.roles(), s.time());
    }
    ++frame_;
    times_.push_back(s.time());
  }
  [[nodiscard]] int frames() const { return frame_; }
  [[nodiscard]] const std::vector<double>& times() const { return times_; }
  // The byte count of each frame written (0 on the ranks that write none; vtu off: none).
  [[nodiscard]] std::vector<double> sizes() const {
    std::vector<double> bytes;
    for (int k = 0; out_ != nullptr && enabled_ && k < frame_; ++k) {
      std::error_code ec;  // (the staging path directly: out_->path would create folders)
      const auto f = out_->stagingPath() / fmt::format("frames/{}_{:06d}.vtu", name_, k);
      bytes.push_back(static_cast<double>(std::filesystem::file_size(f, ec)));
    }
    return bytes;
  }
  [[nodiscard]] std::filesystem::path file(int k) const {
    return out_->path(fmt::format("frames/{}_{:06d}.vtu", name_, k));
  }
  // A resumed run: the frames the checkpointed run had written (linked into the folder by
  // the caller) are the start of the series.
  void resumeAt(const std::vector<double>& times) {
    times_ = times;
    frame_ = static_cast<int>(times.size());
    if (pvd_)
      for (int k = 0; k < frame_; ++k) pvd_->add(times_[static_cast<std::size_t>(k)], file(k), false);
  }

 private:
  void write(const Particles& P, std::span<const double> nOverN0, std::span<const std::uint8_t> surface,
             std::span<const PpeRole> roles, double time) {
    addParticleFields(vtu_, P);
    vtu_.addScalar("n_over_n0", nOverN0);
    if (surface.size() == nOverN0.size()) vtu_.addScalar("free_surface", surface);
    if (roles.size() == nOverN0.size()) vtu_.addScalar("ppe_role", roles);
    vtu_.setTime(time);
    const auto name = file(frame_);
    vtu_.write(name);
    pvd_->add(time, name);
  }

  const io::OutputDirectory* out_;
  std::string name_;
  std::optional<io::PvdSeries> pvd_;
  io::VtuWriter vtu_;
  std::vector<double> nOverN0_;
  GatheredState gathered_;
  std::vector<double> times_;  // [s] of each frame written
  int frame_ = 0;
  bool enabled_ = true;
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
// solve is what failed. Several ranks: the particles alone, gathered on the first rank (the
// split and the system are per rank; `out` null on the others).
void writeFailingState(const io::OutputDirectory* out, const IsphStepper& s, bool ppeFailed) {
  if (s.distributed()) {
    GatheredState g;
    g.gather(s);
    if (out) writeState(out->path("failing.vtu").string(), g.particles, s.time());
    return;
  }
  io::VtuWriter vtu;
  addParticleFields(vtu, s.particles());
  const auto parts = s.accelerationSplit();
  for (const auto& a : parts) vtu.addVector(a.name, a.ax, a.ay);
  vtu.setTime(s.time());
  vtu.write(out->path("failing.vtu"));
  if (ppeFailed) writeMatrixMarket(out->path("failing_ppe.mtx"), out->path("failing_ppe_rhs.txt"), s.lastSystem());
}

// Everything a run builds before its first step; checkSceneSetup builds the same and stops.
struct Setup {
  std::unique_ptr<IsphStepper> stepper;
  std::string description;
  AvailableEnergy energy;  // of the initial state, over the whole scene (app/available_energy.hpp)
};

// `distributed`: the step decomposed over the MPI ranks this process was started with
Setup buildSetup(const Scene& scene, bool distributed = false) {
  Setup s;
  RunParts parts = buildRunParts(scene);
  const std::string modelName(parts.model->name());
  const std::string solverName = parts.solver->describe();
  std::unique_ptr<ParticleDomain> domain;
  if (distributed) domain = std::make_unique<DistributedDomain>();
  const Particles whole = parts.particles;  // before a decomposition keeps a rank's share
  s.stepper = std::make_unique<IsphStepper>(scene, std::move(parts), std::move(domain));
  s.energy = availableEnergy(scene, whole, s.stepper->bodyForce());
  const Particles& P = s.stepper->particles();
  const StateView state(*s.stepper);
  std::int64_t fluid = 0, wall = 0, dummy = 0;
  for (Index i = 0; i < state.owned; ++i) {
    fluid += P.kind[i] == Kind::Fluid;
    wall += P.kind[i] == Kind::Wall;
    dummy += P.kind[i] == Kind::Dummy;
  }
  fluid = state.sum(fluid);
  wall = state.sum(wall);
  dummy = state.sum(dummy);
  std::string effects;
  for (const auto& e : s.stepper->effects()) effects += fmt::format("{}{}", effects.empty() ? "" : ", ", e->name());
  const LatticeConstants& L = s.stepper->lattice();
  s.description = fmt::format(
      "scene '{}': {} particles ({} fluid, {} wall, {} dummy), d = {} m, h = {} m\n"
      "lattice: n0 = {:.6f}, c_S = {:.6f}, c_K = {:.6f}\n"
      "effects: {}\ninterface model: {}\nsolver: {}\nreference: {}",
      scene.name, fluid + wall + dummy, fluid, wall, dummy, scene.d, s.stepper->kernel().h(), L.n0, L.cS, L.cK,
      effects.empty() ? "none" : effects, modelName, solverName, scene.reference.type);
  return s;
}

// Running statistics of a run, for the summary, the manifest and the ablation table.
struct RunStatistics {
  double volumeErrorMax = 0.0, energyDrift = 0.0, ppeIterations = 0.0, extraUnknowns = 0.0;
  double energyGrowthMax = 0.0, volumeErrorMeanMax = 0.0;
  double energyRiseMax = 0.0;  // max (E - E0) over the run [J/m]
  std::int64_t scatteredMax = 0, mixedMax = 0, mixedFinal = 0;
  EnergyLedger ledger;         // the energy ledger summed over the run
  double availableEnergy = 0.0;  // E0 - E_min [J/m] (set from the scene, not accumulated)

  void add(const StepDiagnostics& diag, const StepReport& rep, const ModelReport& model, double e0) {
    energyRiseMax = std::max(energyRiseMax, diag.total - e0);
    ledger += rep.energy;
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
  void save(StateArchive& a) const {
    const double reals[7] = {volumeErrorMax, energyDrift, ppeIterations, extraUnknowns, energyGrowthMax, volumeErrorMeanMax,
                             energyRiseMax};
    const std::int64_t counts[3] = {scatteredMax, mixedMax, mixedFinal};
    a.put("run.statistics.reals", std::span<const double>(reals));
    a.put("run.statistics.counts", std::span<const std::int64_t>(counts));
    a.put("run.statistics.energy_ledger", ledger.flat());
  }
  void restore(const StateArchive& a) {
    std::vector<double> r;
    std::vector<std::int64_t> c;
    a.get("run.statistics.reals", r);
    a.get("run.statistics.counts", c);
    if (r.size() != 7 || c.size() != 3) throw StateError("checkpoint entry 'run.statistics': wrong length");
    std::vector<double> l;
    a.get("run.statistics.energy_ledger", l);
    if (l.size() != ledger.flat().size()) throw StateError("checkpoint entry 'run.statistics.energy_ledger': wrong length");
    std::copy(l.begin(), l.end(), ledger.flat().begin());
    energyRiseMax = r[6];
    volumeErrorMax = r[0];
    energyDrift = r[1];
    ppeIterations = r[2];
    extraUnknowns = r[3];
    energyGrowthMax = r[4];
    volumeErrorMeanMax = r[5];
    scatteredMax = c[0];
    mixedMax = c[1];
    mixedFinal = c[2];
  }
  [[nodiscard]] std::vector<std::pair<std::string, double>> list(const RunSummary& s, double loopSeconds) const {
    const double steps = std::max<double>(1.0, static_cast<double>(s.steps));
    std::vector<std::pair<std::string, double>> list{
            {"diagnostics_energy_drift_final", energyDrift},
            {"energy_growth_max", energyGrowthMax},
            {"energy_available", availableEnergy},
            {"energy_rise_max", energyRiseMax},
            {"energy_rise_max_over_available",
             availableEnergy > 0.0 ? energyRiseMax / availableEnergy : std::numeric_limits<double>::quiet_NaN()},
            {"volume_error_max", volumeErrorMax},
            {"volume_error_mean_max", volumeErrorMeanMax},
            {"scattered_max", static_cast<double>(scatteredMax)},
            {"mixed_final", static_cast<double>(mixedFinal)},
            {"mixed_max", static_cast<double>(mixedMax)},
            {"ppe_iterations_mean", ppeIterations / steps},
            {"extra_unknowns_mean", extraUnknowns / steps},
            {"seconds_per_step", loopSeconds / steps},
            {"broke_at", s.completed ? std::numeric_limits<double>::quiet_NaN() : s.simulatedTime}};
    // the energy ledger over the run, stage by stage (its sum is E_end - E0)
    list.emplace_back("energy_change_total", ledger.total());
    for (int k = 0; k < EnergyLedger::kStages; ++k)
      list.emplace_back(fmt::format("energy_{}_total", kLedgerStageNames[k]), ledger.stage(static_cast<LedgerStage>(k)));
    list.emplace_back("energy_pressure_rest_total", ledger.pressureRest());
    return list;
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
  const StateView state(stepper);
  for (Index i = 0; i < state.owned; ++i)
    if (P.kind[i] == Kind::Fluid)
      mismatch = std::max(mismatch, std::abs(rhoAvg[i] / (P.rho[i] * stepper.numberDensity()[i]) - 1.0));
  return state.max(mismatch);
}

// One line on stderr every output.progress_seconds of wall time: where the run is, how fast
// it goes, and when it will end.
class ProgressLine {
 public:
  // from the stepper's state now (a resumed run starts at its checkpoint)
  ProgressLine(const Scene& scene, const IsphStepper& stepper)
      : scene_(scene), last_(Clock::now()), lastTime_(stepper.time()), lastStep_(stepper.steps()) {}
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
  double lastTime_;
  std::int64_t lastStep_;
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
  if (summary.checkpointStep >= 0) {
    manifest.summary.push_back({"checkpoint_time", summary.checkpointTime});
    manifest.summary.push_back({"checkpoint_step", summary.checkpointStep});
  }
  if (summary.resumedFromStep >= 0) {
    manifest.summary.push_back({"resumed_from_time", summary.resumedFromTime});
    manifest.summary.push_back({"resumed_from_step", summary.resumedFromStep});
  }
  manifest.summary.push_back({"reference", summary.referenceName});
  for (const auto& [k, v] : summary.errors) manifest.summary.push_back({"error." + k, v});
  for (const auto& [k, v] : summary.statistics) manifest.summary.push_back({"statistics." + k, v});
}

// diagnostics.csv: the columns of app/diagnostics_columns.hpp, the per-fluid ones (several
// fluids only), the probe's and the reference's; one row per step. Several ranks: every rank
// samples (the samples are reductions), the first writes (`out` null on the others).
class DiagnosticsTable {
 public:
  // `append`: continue the diagnostics.csv already in the folder (a resumed run)
  DiagnosticsTable(const io::OutputDirectory* out, const Scene& scene, const Reference& reference, bool append)
      : scene_(scene),
        phaseColumns_(scene.fluids.size() > 1
                          ? static_cast<int>(std::min<std::size_t>(scene.fluids.size(), StepDiagnostics::kPhaseSlots))
                          : 0) {
    if (out) csv_.emplace(out->path("diagnostics.csv"), columns(scene, reference, phaseColumns_), options(append));
    if (scene.reference.hasProbe) probe_.emplace(scene.reference.probe.x, scene.reference.probe.y);
  }

  void writeRow(const IsphStepper& stepper, Reference& reference, const StepReport& rep, const StepDiagnostics& diag) {
    refValues_.clear();
    reference.sample(stepper, refValues_);
    const ModelReport model = stepper.modelReport();
    const StepRecord record{rep, diag, model, densityMismatch(scene_, stepper, rhoAvg_), scene_.d};
    const double probe = probe_ ? probe_->sample(stepper) : 0.0;
    ++rows_;
    if (!csv_) return;
    io::CsvWriter& csv = *csv_;
    const auto write = [&](const ColumnValue& v) { std::visit([&](auto x) { csv.add(x); }, v); };
    for (const DiagnosticsColumn& c : diagnosticsColumns()) write(c.value(record));
    for (const PerFluidColumn& c : perFluidColumns())
      for (int f = 0; f < phaseColumns_; ++f) write(c.value(record, f));
    if (probe_) csv.add(probe);
    for (double v : refValues_) csv.add(v);
    csv.endRow();
  }
  void close() {
    if (csv_) csv_->close();
  }
  void flush() {
    if (csv_) csv_->flush();
  }
  // rows written (with those a resumed run kept); on the ranks that do not write, rows sampled
  [[nodiscard]] std::size_t rows() const { return csv_ ? csv_->rows() : rows_; }

 private:
  static io::CsvWriter::Options options(bool append) {
    io::CsvWriter::Options o;
    o.append = append;
    return o;
  }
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
  std::optional<io::CsvWriter> csv_;
  std::size_t rows_ = 0;
  std::optional<PressureProbe> probe_;
  std::vector<double> refValues_, rhoAvg_;  // scratch, reused every row
};

// When frames are written: at the first step at or after each k * output.every of simulated
// time (0: the first and last only), and always at the end. Integer-indexed, so a tiny `every`
// costs one comparison per step, never a loop, and a step writes at most one frame.
class FrameSchedule {
 public:
  explicit FrameSchedule(const Scene& scene)
      : every_(scene.output.every > 0.0 ? scene.output.every : std::numeric_limits<double>::infinity()),
        end_(scene.time.end),
        eps_(1e-12 * std::max(1.0, scene.time.end)),
        gridEps_(1e-12 * std::max(1.0, scene.output.every)) {}
  [[nodiscard]] double tolerance() const { return eps_; }
  // Is a frame due at time t? If so, the schedule moves to the first frame time after t.
  // The frame grid does not depend on time.end, so a run continued to a later end writes
  // the frames the longer run would have.
  bool due(double t) {
    if (!(t >= next_ * every_ - gridEps_ || t >= end_ - eps_)) return false;
    if (std::isfinite(every_)) next_ = std::max(next_, std::floor((t + gridEps_) / every_) + 1.0);
    return true;
  }
  [[nodiscard]] double next() const { return next_; }
  void resumeAt(double next) { next_ = next; }

 private:
  double every_, end_, eps_, gridEps_;  // [s]
  double next_ = 1.0;                   // index of the next frame time, next_ * every_
};

// The state after the last step that passed the guard, written if the next one breaks (copy
// assignment reuses the buffers: no allocation after the first step). Several ranks: each
// keeps its own particles; write() gathers them on the first rank (`out` null elsewhere).
struct LastGoodState {
  Particles particles;
  Index owned = 0;
  double time = 0.0;
  void keep(const IsphStepper& s) {
    particles = s.particles();
    owned = s.ownedCount();
    time = s.time();
  }
  void write(const io::OutputDirectory* out, const IsphStepper& s) const {
    if (!s.distributed()) {
      writeState(out->path("last_good.vtu").string(), particles, time);
      return;
    }
    GatheredState g;
    g.gather(particles, owned, *s.domain());
    if (out) writeState(out->path("last_good.vtu").string(), g.particles, time);
  }
};

// The summary of a finished (or broken) run: counts, times per stage, errors, statistics.
RunSummary summarise(const IsphStepper& stepper, const Reference& reference, const RunStatistics& statistics,
                     const std::string& breakReason, Clock::time_point wallStart) {
  RunSummary summary;
  const Particles& P = stepper.particles();
  const StateView state(stepper);
  for (Index i = 0; i < state.owned; ++i) summary.fluidParticles += P.kind[i] == Kind::Fluid;
  summary.particles = state.sum(static_cast<std::int64_t>(state.owned));
  summary.fluidParticles = state.sum(summary.fluidParticles);
  summary.ranks = state.distributed() ? state.domain->ranks() : 1;
  summary.rank = state.distributed() ? state.domain->rank() : 0;
  summary.completed = breakReason.empty();
  summary.breakReason = breakReason;
  summary.steps = stepper.steps();
  summary.simulatedTime = stepper.time();
  summary.wallSeconds = seconds(wallStart, Clock::now());
  // several ranks: the slowest rank's time of each stage, and of the whole loop
  std::array<double, static_cast<std::size_t>(Stage::Count) + 1> times{};
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) times[static_cast<std::size_t>(s)] = stepper.timer().seconds(static_cast<Stage>(s));
  times.back() = stepper.timer().total();
  state.max(times);
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    summary.stages.push_back({std::string(kStageNames[s]), times[static_cast<std::size_t>(s)]});
  const double loopSeconds = times.back();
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

namespace {

// Where a resumed run comes from: the checkpoint and the folder that holds it (a run folder,
// or the staging folder a killed run left behind).
struct ResumePoint {
  StateArchive archive;
  CheckpointHeader header;
  std::filesystem::path source;
};

// Does VTU file `file` end as the program ends one (a frame cut short by a full disk or an edit
// does not)?
bool frameIsWhole(const std::filesystem::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) return false;
  char tail[32] = {};
  const bool sought = std::fseek(f, -static_cast<long>(sizeof tail), SEEK_END) == 0;
  const std::size_t got = sought ? std::fread(tail, 1, sizeof tail, f) : 0;
  std::fclose(f);
  return std::string_view(tail, got).find("</VTKFile>") != std::string_view::npos;
}

// The files of the checkpointed run that the continued run keeps: its first frames (hard
// links: frames are never rewritten, and a link costs no space) and the first rows of
// diagnostics.csv, each checked against the checkpoint (a frame cut short, a row duplicated,
// missing or not a row is refused: the continued run would carry it forward).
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

// The signal that asked the run to stop (0: none); several ranks: any rank's, the same on
// every rank (a signal may reach one rank only). Collective.
int signalOnAnyRank(const IsphStepper& stepper) {
  const int mine = interruptSignal();
  return stepper.distributed() ? static_cast<int>(stepper.domain()->max(static_cast<double>(mine))) : mine;
}

// The run (from the scene's initial state, or from a checkpoint): set-up, the time loop,
// checkpoints, the end.
// What a run that failed with an exception left (outputAfterFailure): set when such an
// exception leaves runLoop while the run writes its staging folder, which is then kept (a run
// that failed after hours, on a full disk say, is continued from its last checkpoint as a
// killed one is).
std::string& failureNoteText() {
  static std::string text;
  return text;
}

class FailureNote {
 public:
  FailureNote(std::optional<io::OutputDirectory>& out, std::filesystem::path dir, bool resumed)
      : out_(out), dir_(std::move(dir)), resumed_(resumed), exceptions_(std::uncaught_exceptions()) {
    failureNoteText().clear();
  }
  ~FailureNote() {
    if (std::uncaught_exceptions() == exceptions_ || !out_ || !out_->isOpen()) return;
    out_->keepStaging();
    try {
      note();
    } catch (...) {
      // out of memory while unwinding (a bad_alloc of the run): the staging folder is kept, unnamed
    }
  }
  void note() const {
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
  FailureNote(const FailureNote&) = delete;
  FailureNote& operator=(const FailureNote&) = delete;

 private:
  std::optional<io::OutputDirectory>& out_;
  std::filesystem::path dir_;
  bool resumed_;
  int exceptions_;
};

// `held`: the output folder's lock, when the caller (resume) took it already.
RunSummary runLoop(const Scene& scene, const RunOptions& options, const ResumePoint* resume,
                   const io::OutputLock* held = nullptr) {
  failureNoteText().clear();  // (a note of an earlier run of this process, an ablation's, is not this run's)
  const auto wallStart = Clock::now();
  const auto startTime = std::chrono::system_clock::now();  // the manifest's start_time
  const std::string outDir = options.outDir.empty() ? "runs/" + scene.name : options.outDir;
  // refuse a folder before building anything; one writer at a time (the writing rank holds it)
  const std::filesystem::path target = io::checkOutputTarget(outDir, options.force);
  std::optional<io::OutputLock> lock;
  if (held == nullptr && DistributedDomain::launchedRank() == 0) lock.emplace(target, options.waitForOutput);
  // started by mpirun with several ranks: the step is decomposed over them (docs/parallel.md)
  const int ranks = DistributedDomain::launchedRanks();
  Setup setup = buildSetup(scene, ranks > 1);
  IsphStepper& stepper = *setup.stepper;
  // several ranks: the first writes every file, the others compute with it
  const bool writer = !stepper.distributed() || stepper.domain()->rank() == 0;
  stepper.refreshGeometry();
  // the reference and the diagnostics take their constants from the initial state, also in a
  // resumed run (which then restores what they accumulated)
  auto reference = makeReference(scene, stepper);
  Diagnostics diagnostics(stepper);
  RunGuard guard(scene);
  RunStatistics statistics;
  statistics.availableEnergy = setup.energy.available();
  FrameSchedule schedule(scene);
  double checkpointNext = 1.0;  // index of the next checkpoint time, checkpointNext * checkpoint_every
  if (resume) {
    stepper.restoreState(resume->archive);
    reference->restoreState(resume->archive, "reference.");
    statistics.restore(resume->archive);
    schedule.resumeAt(resume->archive.real("run.frame_schedule_next"));
    checkpointNext = resume->archive.real("run.checkpoint_next");
  }

  // Nothing has been written before this point: a scene that fails to set up leaves any
  // earlier output untouched.
  // from here a signal stops the run after a step (app/run/interrupt.hpp), until it has published
  const InterruptsDeferred deferred;
  std::optional<io::OutputDirectory> outFolder;
  if (writer) outFolder.emplace(outDir, options.force);
  // an exception from here to the publish keeps the staging folder and says where it is
  const FailureNote failureNote(outFolder, outFolder ? outFolder->finalPath() : std::filesystem::path(outDir),
                                resume != nullptr);
  const io::OutputDirectory* out = outFolder ? &*outFolder : nullptr;
  io::RunManifest manifest;
  manifest.startTime = startTime;
  manifest.sceneYaml = toYaml(scene);
  manifest.libraryVersions = solverLibraryVersions();
  manifest.commandLine = options.commandLine;
  manifest.mpiRanks = ranks > 1 ? ranks : 1;
#ifdef FIPSPH_BUILD_TYPE
  manifest.buildType = FIPSPH_BUILD_TYPE;
#endif
  if (out) io::writeManifest(out->path("manifest.yaml"), manifest);
  FrameWriter frames(out, scene.name, scene.output.vtu);
  if (resume) {
    std::vector<double> times;
    resume->archive.get("run.frame_times", times);
    frames.resumeAt(times);
    // a folder whose rows or frames do not match its checkpoint is refused: nothing of this
    // resume is kept (the staging folder holds only copies)
    if (out) {
      try {
        carryOverOutput(*resume, *out, frames, scene.name, resume->archive.integer("run.rows"));
      } catch (...) {
        outFolder->discard();
        throw;
      }
    }
  }
  DiagnosticsTable table(out, scene, *reference, resume != nullptr);
  if (!resume) {
    auto t = stepper.timer().scope(Stage::Output);
    frames.write(stepper);
  }
  ProgressLine progress(scene, stepper);

  // A checkpoint of the state after the last step (docs/output.md, checkpoints). Only states
  // whose next step time.end did not shorten: a run continued to a later end starts from
  // one of those and takes the steps the longer run took.
  std::optional<CheckpointHeader> checkpoint;
  if (resume) checkpoint = resume->header;
  auto lastCheckpointWall = Clock::now();
  const auto writeCheckpointNow = [&] {
    auto t = stepper.timer().scope(Stage::Output);
    table.flush();  // the rows up to this state are on disk before the checkpoint names them
    StateArchive a;
    a.putText("run.scene", toYaml(scene));
    stepper.saveState(a);
    reference->saveState(a, "reference.");
    statistics.save(a);
    a.put("run.frame_times", std::span<const double>(frames.times()));
    a.put("run.frame_bytes", std::span<const double>(frames.sizes()));  // checked when resumed
    a.put("run.frame_schedule_next", schedule.next());
    a.put("run.checkpoint_next", checkpointNext);
    a.put("run.rows", static_cast<std::int64_t>(table.rows()));
    const CheckpointHeader h{checkpointProgram(), stepper.time(), stepper.steps()};
    if (out) writeCheckpoint(out->path(kCheckpointFile), h, a);  // several ranks: the state gathered on rank 0
    checkpoint = h;
    lastCheckpointWall = Clock::now();
  };
  const double every = scene.output.checkpointEvery, wallEvery = scene.output.checkpointWallSeconds;

  std::string breakReason;
  bool lastSolveConverged = true;
  LastGoodState lastGood;
  lastGood.keep(stepper);
  bool frameWritten = true;  // the initial frame (resumed: the checkpointed state, already written or not needed)
  // Only a state that an unshortened step produced can be continued to a later time.end:
  // checkpoints are taken after such steps only (the first state whose successor time.end
  // shortens is the last one, and a completed run's checkpoint).
  bool lastStepShortened = stepper.nextDtShapedByEnd();
  const auto checkpointIfDue = [&](bool force) {
    if (lastStepShortened || (checkpoint && checkpoint->step == stepper.steps())) return;
    bool due = force;
    if (every > 0.0 && stepper.time() >= checkpointNext * every - schedule.tolerance()) {
      checkpointNext = std::floor((stepper.time() + schedule.tolerance()) / every) + 1.0;
      due = true;
    }
    // (wall time is each rank's own: several ranks decide together, the checkpoint is collective)
    bool wallDue = wallEvery > 0.0 && seconds(lastCheckpointWall, Clock::now()) >= wallEvery;
    if (stepper.distributed()) wallDue = stepper.domain()->any(wallDue);
    due = due || wallDue;
    due = due || stepper.nextDtShapedByEnd();  // the last state a later time.end continues from
    if (due) writeCheckpointNow();
  };
  while (stepper.time() < scene.time.end - schedule.tolerance() && stepper.steps() < scene.time.maxSteps) {
    lastStepShortened = stepper.nextDtShapedByEnd();
    const StepReport rep = stepper.step();
    StepDiagnostics diag;
    {
      auto t = stepper.timer().scope(Stage::Diagnostics);
      diag = diagnostics.compute(stepper);
      table.writeRow(stepper, *reference, rep, diag);
    }
    statistics.add(diag, rep, stepper.modelReport(), diagnostics.initialEnergy());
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
    checkpointIfDue(false);
    if (writer && options.progress && scene.output.progressSeconds > 0.0) progress.maybePrint(stepper, rep);
    // SIGINT/TERM/HUP: stop after this step (app/run/interrupt.hpp); on every rank when one got it
    if (signalOnAnyRank(stepper) != 0) break;
  }
  const int interrupted = breakReason.empty() ? signalOnAnyRank(stepper) : 0;
  const bool stopped = breakReason.empty() && !interrupted && stepper.time() < scene.time.end - schedule.tolerance();
  if (interrupted || stopped) checkpointIfDue(true);  // before the extra frame below, which a continued run drops
  if ((interrupted || stopped) && !frameWritten) {
    // the state the run stopped at is its last frame
    auto t = stepper.timer().scope(Stage::Output);
    frames.write(stepper);
  }
  if (!breakReason.empty()) {
    // keep the failing state as the last frame: it shows where and how the run broke
    auto t = stepper.timer().scope(Stage::Output);
    frames.write(stepper);
    lastGood.write(out, stepper);
    writeFailingState(out, stepper, !lastSolveConverged);
  }
  table.close();

  RunSummary summary = summarise(stepper, *reference, statistics, breakReason, wallStart);
  summary.outDir = out ? out->finalPath().string() : outDir;
  summary.referenceName = scene.reference.type;
  summary.interruptedBy = interrupted;
  summary.stoppedAtMaxSteps = stopped;
  if (checkpoint) {
    summary.checkpointTime = checkpoint->time;
    summary.checkpointStep = checkpoint->step;
  }
  if (resume) {
    summary.resumedFromTime = resume->header.time;
    summary.resumedFromStep = resume->header.step;
  }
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
  if (!out) return summary;
  io::writeManifest(out->path("manifest.yaml"), manifest);
  outFolder->publish();  // (its errors say where the outputs are)
  if (resume && resume->source != out->finalPath()) {
    // the staging folder a killed run left: its output is now in the run folder
    std::error_code ec;
    std::filesystem::remove_all(resume->source, ec);
  }
  return summary;
}

// "runs/drop.partial-1234" (or "...partial-1234-2") -> "runs/drop"; empty: not a staging folder name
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

// The staging folders `<dir>.partial-*` next to `dir` (a killed run's output), at most a few.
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

// The scene text embedded in a run folder's manifest.yaml.
std::string manifestScene(const std::filesystem::path& manifest) {
  try {
    const YAML::Node m = loadManifest(manifest);
    if (!m["scene"]) throw StateError(fmt::format("{}: has no scene", manifest.string()));
    return m["scene"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw StateError(fmt::format("{}: cannot be read: {}", manifest.string(), e.what()));
  }
}

// start_time ("2026-12-24T05:40:50Z": ISO 8601 UTC, so it orders as text); empty if unknown.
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

}  // namespace

std::string outputAfterFailure() { return failureNoteText(); }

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

RunSummary runScene(const Scene& input, const RunOptions& options) {
  return runLoop(withTreatmentDefaults(input), options, nullptr);
}

const std::vector<std::string>& resumeSettableFields() {
  static const std::vector<std::string> fields{"time.end", "time.max_steps", "output.checkpoint_every",
                                               "output.checkpoint_wall_seconds", "output.progress_seconds"};
  return fields;
}

RunSummary resumeRun(const std::string& dir, const std::vector<std::string>& overrides, const RunOptions& options) {
  namespace fs = std::filesystem;
  failureNoteText().clear();
  std::error_code ec;
  const fs::path given(dir);
  if (!fs::is_directory(given, ec)) {
    const auto staged = continuableStagingFolders(dir);
    if (staged.empty()) throw StateError(fmt::format("resume {}: no such folder", io::shellQuote(dir)));
    throw StateError(fmt::format("resume {}: no such folder; the output of a run that was killed before it was put "
                                 "there is in {}: continue it with: fipsph resume {}",
                                 io::shellQuote(dir), io::shellQuote(staged.front()), io::shellQuote(staged.front())));
  }
  const fs::path source = fs::canonical(given);
  fs::path target = source;
  if (const fs::path into = stagingTarget(source); !into.empty()) {
    // a killed run's staging folder: continue it into the run folder it was going to be
    if (fs::exists(source / io::kOutputsLedger))
      throw StateError(fmt::format(
          "resume {}: this folder holds a finished output, not a run that was stopped: either a run whose output "
          "could not be put in {} (the message of that run said why; its manifest.yaml says how it ended), or the "
          "previous output of {} that a publish replaced and was stopped before deleting it. Nothing was deleted: "
          "compare the two folders' manifest.yaml (start_time, status), keep what you need and delete the rest by hand",
          io::shellQuote(dir), io::shellQuote(into.string()), io::shellQuote(into.string())));
    target = into;
    // a killed run is continued into its folder only if that folder does not hold a run started
    // after it (the killed run would replace a newer result)
    const std::string mine = manifestStartTime(source / "manifest.yaml");
    const std::string theirs = manifestStartTime(into / "manifest.yaml");
    if (!mine.empty() && !theirs.empty() && theirs > mine)
      throw StateError(fmt::format(
          "resume {}: {} holds a run started at {}, after this one (started at {}): continuing this one would "
          "replace that newer result. Move {} away first if that is what you want (nothing was changed)",
          io::shellQuote(dir), io::shellQuote(into.string()), theirs, mine, io::shellQuote(into.string())));
  } else if (!io::isRunFolder(source)) {
    throw StateError(fmt::format("resume {}: not a fipsph run folder (no manifest.yaml written by fipsph)", dir));
  }
  // one writer: the folder's lock before anything is read (a run still writing it holds it)
  const fs::path final = io::checkOutputTarget(target, false);
  std::optional<io::OutputLock> lock;
  if (DistributedDomain::launchedRank() == 0) lock.emplace(final);
  const fs::path file = source / kCheckpointFile;
  if (!fs::exists(file))
    throw StateError(fmt::format("resume {}: the run wrote no {} (it ended before its first checkpoint, or before "
                                 "checkpoints existed; see output.checkpoint_every in docs/scene-reference.md)",
                                 dir, kCheckpointFile));
  const std::string status = manifestStatus(source / "manifest.yaml");
  if (status == "broke")
    throw StateError(fmt::format("resume {}: the run broke (manifest.yaml: status broke); continuing it from its last "
                                 "checkpoint would break again the same way", dir));
  ResumePoint from;
  from.source = source;
  from.archive = readCheckpoint(file, from.header);
  // the checkpoint must belong to this folder's run: the same scene as its manifest
  const std::string checkpointScene = from.archive.text("run.scene");
  const std::string folderScene = manifestScene(source / "manifest.yaml");
  // (compared as resolved scenes, both read under one name: toYaml names its source)
  if (checkpointScene != folderScene &&
      toYaml(loadSceneFromText(checkpointScene, "scene")) != toYaml(loadSceneFromText(folderScene, "scene")))
    throw StateError(fmt::format("resume {}: {} holds another scene than {}/manifest.yaml: it is not this run's "
                                 "checkpoint", dir, kCheckpointFile, source.string()));
  for (const std::string& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    const auto& allowed = resumeSettableFields();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& f : allowed) list += (list.empty() ? "" : ", ") + f;
      throw StateError(fmt::format("resume: --set {}: only {} may change when a run is continued (anything else "
                                   "would not continue the same run; run the scene anew instead)", o, list));
    }
  }
  const Scene previous = loadSceneFromText(checkpointScene, file.string());
  const Scene scene = withTreatmentDefaults(loadSceneFromText(checkpointScene, file.string(), overrides));
  if (!(scene.time.end > from.header.time))
    throw StateError(fmt::format("resume {}: time.end = {} s, the checkpoint is at t = {} s: give a later one "
                                 "(--set time.end=T)", dir, scene.time.end, from.header.time));
  if (status == "completed" && scene.time.end <= previous.time.end && scene.time.maxSteps == previous.time.maxSteps)
    throw StateError(fmt::format("resume {}: the run completed at time.end = {} s; continue it to a later end with "
                                 "--set time.end=T", dir, previous.time.end));
  if (!(scene.time.maxSteps > from.header.step))
    throw StateError(fmt::format("resume {}: time.max_steps = {} and the checkpoint is at step {}: give a larger "
                                 "one (--set time.max_steps=N)", dir, scene.time.maxSteps, from.header.step));
  RunOptions o = options;
  o.outDir = target.string();
  o.force = false;
  return runLoop(scene, o, &from, lock ? &*lock : nullptr);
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
  if (s.resumedFromStep >= 0)
    text += fmt::format("  resumed from the checkpoint at t = {} s (step {})\n", s.resumedFromTime, s.resumedFromStep);
  if (s.checkpointStep >= 0 && (s.interruptedBy || s.stoppedAtMaxSteps))
    text += fmt::format("  checkpoint at t = {} s (step {}); continue with: fipsph resume {}\n", s.checkpointTime,
                        s.checkpointStep, io::shellQuote(s.outDir));
  else if (s.checkpointStep >= 0 && s.completed)
    text += fmt::format("  checkpoint at t = {} s (step {}); extend with: fipsph resume {} --set time.end=T\n",
                        s.checkpointTime, s.checkpointStep, io::shellQuote(s.outDir));
  return text;
}

}  // namespace fipsph

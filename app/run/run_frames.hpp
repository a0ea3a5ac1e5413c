// What a run writes of its particles: the VTU frames of the series and when they are due, and
// the states a broken run leaves (last good, failing, and the failing PPE). Internal to app/run.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/io/output_directory.hpp"
#include "app/io/pvd_series.hpp"
#include "app/io/vtu_writer.hpp"
#include "app/run/gathered_state.hpp"
#include "core/isph_stepper.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

// The particle arrays every written state carries: positions, velocity, pressure, density,
// phase, kind and the global id.
void addParticleFields(io::VtuWriter& vtu, const Particles& P);

// A PressureSystem as a Matrix Market coordinate file, and its right-hand side, initial guess
// and row coordinates as text columns (for solver studies on the exact failing system).
void writeMatrixMarket(const std::string& matrixFile, const std::string& rhsFile, const PressureSystem& A);

// One state as a VTU file outside the series (the last good and the failing state of a run
// that broke): the fields a post-mortem needs.
void writeState(const std::string& file, const Particles& P, double time);

// The state of a run that broke, with what a post-mortem needs: the acceleration of every
// particle in the failing step by cause, and the PPE of that step (Matrix Market) when the
// solve is what failed. Several ranks: the particles alone, gathered on the first rank (the
// split and the system are per rank; `out` null on the others).
void writeFailingState(const io::OutputDirectory* out, const IsphStepper& s, bool ppeFailed);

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

}  // namespace fipsph

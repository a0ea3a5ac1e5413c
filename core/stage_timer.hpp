// Wall time per stage of the step: every run reports it, and studies plot error against it.
#pragma once

#include <array>
#include <chrono>
#include <string_view>

namespace fipsph {

enum class Stage : int {
  NeighbourSearch = 0,
  Effects,           // predictor: the named effects
  Geometry,          // support pairs, number density, free surface
  ModelPrepare,      // interface treatment's per-step data (correction, FIP links)
  Assembly,          // PPE rows
  SolverSetup,       // matrix build + preconditioner
  Solve,             // Krylov iterations
  Corrector,         // pressure gradient + velocity/position update
  Stabilisation,     // DS / ADS
  Exchange,          // several MPI ranks: halo refreshes, migration, the waits they include
  Diagnostics,
  Output,
  Count
};

inline constexpr std::array<std::string_view, static_cast<int>(Stage::Count)> kStageNames{
    "neighbour search", "effects", "geometry", "model prepare", "ppe assembly",
    "solver setup",     "ppe solve", "corrector", "stabilisation", "halo exchange", "diagnostics", "output"};

class StageTimer {
 public:
  using Clock = std::chrono::steady_clock;
  void add(Stage s, double seconds) { total_[static_cast<int>(s)] += seconds; }
  void set(Stage s, double seconds) { total_[static_cast<int>(s)] = seconds; }  // a resumed run's totals
  [[nodiscard]] double seconds(Stage s) const { return total_[static_cast<int>(s)]; }
  [[nodiscard]] double total() const {
    double t = 0.0;
    for (double x : total_) t += x;
    return t;
  }

  // Times a scope: { auto t = timer.scope(Stage::Solve); ... }
  class Scope {
   public:
    Scope(StageTimer& timer, Stage s) : timer_(timer), stage_(s), start_(Clock::now()) {}
    ~Scope() { timer_.add(stage_, std::chrono::duration<double>(Clock::now() - start_).count()); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StageTimer& timer_;
    Stage stage_;
    Clock::time_point start_;
  };
  [[nodiscard]] Scope scope(Stage s) { return Scope(*this, s); }

 private:
  std::array<double, static_cast<int>(Stage::Count)> total_{};
};

}  // namespace fipsph

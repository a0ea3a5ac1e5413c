// The running statistics of a run (the manifest's `statistics.*`, the summary, the ablation
// table): each declared once, in the table of run_statistics.cpp, with its name, how a step
// updates it and its slot in a checkpoint. Internal to app/run.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "app/diagnostics.hpp"
#include "app/run/run.hpp"
#include "core/energy_ledger.hpp"
#include "core/interface_model.hpp"
#include "core/isph_stepper.hpp"
#include "core/state_archive.hpp"

namespace fipsph {

class RunStatistics {
 public:
  // The values a statistic may read after a step (e0: the initial energy [J/m]).
  struct Step {
    const StepDiagnostics& diag;
    const StepReport& rep;
    const ModelReport& model;
    double e0;
  };
  // The values a listed statistic may read at the end (steps >= 1, loopSeconds the time loop's wall time).
  struct End {
    const RunStatistics& stats;
    const RunSummary& summary;
    double steps, loopSeconds;
  };
  static constexpr int kReals = 7, kCounts = 3;  // checkpoint slots (run_statistics.cpp)

  void add(const StepDiagnostics& diag, const StepReport& rep, const ModelReport& model, double e0);
  void save(StateArchive& archive) const;
  // Throws StateError naming the entry when the checkpoint's statistics do not fit this table.
  void restore(const StateArchive& archive);
  // Every statistic by name, in the table's order, then the energy ledger's run totals.
  [[nodiscard]] std::vector<std::pair<std::string, double>> list(const RunSummary& summary, double loopSeconds) const;

  [[nodiscard]] double real(int slot) const { return reals_[static_cast<std::size_t>(slot)]; }
  [[nodiscard]] std::int64_t count(int slot) const { return counts_[static_cast<std::size_t>(slot)]; }

  EnergyLedger ledger;           // the energy ledger summed over the run
  double availableEnergy = 0.0;  // E0 - E_min [J/m] (set from the scene, not accumulated)

 private:
  std::array<double, kReals> reals_{};
  std::array<std::int64_t, kCounts> counts_{};
};

}  // namespace fipsph

#include "app/run/run_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

namespace fipsph {

namespace {

// How a step updates a statistic: the largest value, the last one, or the sum over steps; a
// derived statistic is computed at the end from the others.
enum class Update { Max, Last, Sum, Derived };
enum class Slot { Real, Count, None };

struct Statistic {
  const char* name;
  Update update;
  Slot slot;
  int index;                                    // its checkpoint slot (a new statistic takes the next)
  double (*step)(const RunStatistics::Step&);   // the step's value (accumulated statistics)
  double (*end)(const RunStatistics::End&);     // the listed value
};

double nan() { return std::numeric_limits<double>::quiet_NaN(); }

// In the order the manifest and the ablation table list them.
const std::vector<Statistic>& table() {
  using S = RunStatistics::Step;
  using E = RunStatistics::End;
  static const std::vector<Statistic> t{
      {"diagnostics_energy_drift_final", Update::Last, Slot::Real, 1, [](const S& s) { return s.diag.energyDrift; },
       [](const E& e) { return e.stats.real(1); }},
      {"energy_growth_max", Update::Max, Slot::Real, 4, [](const S& s) { return s.diag.energyDrift; },
       [](const E& e) { return e.stats.real(4); }},
      {"energy_available", Update::Derived, Slot::None, -1, nullptr, [](const E& e) { return e.stats.availableEnergy; }},
      {"energy_rise_max", Update::Max, Slot::Real, 6, [](const S& s) { return s.diag.total - s.e0; },
       [](const E& e) { return e.stats.real(6); }},
      {"energy_rise_max_over_available", Update::Derived, Slot::None, -1, nullptr,
       [](const E& e) { return e.stats.availableEnergy > 0.0 ? e.stats.real(6) / e.stats.availableEnergy : nan(); }},
      {"volume_error_max", Update::Max, Slot::Real, 0, [](const S& s) { return s.diag.volumeErrorMax; },
       [](const E& e) { return e.stats.real(0); }},
      {"volume_error_mean_max", Update::Max, Slot::Real, 5, [](const S& s) { return s.diag.volumeErrorMean; },
       [](const E& e) { return e.stats.real(5); }},
      {"scattered_max", Update::Max, Slot::Count, 0, [](const S& s) { return static_cast<double>(s.diag.scattered); },
       [](const E& e) { return static_cast<double>(e.stats.count(0)); }},
      {"mixed_final", Update::Last, Slot::Count, 2, [](const S& s) { return static_cast<double>(s.diag.mixed); },
       [](const E& e) { return static_cast<double>(e.stats.count(2)); }},
      {"mixed_max", Update::Max, Slot::Count, 1, [](const S& s) { return static_cast<double>(s.diag.mixed); },
       [](const E& e) { return static_cast<double>(e.stats.count(1)); }},
      {"ppe_iterations_mean", Update::Sum, Slot::Real, 2, [](const S& s) { return static_cast<double>(s.rep.solve.iterations); },
       [](const E& e) { return e.stats.real(2) / e.steps; }},
      {"extra_unknowns_mean", Update::Sum, Slot::Real, 3, [](const S& s) { return static_cast<double>(s.model.extraUnknowns); },
       [](const E& e) { return e.stats.real(3) / e.steps; }},
      {"seconds_per_step", Update::Derived, Slot::None, -1, nullptr, [](const E& e) { return e.loopSeconds / e.steps; }},
      {"broke_at", Update::Derived, Slot::None, -1, nullptr,
       [](const E& e) { return e.summary.completed ? nan() : e.summary.simulatedTime; }},
  };
  return t;
}

template <class T>
void update(Update how, T& kept, T value) {
  switch (how) {
    case Update::Max: kept = std::max(kept, value); break;
    case Update::Last: kept = value; break;
    case Update::Sum: kept += value; break;
    case Update::Derived: break;
  }
}

}  // namespace

void RunStatistics::add(const StepDiagnostics& diag, const StepReport& rep, const ModelReport& model, double e0) {
  const Step s{diag, rep, model, e0};
  ledger += rep.energy;
  for (const Statistic& t : table()) {
    if (t.slot == Slot::Real) update(t.update, reals_[static_cast<std::size_t>(t.index)], t.step(s));
    // counts are integers: the value is an integer held in a double
    if (t.slot == Slot::Count)
      update(t.update, counts_[static_cast<std::size_t>(t.index)], static_cast<std::int64_t>(t.step(s)));
  }
}

void RunStatistics::save(StateArchive& a) const {
  a.put("run.statistics.reals", std::span<const double>(reals_));
  a.put("run.statistics.counts", std::span<const std::int64_t>(counts_));
  a.put("run.statistics.energy_ledger", ledger.flat());
}

void RunStatistics::restore(const StateArchive& a) {
  std::vector<double> r;
  std::vector<std::int64_t> c;
  a.get("run.statistics.reals", r);
  a.get("run.statistics.counts", c);
  if (r.size() != reals_.size() || c.size() != counts_.size())
    throw StateError("checkpoint entry 'run.statistics': wrong length");
  std::vector<double> l;
  a.get("run.statistics.energy_ledger", l);
  if (l.size() != ledger.flat().size()) throw StateError("checkpoint entry 'run.statistics.energy_ledger': wrong length");
  std::copy(l.begin(), l.end(), ledger.flat().begin());
  std::copy(r.begin(), r.end(), reals_.begin());
  std::copy(c.begin(), c.end(), counts_.begin());
}

std::vector<std::pair<std::string, double>> RunStatistics::list(const RunSummary& s, double loopSeconds) const {
  const End e{*this, s, std::max<double>(1.0, static_cast<double>(s.steps)), loopSeconds};
  std::vector<std::pair<std::string, double>> out;
  for (const Statistic& t : table()) out.emplace_back(t.name, t.end(e));
  // the energy ledger over the run, stage by stage (its sum is E_end - E0)
  out.emplace_back("energy_change_total", ledger.total());
  for (int k = 0; k < EnergyLedger::kStages; ++k)
    out.emplace_back(fmt::format("energy_{}_total", kLedgerStageNames[k]), ledger.stage(static_cast<LedgerStage>(k)));
  out.emplace_back("energy_pressure_rest_total", ledger.pressureRest());
  return out;
}

}  // namespace fipsph

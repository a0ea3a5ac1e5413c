#include "app/run/run_summary.hpp"

#include <array>

#include "core/state_view.hpp"

namespace fipsph {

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

}  // namespace fipsph

// A run's summary (counts, times per stage, errors, statistics) and its manifest block.
// Internal to app/run.
#pragma once

#include <string>

#include "app/io/manifest.hpp"
#include "app/references/reference.hpp"
#include "app/run/run.hpp"
#include "app/run/run_statistics.hpp"
#include "app/run/wall_clock.hpp"
#include "core/isph_stepper.hpp"

namespace fipsph {

// The summary of a finished (or broken) run: counts, times per stage, errors, statistics.
RunSummary summarise(const IsphStepper& stepper, const Reference& reference, const RunStatistics& statistics,
                     const std::string& breakReason, Clock::time_point wallStart);

// The run's summary as the manifest's `summary` block.
void addToManifest(io::RunManifest& manifest, const RunSummary& summary);

}  // namespace fipsph

// The ablation: one scene run with several interface treatments from identical initial
// particles (the same scene, the same lattice; single phase drops the lighter fluids), and a
// side-by-side table of what each treatment did.
#pragma once

#include <string>
#include <vector>

#include "app/run/run.hpp"
#include "strategies/registry.hpp"

namespace fipsph {

struct AblationOptions {
  std::vector<std::string> models = interfaceModelNames();  // every registered treatment
  std::string outDir;                    // DIR/<model>/ per run, DIR/ablation.{csv,md}
  bool progress = true;
  std::vector<std::string> commandLine;
  bool force = false;  // write into a non-empty DIR that is not an ablation folder
};

struct AblationRow {
  std::string model;
  bool ran = false;          // false: the treatment could not be set up (see error)
  std::string error;
  RunSummary summary;
};

// Runs every model; a model that cannot run this scene (e.g. FIP on equal densities) gets a
// row with the reason instead of stopping the others.
std::vector<AblationRow> runAblation(const Scene& scene, const AblationOptions& options);

// Is `dir` an ablation folder (its ablation.yaml records the scene and the treatments)?
bool isAblationFolder(const std::string& dir);

// Continues the ablation in folder `dir` (interrupted, killed, or with a treatment that did not
// finish): a treatment whose run ended is read from its folder, an interrupted or killed one is
// resumed from its checkpoint, one that did not start runs; then ablation.csv/md are written
// anew. `options` gives progress and the command line and receives the recorded treatments and
// folder; `scene` receives the recorded scene.
// Throws StateError naming the folder when its record cannot be read.
std::vector<AblationRow> resumeAblation(const std::string& dir, AblationOptions& options, Scene& scene);

// The table as Markdown, and as CSV (one row per model, every error and statistic a column).
std::string ablationMarkdown(const Scene& scene, const std::vector<AblationRow>& rows);
std::string ablationCsv(const std::vector<AblationRow>& rows);

}  // namespace fipsph

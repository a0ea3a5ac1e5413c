// A treatment defined outside fipsph (here plain multiphase's continuum under a new name),
// registered, named by a scene and run: downstream SCENE OUT_DIR.
#include <cstdio>
#include "app/run/run.hpp"
#include "core/scene/scene_parser.hpp"
#include "strategies/continuum_model.hpp"
#include "strategies/registry.hpp"

struct OutsideModel final : fipsph::ContinuumModel {
  [[nodiscard]] std::string_view name() const override { return "outside_continuum"; }
  void checkScene(const fipsph::Scene&) const override {}
};

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  fipsph::registerTreatment(
      fipsph::treatmentEntry<OutsideModel>("outside_continuum", "a treatment registered by a downstream program"));
  const fipsph::Scene scene = fipsph::loadScene(argv[1], {"interface.model=outside_continuum", "time.end=0.1"});
  fipsph::RunOptions options;
  options.outDir = argv[2];
  options.progress = false;
  const fipsph::RunSummary s = fipsph::runScene(scene, options);
  std::printf("%s: %s, %lld steps\n", s.model.c_str(), s.completed ? "completed" : s.breakReason.c_str(),
              static_cast<long long>(s.steps));
  return s.completed && s.model == "outside_continuum" ? 0 : 1;
}

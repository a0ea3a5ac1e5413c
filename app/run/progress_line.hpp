// The progress line of a run on stderr. Internal to app/run.
#pragma once

#include <cstdio>

#include <fmt/format.h>

#include "app/run/wall_clock.hpp"
#include "core/isph_stepper.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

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

}  // namespace fipsph

// Wall-clock helpers of the run driver. Internal to app/run.
#pragma once

#include <chrono>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace fipsph {

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// "42 s", "3 min 07 s", "2 h 05 min"; "?" for an unknown duration
inline std::string formatDuration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 60.0) return fmt::format("{:.0f} s", s);
  if (s < 3600.0) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60.0), std::fmod(s, 60.0));
  return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600.0), std::fmod(s / 60.0, 60.0));
}

}  // namespace fipsph

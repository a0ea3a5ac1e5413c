// The interface of one phase as a curve: the level-1/2 contour of the phase's colour function,
// smoothed over the particles (Shepard: c(x) = sum_j V_j W(x - x_j) c_j / sum_j V_j W(x - x_j)
// over the fluid particles, c_j = 1 in the phase and 0 in the others), traced by marching
// squares on a grid of spacing d over the phase's bounding box. Measures what a bubble
// benchmark defines on the bubble's boundary: its perimeter and the area it encloses.
//
// One rank: the particles given are all the fluid there is.
#pragma once

#include <cstdint>
#include <vector>

#include "core/kernel.hpp"
#include "core/particles.hpp"

namespace fipsph {

struct ContourMeasure {
  double perimeter = 0.0;  // length of the contour [m]
  double area = 0.0;       // area inside it (where c > 1/2) [m^2]
};

class ColourContour {
 public:
  // At most this many grid nodes: a phase spread over more than (4000 d)^2 is traced on a
  // coarser grid, so that the measure stays bounded in time and memory.
  static constexpr std::int64_t kMaxNodes = 16'000'000;

  // The contour of `phase` among particles [0, count) of P (only fluid particles count).
  ContourMeasure measure(const Particles& P, Index count, std::uint8_t phase, const Kernel& kernel,
                         double d);

 private:
  // Shepard colour at every grid node (into colour_), from particles binned into cells of one
  // support radius
  void smoothColour(const Particles& P, Index count, std::uint8_t phase, const Kernel& kernel);

  double x0_ = 0.0, y0_ = 0.0, g_ = 0.0;  // grid origin and spacing [m]
  std::int64_t nx_ = 0, ny_ = 0;          // grid nodes in x, y
  std::vector<double> colour_;            // c at node (i, j), index j nx + i [-]
  std::vector<Index> cellStart_, cellParticles_, fill_;  // particles by cell (counting sort)
};

}  // namespace fipsph

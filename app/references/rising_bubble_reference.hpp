// A bubble rising through a heavier fluid (docs/cases.md 3.9): the quantities Hysing et al.'s
// benchmark defines (Int. J. Numer. Meth. Fluids 60 (2009) 1259-1288), for the fluid
// reference.phase names, or else the lightest fluid:
//   - the centroid's height, sum V_i y_i / sum V_i over the bubble's particles [m];
//   - the mean rise velocity, sum V_i v_i / sum V_i over them [m/s];
//   - the circularity, the perimeter of the circle of the bubble's area over the bubble's
//     perimeter, 2 sqrt(pi A) / P, with P and A those of the level-1/2 contour of the bubble's
//     colour smoothed over 2 h (colour_contour.hpp): 1 for a circle, less for any other shape;
//   - the contour's area against its start, which an incompressible flow keeps.
// Reported: the minimum circularity and the maximum rise velocity with their times (each by a
// least-squares parabola over +-0.25 s of samples around the extremum of the series' running
// mean, so that sample-to-sample noise does not bias it) and the centroid's height at the last sample. With
// reference.benchmark = hysing_1 also their relative errors against that test case's target
// values (the paper's reference values, docs/cases.md 3.9).
//
// One rank (the contour is traced over all of the bubble's particles).
#pragma once

#include <cstdint>
#include <vector>

#include "app/references/colour_contour.hpp"
#include "app/references/reference.hpp"

namespace fipsph {

class RisingBubbleReference final : public Reference {
 public:
  RisingBubbleReference(const Scene& scene, const StateView& state);
  [[nodiscard]] std::vector<std::string> columns() const override;
  void sample(const StateView& state, std::vector<double>& values) override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> errors() const override;
  void saveState(StateArchive& archive, const std::string& prefix) const override;
  void restoreState(const StateArchive& archive, const std::string& prefix) override;

 private:
  std::uint8_t bubble_ = 0;
  double d_ = 0.0;                   // [m]
  ReferenceSpec::Benchmark benchmark_ = ReferenceSpec::Benchmark::None;
  // the contour's colour is smoothed over 2 h: over h it keeps the lattice's staircase and
  // reads a circle about 2 % short at any resolution (tests/unit/app/test_colour_contour.cpp)
  Kernel smoothing_;
  ColourContour contour_;
  double area0_ = 0.0;               // the contour's area at the first sample [m^2]
  double maxAreaChange_ = 0.0;       // max |A / A0 - 1| [-]
  double lastY_ = 0.0;               // the centroid's height at the last sample [m]
  std::vector<double> t_, circularity_, velocity_;  // the sampled series [s], [-], [m/s]
};

}  // namespace fipsph

// The pressure gradient of a treatment written as what it is, an affine map of the solved
// pressures:
//   (grad p)_i = sum_t c_t solution[col_t] + o_i     [Pa/m]
// over the terms t of fluid particle i (c_t [1/m], a vector), plus the offset o_i that does not
// depend on the solution (the wall-pressure differences of dummies and dry walls, which the
// body force sets). An unknown may appear in several terms of one particle; they add up.
// The exact projection (core/exact_projection.hpp) builds its PPE from these terms, so the
// force it projects with is the force the corrector applies, term for term.
#pragma once

#include <cstdint>
#include <vector>

#include "core/particles.hpp"

namespace fipsph {

struct PressureGradientTerms {
  std::vector<Index> particle;      // fluid particle i of each term
  std::vector<std::int32_t> col;    // the solution entry it multiplies
  std::vector<double> cx, cy;       // its coefficient [1/m]
  std::vector<double> offsetX, offsetY;  // o_i per particle [Pa/m]

  void clear(Index particles) {
    particle.clear();
    col.clear();
    cx.clear();
    cy.clear();
    offsetX.assign(static_cast<std::size_t>(particles), 0.0);
    offsetY.assign(static_cast<std::size_t>(particles), 0.0);
  }
  void add(Index i, std::int32_t c, double x, double y) {
    particle.push_back(i);
    col.push_back(c);
    cx.push_back(x);
    cy.push_back(y);
  }
  void addOffset(Index i, double x, double y) {
    offsetX[static_cast<std::size_t>(i)] += x;
    offsetY[static_cast<std::size_t>(i)] += y;
  }
  [[nodiscard]] std::size_t size() const { return col.size(); }
};

}  // namespace fipsph

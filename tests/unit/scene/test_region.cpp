// Region::contains and Region::bounds, and the defaults derived from regions and walls.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/scene/scene_parser.hpp"
#include "tests/support/scenes.hpp"

using namespace fipsph;

namespace {

using testing::rectangle;
Region circle(Point c, double radius) {
  Region r;
  r.shape = Region::Shape::Circle;
  r.center = c;
  r.radius = radius;
  return r;
}
Region combine(Region::Shape shape, std::vector<Region> parts) {
  Region r;
  r.shape = shape;
  r.parts = std::move(parts);
  return r;
}

// Lattice points (i h, j h), |i|, |j| <= n, inside r.
long long count(const Region& r, double h, int n) {
  long long c = 0;
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) c += r.contains(i * h, j * h) ? 1 : 0;
  return c;
}

}  // namespace

TEST_CASE("scene: rectangles are half-open so that neighbours tile the lattice", "[scene]") {
  const Region below = rectangle({0, 0}, {1, 0.5});
  const Region above = rectangle({0, 0.5}, {1, 1});
  CHECK(below.contains(0.0, 0.0));
  CHECK_FALSE(below.contains(1.0, 0.2));
  CHECK_FALSE(below.contains(0.2, 0.5));
  CHECK(above.contains(0.2, 0.5));
  // A lattice through the shared edge y = 0.5 (spacing 0.1): each point in exactly one.
  const Region whole = rectangle({0, 0}, {1, 1});
  CHECK(count(below, 0.1, 12) + count(above, 0.1, 12) == count(whole, 0.1, 12));
  CHECK(count(whole, 0.1, 12) == 100);
}

TEST_CASE("scene: circles and unions and differences", "[scene]") {
  const Region disc = circle({0, 0}, 1.0);
  CHECK(disc.contains(0.99, 0.0));
  CHECK_FALSE(disc.contains(1.0, 0.0));
  const Region core = circle({0, 0}, 0.5);
  const Region annulus = combine(Region::Shape::Difference, {disc, core});
  CHECK(annulus.contains(0.5, 0.0));
  CHECK_FALSE(annulus.contains(0.49, 0.0));
  // Core and annulus tile the disc; the counts approach the areas (pi r^2 / h^2).
  const double h = 0.01;
  const long long nDisc = count(disc, h, 101);
  CHECK(count(core, h, 101) + count(annulus, h, 101) == nDisc);
  CHECK(double(nDisc) == Approx(std::numbers::pi / (h * h)).epsilon(2e-3));
  const Region both = combine(Region::Shape::Union, {circle({-1, 0}, 0.5), rectangle({0.5, 0.5}, {2, 1})});
  CHECK(both.contains(-1.2, 0.1));
  CHECK(both.contains(1.9, 0.9));
  CHECK_FALSE(both.contains(0.0, 0.0));
  // A difference of several parts removes each of them.
  const Region cut = combine(Region::Shape::Difference, {disc, core, rectangle({0.6, -0.1}, {1, 0.1})});
  CHECK_FALSE(cut.contains(0.7, 0.0));
  CHECK(cut.contains(-0.7, 0.0));
}

TEST_CASE("scene: region bounds", "[scene]") {
  Point lo, hi;
  circle({1, 2}, 0.5).bounds(lo, hi);
  CHECK((lo.x == 0.5 && lo.y == 1.5 && hi.x == 1.5 && hi.y == 2.5));
  combine(Region::Shape::Union, {circle({-1, 0}, 0.5), rectangle({0.5, 0.5}, {2, 1})}).bounds(lo, hi);
  CHECK((lo.x == -1.5 && lo.y == -0.5 && hi.x == 2 && hi.y == 1));
  combine(Region::Shape::Difference, {rectangle({0, 0}, {3, 1}), circle({0, 0}, 5)}).bounds(lo, hi);
  CHECK((lo.x == 0 && lo.y == 0 && hi.x == 3 && hi.y == 1));
}

TEST_CASE("scene: lattice origin and domain defaults", "[scene]") {
  const std::string fluids =
      "name: t\nresolution: 0.01\n"
      "fluids:\n  - {name: water, density: 1000, region: {rectangle: {min: [0, 0], max: [1, 0.5]}}}\n";
  SECTION("with a tank: half a spacing inside its corner; domain = box of fluid and wall particles + 10 %") {
    const Scene s = loadSceneFromText(
        fluids + "walls:\n  - {box: {min: [-0.2, 0], max: [1, 1]}, sides: [left, right, bottom]}\n", "t.yaml", {});
    CHECK(s.latticeOrigin.x == Approx(-0.195).epsilon(1e-12));
    CHECK(s.latticeOrigin.y == Approx(0.005).epsilon(1e-12));
    // 3 wall layers (ceil(2 h/d) = ceil(2.4)); outermost row centre 2.5 d outside the faces:
    // box x -0.225 .. 1.025, y -0.025 .. 1 (open top), grown by 10 %.
    CHECK(s.domainMin.x == Approx(-0.225 - 0.125).epsilon(1e-12));
    CHECK(s.domainMax.x == Approx(1.025 + 0.125).epsilon(1e-12));
    CHECK(s.domainMin.y == Approx(-0.025 - 0.1025).epsilon(1e-12));
    CHECK(s.domainMax.y == Approx(1.0 + 0.1025).epsilon(1e-12));
  }
  SECTION("without walls: (d/2, d/2); domain = fluid box + 10 %") {
    const Scene s = loadSceneFromText(fluids, "t.yaml", {});
    CHECK(s.latticeOrigin.x == Approx(0.005).epsilon(1e-12));
    CHECK(s.latticeOrigin.y == Approx(0.005).epsilon(1e-12));
    CHECK(s.domainMin.x == Approx(-0.1).epsilon(1e-12));
    CHECK(s.domainMax.x == Approx(1.1).epsilon(1e-12));
    CHECK(s.domainMin.y == Approx(-0.05).epsilon(1e-12));
    CHECK(s.domainMax.y == Approx(0.55).epsilon(1e-12));
  }
  SECTION("explicit values are kept") {
    const Scene s = loadSceneFromText(
        fluids + "lattice: {origin: [0, 0]}\ndomain: {min: [-1, -1], max: [2, 2]}\n", "t.yaml", {});
    CHECK((s.latticeOrigin.x == 0.0 && s.latticeOrigin.y == 0.0));
    CHECK((s.domainMin.x == -1.0 && s.domainMax.y == 2.0));
  }
}

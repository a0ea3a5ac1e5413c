// The Rayleigh-Taylor scenes of experiments/rayleigh_taylor parse, with and without the density
// ratio overrides their README gives, and put the interface where they say.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "core/scene/scene_parser.hpp"

using namespace fipsph;

namespace {

std::string scenePath(const std::string& file) {
  return std::string(FIPSPH_SOURCE_DIR) + "/experiments/rayleigh_taylor/" + file;
}

// Lattice points of fluid f (inside its region's bounds).
long long latticeCount(const Scene& s, std::size_t f) {
  Point lo, hi;
  s.fluids[f].region.bounds(lo, hi);
  long long n = 0;
  for (long long j = static_cast<long long>(std::floor((lo.y - s.latticeOrigin.y) / s.d));
       j <= static_cast<long long>(std::ceil((hi.y - s.latticeOrigin.y) / s.d)); ++j)
    for (long long i = static_cast<long long>(std::floor((lo.x - s.latticeOrigin.x) / s.d));
         i <= static_cast<long long>(std::ceil((hi.x - s.latticeOrigin.x) / s.d)); ++i)
      n += s.fluids[f].region.contains(s.latticeOrigin.x + double(i) * s.d,
                                       s.latticeOrigin.y + double(j) * s.d);
  return n;
}

}  // namespace

TEST_CASE("scene: the Rayleigh-Taylor scenes parse", "[scene]") {
  for (const char* file : {"closed.yaml", "open.yaml"}) {
    INFO(file);
    const Scene s = loadScene(scenePath(file));
    REQUIRE(s.fluids.size() == 2);
    CHECK(s.fluids[0].density / s.fluids[1].density == Approx(1.8));
    // The same kinematic viscosity nu = 1/420 m^2/s in both (Re = 420).
    CHECK(s.fluids[0].viscosity / s.fluids[0].density == Approx(1.0 / 420).epsilon(1e-6));
    CHECK(s.fluids[1].viscosity / s.fluids[1].density == Approx(1.0 / 420).epsilon(1e-6));
    CHECK(s.walls[0].top == (std::string(file) == "closed.yaml"));
    // The two regions tile the 50 x 100 lattice of the box; heavy above the interface.
    CHECK(latticeCount(s, 0) + latticeCount(s, 1) == 50 * 100);
    CHECK(s.fluids[0].region.contains(0.25, 0.87));   // interface at 0.85 where x = 0.25
    CHECK(s.fluids[1].region.contains(0.75, 1.13));   // and at 1.15 where x = 0.75
    CHECK(s.fluids[0].region.contains(0.25, 0.85 + 1e-9));
    CHECK(s.fluids[1].region.contains(0.25, 0.85 - 1e-9));
  }
}

TEST_CASE("scene: the Rayleigh-Taylor density ratio overrides", "[scene]") {
  const Scene s100 = loadScene(scenePath("open.yaml"),
                               {"fluids.0.density=1000", "fluids.0.viscosity=2.380952",
                                "fluids.1.density=100", "fluids.1.viscosity=0.2380952"});
  CHECK(s100.fluids[0].density / s100.fluids[1].density == 10.0);
  const Scene s1 = loadScene(scenePath("closed.yaml"),
                             {"fluids.0.density=1000", "fluids.0.viscosity=2.380952",
                              "fluids.1.density=1", "fluids.1.viscosity=0.002380952"});
  CHECK(s1.fluids[1].viscosity / s1.fluids[1].density == Approx(1.0 / 420).epsilon(1e-6));
}

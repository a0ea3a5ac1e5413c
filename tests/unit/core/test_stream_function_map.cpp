// lattice.stream_function: the lattice carried along the area-keeping flow (dpsi/dy, -dpsi/dx)
// for unit pseudo-time (core/scene/stream_function_map.hpp). Checked: a translation is exact,
// the flow keeps every area (where the one-step map x + u does not), points on a wall where psi
// is constant stay on it, the interface of the capillary wave's map follows its curve, and a psi
// that is not finite, or that carries fluid out of every region, is refused naming the field.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/particle_generation.hpp"
#include "core/scene/scene_parser.hpp"
#include "core/scene/stream_function_map.hpp"
#include "tests/unit/scene/scene_test_util.hpp"

using namespace fipsph;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kD = 0.025;  // [m]

// The capillary wave's map (experiments/capillary_wave/scene.yaml): the row y = 1 of the
// [0, 1] x [0, 2] box moves to y = 1 + a cos(pi x), a = 0.04 m, and psi = 0 on the box.
const Expression kWave("lattice.stream_function", "-0.04/pi*sin(pi*x)*sin(pi*y/2)", {"x", "y"});

// det of the Jacobian of `map` at (x, y), central differences of step e [m].
template <class Map>
double jacobian(Map map, double x, double y, double e) {
  const Point xp = map(x + e, y), xm = map(x - e, y), yp = map(x, y + e), ym = map(x, y - e);
  const double a = (xp.x - xm.x) / (2 * e), b = (yp.x - ym.x) / (2 * e);
  const double c = (xp.y - xm.y) / (2 * e), d = (yp.y - ym.y) / (2 * e);
  return a * d - b * c;
}

}  // namespace

TEST_CASE("stream function: psi = c y translates every point by (c, 0)", "[scene][generation]") {
  const Expression psi("lattice.stream_function", "0.3*y", {"x", "y"});
  for (double x : {-1.0, 0.0, 0.37})
    for (double y : {0.0, 0.5, 2.0}) {
      const Point p = carryAlongStreamFunction(psi, x, y, kD);
      CHECK(p.x == Approx(x + 0.3).margin(1e-9));
      CHECK(p.y == Approx(y).margin(1e-9));
    }
  const Point same = carryAlongStreamFunction(Expression(), 0.1, 0.2, kD);
  CHECK(same.x == 0.1);
  CHECK(same.y == 0.2);
}

TEST_CASE("stream function: the flow keeps areas, the one-step map does not", "[scene][generation]") {
  const auto flow = [](double x, double y) { return carryAlongStreamFunction(kWave, x, y, kD); };
  const auto oneStep = [](double x, double y) {
    const Point u = streamFunctionVelocity(kWave, x, y, kD);
    return Point{x + u.x, y + u.y};
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.05, 0.95), uy(0.05, 1.95);
  double flowWorst = 0.0, stepWorst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double x = ux(rng), y = uy(rng);
    flowWorst = std::max(flowWorst, std::abs(jacobian(flow, x, y, 1e-4) - 1.0));
    stepWorst = std::max(stepWorst, std::abs(jacobian(oneStep, x, y, 1e-4) - 1.0));
  }
  // The one-step map's area error is (a pi / 2)^2 (cos^2 - sin^2 terms) = 4e-3 at most, so a
  // test that only looked at positions could not tell the two apart.
  CHECK(stepWorst > 1e-3);
  CHECK(flowWorst < 1e-7);
}

TEST_CASE("stream function: points on the walls stay on them and the interface row follows its curve",
          "[scene][generation]") {
  for (double s : {0.0, 0.3, 0.5, 0.9, 1.0}) {
    CHECK(carryAlongStreamFunction(kWave, 0.0, 2.0 * s, kD).x == Approx(0.0).margin(1e-12));
    CHECK(carryAlongStreamFunction(kWave, 1.0, 2.0 * s, kD).x == Approx(1.0).margin(1e-12));
    CHECK(carryAlongStreamFunction(kWave, s, 0.0, kD).y == Approx(0.0).margin(1e-12));
    CHECK(carryAlongStreamFunction(kWave, s, 2.0, kD).y == Approx(2.0).margin(1e-12));
    // The row y = 1 lands on the curve y = 1 + a cos(pi x) up to the flow's second-order drift
    // (the point leaves y = 1, where u = 0, as it rises): 1.8e-5 m at most here.
    const Point p = carryAlongStreamFunction(kWave, s, 1.0, kD);
    CHECK(std::abs(p.y - (1.0 + 0.04 * std::cos(kPi * p.x))) < 0.002 * kD);
    CHECK(std::abs(p.x - s) < 0.02 * kD);
  }
}

TEST_CASE("generation: the carried lattice puts the interface on the curve, not on a staircase", "[scene][generation]") {
  const std::string scene =
      "name: t\nresolution: 0.025\n"
      "lattice: {stream_function: \"-0.04/pi*sin(pi*x)*sin(pi*y/2)\"}\n"
      "fluids:\n"
      "  - {name: heavy, density: 1000, region: {expression: \"y < 1 + 0.04*cos(pi*x)\", bounds: {min: [0, 0], max: [1, 2]}}}\n"
      "  - {name: light, density: 1, region: {expression: \"y >= 1 + 0.04*cos(pi*x)\", bounds: {min: [0, 0], max: [1, 2]}}}\n"
      "walls:\n  - {box: {min: [0, 0], max: [1, 2]}, sides: [left, right, bottom, top]}\n";
  const Scene s = loadSceneFromText(scene, "t.yaml", {});
  const Particles P = generateParticles(s, 2.4 * s.d);
  Index heavy = 0, light = 0;
  for (Index i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::Fluid) ++(P.phase[i] == 0 ? heavy : light);
  // Every heavy particle comes from a lattice point below y = 1 (the plain lattice gives each
  // column the points below 1 + 0.04 cos(pi x): up to 2 more or fewer).
  CHECK(heavy == 40 * 40);
  CHECK(light == 40 * 40);
  // The two rows next to the interface lie on the curve shifted by -d/2 and +d/2.
  double worst = 0.0;
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double curve = 1.0 + 0.04 * std::cos(kPi * P.x[i]);
    const double offset = P.y[i] - curve;
    if (std::abs(offset) >= kD) continue;
    worst = std::max(worst, std::abs(std::abs(offset) - 0.5 * kD));
    CHECK((offset < 0) == (P.phase[i] == 0));
  }
  CHECK(worst < 0.01 * kD);
  // Written back and read again, the field is the same; a scene without it does not write it.
  const std::string yaml = toYaml(s);
  CHECK(yaml.find("stream_function: \"-0.04/pi*sin(pi*x)*sin(pi*y/2)\"") != std::string::npos);
  CHECK(loadSceneFromText(yaml, "back.yaml", {}).latticeStreamFunction == s.latticeStreamFunction);
  const std::string plain = toYaml(loadSceneFromText(
      "name: t\nresolution: 0.1\nfluids:\n  - {name: w, density: 1000, region: {rectangle: {min: [0, 0], max: [1, 1]}}}\n",
      "t.yaml", {}));
  CHECK(plain.find("stream_function") == std::string::npos);
}

TEST_CASE("scene: a stream function that is not finite, does not compile or loses fluid is refused naming the field", "[scene]") {
  const std::string head = "name: t\nresolution: 0.1\n";
  const std::string water = "fluids:\n  - {name: water, density: 1000, region: {rectangle: {min: [0, 0], max: [1, 1]}}}\n";
  const std::string nan = test::errorText(head + "lattice: {stream_function: \"sqrt(x - 0.5)\"}\n" + water);
  INFO(nan);
  CHECK(nan.find("lattice.stream_function") != std::string::npos);
  CHECK(nan.find("evaluates to nan") != std::string::npos);
  // A single error, not a second one about a fluid with no particles.
  CHECK(nan.find("has no particles") == std::string::npos);
  test::expectIssue(head + "lattice: {stream_function: \"y <\"}\n" + water, 3, "lattice.stream_function", "\"y <\"",
                    "Unexpected end of expression");
  // A flow that carries fluid out of every region would drop particles without a word.
  test::expectIssue(head + "lattice: {stream_function: \"0.5*y\"}\n" +
                        "fluids:\n  - {name: water, density: 1000, region: {rectangle: {min: [0, 0], max: [1, 0.5]}}}\n",
                    3, "lattice.stream_function", "\"0.5*y\"",
                    "carries lattice point (0.55, 0.05) of fluid 'water' (fluids[0]) to (1.05, 0.05), which no fluid "
                    "region holds");
  test::expectIssue(head + "lattice: {stream_function: [1, 2]}\n" + water, 3, "lattice.stream_function", "",
                    "psi [m^2] as an expression in x, y [m]");
}

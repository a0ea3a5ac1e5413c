// Expressions in scenes: a region given by an inequality in x, y, an initial velocity given by
// two expressions; their errors, their round trip and their --set overrides.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/scene/expression.hpp"
#include "scene_compare.hpp"
#include "scene_test_util.hpp"

using namespace fipsph;
using test::errorText;
using test::expectIssue;

namespace {

// Lines 1-2.
const std::string kHead = "name: t\nresolution: 0.1\n";
// Line 4: one fluid whose region is `region`.
std::string fluidIn(const std::string& region) {
  return "fluids:\n  - {name: water, density: 1000, region: " + region + "}\n";
}
const std::string kBounds = "bounds: {min: [0, 0], max: [1, 1]}";
std::string expressionRegion(const std::string& text) {
  return "{expression: \"" + text + "\", " + kBounds + "}";
}
// Line 5 onwards: a valid fluid, then the initial velocity.
const std::string kWater = fluidIn("{rectangle: {min: [0, 0], max: [1, 1]}}");

// The sinusoidal interface y = 0.5 + 0.15 cos(2 pi x) on the lattice (0.05 + 0.1 i, 0.05 + 0.1 j).
bool below(double x, double y) { return y < 0.5 + 0.15 * std::cos(2.0 * std::numbers::pi * x); }

}  // namespace

TEST_CASE("scene: expressions evaluate and copy safely", "[scene]") {
  const Expression e("f", "x^2 + 2*y - pi + _pi", {"x", "y"});
  CHECK(e(3.0, 0.5) == Approx(10.0));
  CHECK(Expression("f", "pi", {"x", "y"})(0.0, 0.0) == std::numbers::pi);
  CHECK(Expression("f", "x > 0 && y < 1 || x < -5", {"x", "y"})(1.0, 0.5) == 1.0);
  CHECK(Expression("f", "x > 0 && y < 1 || x < -5", {"x", "y"})(1.0, 2.0) == 0.0);
  // A copy has its own variables: it evaluates on after the original is gone, and assigning
  // or moving keeps both sides working.
  auto original = std::make_unique<Expression>("f", "x - y", std::vector<std::string>{"x", "y"});
  Expression copy = *original;
  Expression assigned;
  CHECK(assigned.empty());
  CHECK(assigned(1.0, 2.0) == 0.0);
  assigned = copy;
  original.reset();
  CHECK(copy(5.0, 1.0) == 4.0);
  CHECK(assigned(1.0, 5.0) == -4.0);
  Expression moved = std::move(copy);
  CHECK(moved(2.0, 1.0) == 1.0);
  CHECK(moved == assigned);
  CHECK(moved.text() == "x - y");
  CHECK_THROWS_AS(Expression("f", "sqrt(x)", {"x", "y"}).finite(-1.0, 0.0), ExpressionValueError);
}

TEST_CASE("scene: a sinusoidal interface region holds the expected points", "[scene]") {
  const Scene s = loadSceneFromText(
      kHead + "fluids:\n"
              "  - {name: light, density: 1, region: {expression: \"y < 0.5 + 0.15*cos(2*pi*x)\", " + kBounds + "}}\n"
              "  - {name: heavy, density: 2, region: {expression: \"y >= 0.5 + 0.15*cos(2*pi*x)\", " + kBounds + "}}\n",
      "t.yaml", {});
  REQUIRE(s.fluids[0].region.shape == Region::Shape::Expression);
  // Origin (d/2, d/2): points in each column below the interface, counted by hand from
  // h(x) = 0.5 + 0.15 cos(2 pi x) at x = 0.05, 0.15, ..., 0.95.
  const int expectedPerColumn[10] = {6, 6, 5, 4, 4, 4, 4, 5, 6, 6};
  for (int i = 0; i < 10; ++i) {
    int n = 0;
    for (int j = 0; j < 10; ++j) {
      const double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
      INFO("x = " << x << ", y = " << y);
      CHECK(s.fluids[0].region.contains(x, y) == below(x, y));
      CHECK(s.fluids[1].region.contains(x, y) == !below(x, y));  // the two tile the box
      n += s.fluids[0].region.contains(x, y) ? 1 : 0;
    }
    CHECK(n == expectedPerColumn[i]);
  }
  // Outside the bounds nothing is inside, whatever the expression says there.
  CHECK_FALSE(s.fluids[0].region.contains(0.5, -0.05));
  CHECK_FALSE(s.fluids[0].region.contains(1.0, 0.05));  // max is excluded, as for rectangles
  Point lo, hi;
  s.fluids[0].region.bounds(lo, hi);
  CHECK((lo.x == 0.0 && lo.y == 0.0 && hi.x == 1.0 && hi.y == 1.0));
}

TEST_CASE("scene: expression syntax errors show where", "[scene]") {
  expectIssue(kHead + fluidIn(expressionRegion("y < * x")), 4, "fluids[0].region.expression",
              "\"y < * x\"",
              "must be an expression in x, y [m] (muParser syntax): Unexpected operator \"*\" found "
              "at position 4, marked: \"y < [*] x\"");
  expectIssue(kHead + fluidIn(expressionRegion("y < 0.5 +")), 4, "fluids[0].region.expression",
              "\"y < 0.5 +\"",
              "Unexpected end of expression at position 10, at the end of \"y < 0.5 +\"");
  expectIssue(kHead + fluidIn(expressionRegion("sin(x")), 4, "fluids[0].region.expression", "",
              "Missing parenthesis at position 6, at the end of \"sin(x\"");
  expectIssue(kHead + fluidIn(expressionRegion("y = 0.5")), 4, "fluids[0].region.expression", "",
              "'=' assigns a value in muParser at position 2, marked: \"y [=] 0.5\"; compare with ==");
  expectIssue(kHead + fluidIn(expressionRegion("")), 4, "fluids[0].region.expression", "",
              "the expression is empty");
  // Inside a difference the path names the part.
  expectIssue(kHead + fluidIn("{difference: [{rectangle: {min: [0, 0], max: [1, 1]}}, " +
                              expressionRegion("y <") + "]}"),
              4, "fluids[0].region.difference[1].expression", "", "Unexpected end of expression");
}

TEST_CASE("scene: unknown names in expressions", "[scene]") {
  expectIssue(kHead + fluidIn(expressionRegion("y < 0.5 + z")), 4, "fluids[0].region.expression",
              "\"y < 0.5 + z\"",
              "unknown variable 'z' at position 10, marked: \"y < 0.5 + [z]\"; the variables are x, "
              "y, the constants pi, _pi, _e");
  expectIssue(kHead + fluidIn(expressionRegion("y < cosh2(x)")), 4, "fluids[0].region.expression", "",
              "unknown function 'cosh2' at position 4, marked: \"y < [cosh2](x)\"; the functions are abs,");
}

TEST_CASE("scene: expression regions need bounds", "[scene]") {
  expectIssue(kHead + fluidIn("{expression: \"y < 0.5\"}"), 4, "fluids[0].region.bounds", "",
              "is missing (required: {min: [x, y], max: [x, y]}, the box the expression region lies in");
  expectIssue(kHead + fluidIn("{expression: \"y < 0.5\", bounds: {min: [0, 0], max: [0, 1]}}"), 4,
              "fluids[0].region.bounds", "", "min must be below max in both x and y");
  expectIssue(kHead + fluidIn("{expression: \"y < 0.5\", bounds: {min: [0, 0]}}"), 4,
              "fluids[0].region.bounds.max", "", "is missing");
  expectIssue(kHead + fluidIn("{rectangle: {min: [0, 0], max: [1, 1]}, " + kBounds + "}"), 4,
              "fluids[0].region.bounds", "", "is only used with expression");
  expectIssue(kHead + fluidIn("{expression: [y, 0.5], " + kBounds + "}"), 4,
              "fluids[0].region.expression", "[y, 0.5]", "must be an expression in x, y [m] as a string");
}

TEST_CASE("scene: expressions must be finite where evaluated", "[scene]") {
  // The lattice point (0.05, 0.05) is the first inside the bounds: log(x - 0.5) is NaN there.
  expectIssue(kHead + fluidIn(expressionRegion("log(x - 0.5)")), 4, "fluids[0].region.expression",
              "\"log(x - 0.5)\"",
              "evaluates to nan at x = 0.05, y = 0.05: must be finite at every lattice point inside "
              "its bounds");
  // Outside the bounds it is never evaluated.
  CHECK_NOTHROW(loadSceneFromText(kHead + fluidIn("{expression: \"log(x - 0.5)\", bounds: "
                                                  "{min: [0.5, 0], max: [1, 1]}}"),
                                  "ok.yaml", {}));
  // A comparison with NaN is false (IEEE 754), so log(x - 0.5) < 1 is merely outside there.
  CHECK_NOTHROW(loadSceneFromText(kHead + fluidIn(expressionRegion("log(x - 0.5) < 1")), "ok.yaml", {}));
  expectIssue(kHead + kWater + "initial_velocity:\n  type: expression\n  u: \"1/(x - 0.45)\"\n  v: 0\n",
              7, "initial_velocity.u", "\"1/(x - 0.45)\"",
              "evaluates to inf at x = 0.45, y = 0.05: must be a finite velocity [m/s] at every fluid "
              "particle");
}

TEST_CASE("scene: initial velocity expressions", "[scene]") {
  const Scene s = loadSceneFromText(
      kHead + kWater + "initial_velocity: {type: expression, u: \"0.01*sin(2*pi*x)\", v: -y}\n", "t.yaml", {});
  REQUIRE(s.initialVelocity.type == InitialVelocitySpec::Type::Expression);
  CHECK(s.initialVelocity.u(0.25, 0.0) == Approx(0.01));
  CHECK(s.initialVelocity.v(0.0, 0.3) == Approx(-0.3));
  expectIssue(kHead + kWater + "initial_velocity: {type: expression, u: \"0\"}\n", 5, "initial_velocity.v",
              "", "is missing (required: v [m/s] as an expression in x, y [m]");
  expectIssue(kHead + kWater + "initial_velocity: {type: expression, u: \"0\", v: \"y <\"}\n", 5,
              "initial_velocity.v", "\"y <\"", "Unexpected end of expression");
  expectIssue(kHead + kWater + "initial_velocity: {type: uniform, value: [0, 0], u: \"0\"}\n", 5,
              "initial_velocity.u", "\"0\"", "is only used with type: expression (this is type: uniform)");
}

TEST_CASE("scene: expressions round-trip through toYaml", "[scene]") {
  const Scene s = loadSceneFromText(
      kHead + "fluids:\n"
              "  - {name: heavy, density: 1000, region: {difference: [{expression: \"y >= 0.5 + 0.15*cos(2*pi*x)\", "
              "bounds: {min: [0, 0], max: [1, 1]}}, {circle: {center: [0.5, 0.8], radius: 0.1}}]}}\n"
              "  - {name: light, density: 1, region: {union: [{expression: 'y < 0.5 + 0.15*cos(2*pi*x)', "
              "bounds: {min: [0, 0], max: [1, 1]}}, {circle: {center: [0.5, 0.8], radius: 0.1}}]}}\n"
              "initial_velocity: {type: expression, u: \"0.1*(y - 0.5)\", v: \"-0.1*x\"}\n",
      "t.yaml", {});
  const std::string yaml = toYaml(s);
  INFO(yaml);
  CHECK(yaml.find("{difference: [{expression: \"y >= 0.5 + 0.15*cos(2*pi*x)\", bounds: {min: [0.0, 0.0], "
                  "max: [1.0, 1.0]}}") != std::string::npos);
  CHECK(yaml.find("  u: \"0.1*(y - 0.5)\"") != std::string::npos);
  const Scene back = loadSceneFromText(yaml, "resolved.yaml", {});
  CHECK(test::diffScenes(s, back) == "");
  const std::string again = toYaml(back);
  CHECK(again.substr(again.find('\n')) == yaml.substr(yaml.find('\n')));
}

TEST_CASE("scene: --set overrides reach expressions", "[scene]") {
  const std::string text = kHead + fluidIn(expressionRegion("y < 0.5")) +
                           "initial_velocity: {type: expression, u: \"0\", v: \"0\"}\n";
  const Scene s = loadSceneFromText(
      text, "t.yaml",
      {"fluids.0.region.expression=y < 0.25 + 0.01*cos(2*pi*x)", "fluids.0.region.bounds.max=[1, 0.5]",
       "initial_velocity.v=0.01*sin(pi*x)"});
  CHECK(s.fluids[0].region.expression.text() == "y < 0.25 + 0.01*cos(2*pi*x)");
  CHECK(s.fluids[0].region.max.y == 0.5);
  CHECK(s.initialVelocity.v(0.5, 0.0) == Approx(0.01));
  CHECK(errorText(text, {"fluids.0.region.expression=y < * x"})
            .find("--set fluids.0.region.expression=y < * x: must be an expression in x, y [m] "
                  "(muParser syntax): Unexpected operator \"*\" found at position 4") == 0);
  CHECK(errorText(text, {"initial_velocity.u=q"}).find("--set initial_velocity.u=q: must be an expression") == 0);
}

// Reading an expression field of the scene file (a region's `expression`, an initial velocity's
// `u` and `v`) into a compiled Expression, with the scene's error messages. Internal to
// core/scene.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/scene/expression.hpp"
#include "core/scene/yaml_reader.hpp"

namespace fipsph::scene_detail {

// Where each expression field was written (field path -> position), so that a value that is
// not finite at some lattice point (found later, by scene_checks) is reported at the field.
using ExpressionMarks = std::map<std::string, YAML::Mark>;

// The variables of every scene expression: the position (x, y) [m].
const std::vector<std::string>& positionVariables();

// Reads `key` of `m` as an expression in positionVariables(). `what` describes the field for
// a missing or non-string value ("u [m/s] as an expression in x, y [m], e.g. \"0\""). Returns
// true with `out` compiled (and its mark in `marks`), or logs one issue naming the field, the
// expression, what is wrong and where in it, and returns false.
bool readExpression(MapNode& m, const std::string& key, Expression& out, const std::string& what,
                    bool required, ExpressionMarks& marks);

}  // namespace fipsph::scene_detail

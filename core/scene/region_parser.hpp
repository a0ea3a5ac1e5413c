// Reading (and writing) a region (rectangle | circle | union | difference | expression) from the scene
// file; the grammar is in docs/scene-reference.md. Internal to core/scene.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/scene/expression_field.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/yaml_reader.hpp"

namespace fipsph::scene_detail {

// Parses the region at `path`; logs every issue and returns false if it is not usable. The
// position of every expression in it goes into `expressions`.
bool parseRegion(IssueLog& log, const YAML::Node& node, const std::string& path,
                 const YAML::Mark& where, Region& out, ExpressionMarks& expressions,
                 int depth = 0);

// The region as the scene file writes it, in flow style (reads back to the same region).
std::string regionYaml(const Region& r);

}  // namespace fipsph::scene_detail

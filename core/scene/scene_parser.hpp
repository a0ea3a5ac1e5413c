// Scene files: YAML (yaml-cpp) -> validated Scene, and back.
//
// The file format, every field with its unit, default and allowed range, the region grammar
// and the --set syntax are documented in docs/scene-reference.md. The parser collects every
// problem it can find in one pass and throws them together, each naming the file, line,
// column, the field as a dotted path, the offending value and what is allowed.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/scene.hpp"

namespace fipsph {

struct SceneIssue {
  std::string file;     // scene file (or source name) the issue is in
  int line = 0;         // 1-based; 0 when unknown (e.g. the value came from --set)
  int column = 0;       // 1-based; 0 when unknown
  std::string field;    // dotted path, e.g. "fluids[1].density"; empty for file-level issues
  std::string message;  // what is wrong and what is allowed
  std::string value;    // the offending value as written (empty when there is none)
  std::string fromOverride;  // the --set argument the value came from, if any

  // One line: "file:line:col: field 'path' = value: message" (parts that are unknown are
  // left out; a value from --set is located as "--set key=value").
  [[nodiscard]] std::string format() const;
};

class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<SceneIssue> issues);
  [[nodiscard]] const std::vector<SceneIssue>& issues() const { return issues_; }

 private:
  std::vector<SceneIssue> issues_;
};

// Reads and validates a scene file. `overrides` are "dotted.key=value" strings (from --set),
// applied to the YAML tree before validation. Throws SceneError listing every issue found.
Scene loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// The same, from text; `sourceName` names it in error messages and in Scene::sourceFile.
Scene loadSceneFromText(const std::string& text, const std::string& sourceName,
                        const std::vector<std::string>& overrides = {});

// The scene as resolved: every field with its default filled in, as YAML that
// loadSceneFromText parses back to an equal Scene (sourceFile aside).
std::string toYaml(const Scene& scene);

// The field tables of docs/scene-reference.md, generated from the field declarations
// (core/scene/scene_schema.cpp): {section, markdown table}, in the page's order. The page
// carries each between "<!-- generated: scene fields: SECTION -->" and
// "<!-- end generated: scene fields -->"; tests/unit/scene/test_scene_fields.cpp checks them.
std::vector<std::pair<std::string, std::string>> sceneFieldTables();

}  // namespace fipsph

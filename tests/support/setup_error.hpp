// What `fipsph validate`'s set-up check says about a scene text read as "t.yaml": the message
// of the std::invalid_argument it throws, or "(no error)".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "app/run/run.hpp"
#include "core/scene/scene_parser.hpp"

namespace fipsph::testing {

inline std::string setupError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)checkSceneSetup(loadSceneFromText(text, "t.yaml", overrides));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace fipsph::testing

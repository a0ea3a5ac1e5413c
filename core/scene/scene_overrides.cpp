// --set overrides (see scene_overrides.hpp).
#include "core/scene/scene_overrides.hpp"

#include <fmt/format.h>

namespace fipsph::scene_detail {

namespace {

// A --set value is read like a scene file, so it has a scene file's bound.
constexpr std::size_t kMaxOverrideBytes = 1u << 20;

bool allDigits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

// "fluids[0].density" and "fluids.0.density" -> {"fluids", "0", "density"}; false if a segment
// is empty or a bracket is malformed.
bool splitPath(const std::string& key, std::vector<std::string>& segments) {
  segments.clear();
  std::string seg;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    if (c == '.') {
      if (seg.empty() && !(i > 0 && key[i - 1] == ']')) return false;
      if (!seg.empty()) segments.push_back(seg);
      seg.clear();
    } else if (c == '[') {
      const std::size_t close = key.find(']', i);
      if (seg.empty() && segments.empty()) return false;
      if (close == std::string::npos) return false;
      if (!seg.empty()) segments.push_back(seg);
      seg.clear();
      const std::string index = key.substr(i + 1, close - i - 1);
      if (!isIndex(index)) return false;
      segments.push_back(index);
      i = close;
      if (i + 1 < key.size() && key[i + 1] != '.' && key[i + 1] != '[') return false;
    } else {
      seg += c;
    }
  }
  if (!seg.empty()) segments.push_back(seg);
  else if (key.empty() || key.back() == '.') return false;
  return !segments.empty();
}

YAML::Node parseValue(const std::string& text) {
  if (text.empty()) return YAML::Load("\"\"");  // "--set description=" sets an empty string
  return YAML::Load(text);
}

}  // namespace

std::vector<OverrideRecord> applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides,
                                           IssueLog& log) {
  std::vector<OverrideRecord> records;
  for (const std::string& arg : overrides) {
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos) {
      log.addOverrideIssue(arg, "expected key=value, e.g. --set time.end=0.5");
      continue;
    }
    const std::string key = arg.substr(0, eq);
    std::vector<std::string> segments;
    if (!splitPath(key, segments)) {
      log.addOverrideIssue(arg, fmt::format("malformed key '{}': expected names separated by "
                                            "'.', list entries by index (fluids.0.density)",
                                            key));
      continue;
    }
    if (arg.size() > kMaxOverrideBytes) {
      // (the issue shows the key only: echoing a megabyte helps nobody)
      log.addOverrideIssue(key + "=...", fmt::format("the value is {} bytes; a whole scene is at most {}",
                                                     arg.size() - eq - 1, kMaxOverrideBytes));
      continue;
    }
    YAML::Node value;
    try {
      value = parseValue(arg.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      log.addOverrideIssue(arg, "the value is not valid YAML: " + e.msg);
      continue;
    }

    YAML::Node cur;
    cur.reset(root);
    std::string path;          // canonical path of `cur`
    std::string recordPath;    // shallowest node created on the way (empty: none yet)
    bool failed = false;
    for (std::size_t s = 0; s < segments.size() && !failed; ++s) {
      const std::string& seg = segments[s];
      const bool last = s + 1 == segments.size();
      std::string childPath;
      if (cur.IsSequence()) {
        if (allDigits(seg) && !isIndex(seg)) {
          log.addOverrideIssue(arg, fmt::format("index {} is out of range: '{}' has {} entr{}", seg, path, cur.size(),
                                                cur.size() == 1 ? "y" : "ies"));
          failed = true;
          break;
        }
        if (!isIndex(seg)) {
          // a negative index ("fluids.-1") is meant as an index: replace it, do not insert one
          const bool negative = seg.size() > 1 && seg[0] == '-' && isIndex(seg.substr(1));
          std::string example;
          for (std::size_t k = 0; k < segments.size(); ++k) {
            if (k == s && !negative) example += ".0";
            example += (k == 0 ? "" : ".") + (k == s && negative ? std::string("0") : segments[k]);
          }
          log.addOverrideIssue(arg, fmt::format("'{}' is a list: select an entry by index{}, "
                                                "e.g. --set {}=...",
                                                path, negative ? " from 0 (negative indices are not read)" : "",
                                                example));
          failed = true;
          break;
        }
        const std::size_t index = std::stoul(seg);
        const std::size_t size = cur.size();
        childPath = path + "[" + seg + "]";
        if (index > size || (index == size && !last)) {
          log.addOverrideIssue(arg, fmt::format("index {} is out of range: '{}' has {} entr{}{}",
                                                index, path, size, size == 1 ? "y" : "ies",
                                                index == size ? " (to append one, set the whole "
                                                                "entry as a {...} map)"
                                                              : ""));
          failed = true;
          break;
        }
        if (last) {
          if (index == size) cur.push_back(value);
          else cur[index] = value;
          if (recordPath.empty()) recordPath = childPath;
          break;
        }
        YAML::Node child = cur[index];
        if (child.IsNull()) {
          cur[index] = YAML::Node(YAML::NodeType::Map);
          if (recordPath.empty()) recordPath = childPath;
        } else if (child.IsScalar()) {
          log.addOverrideIssue(arg, fmt::format("'{}' is a value, not a map: it has no '{}'",
                                                childPath, segments[s + 1]));
          failed = true;
          break;
        }
        YAML::Node next = cur[index];
        cur.reset(next);
      } else if (cur.IsMap()) {
        childPath = path.empty() ? seg : path + "." + seg;
        if (last) {
          cur[seg] = value;
          if (recordPath.empty()) recordPath = childPath;
          break;
        }
        const YAML::Node& constCur = cur;
        const YAML::Node existing = constCur[seg];
        if (!existing.IsDefined() || existing.IsNull()) {
          cur[seg] = YAML::Node(YAML::NodeType::Map);
          if (recordPath.empty()) recordPath = childPath;
        } else if (existing.IsScalar()) {
          log.addOverrideIssue(arg, fmt::format("'{}' is a value, not a map: it has no '{}'",
                                                childPath, segments[s + 1]));
          failed = true;
          break;
        }
        YAML::Node next = cur[seg];
        cur.reset(next);
      } else {
        log.addOverrideIssue(arg, fmt::format("'{}' is a value, not a map: it has no '{}'", path,
                                              seg));
        failed = true;
      }
      path = childPath;
    }
    if (!failed) records.push_back(OverrideRecord{recordPath, arg});
  }
  return records;
}

}  // namespace fipsph::scene_detail

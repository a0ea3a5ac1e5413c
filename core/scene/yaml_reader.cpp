// Typed, checked reading of a yaml-cpp tree (see yaml_reader.hpp).
#include "core/scene/yaml_reader.hpp"

#include <cstdint>
#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "solvers/closest_name.hpp"

namespace fipsph::scene_detail {

// ---------------------------------------------------------------------------- IssueLog

const OverrideRecord* IssueLog::overrideFor(const std::string& field) const {
  // The last override wins, as it was applied last.
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    const std::string& p = it->path;
    if (field == p) return &*it;
    if (field.size() > p.size() && field.compare(0, p.size(), p) == 0 &&
        (field[p.size()] == '.' || field[p.size()] == '['))
      return &*it;
  }
  return nullptr;
}

const OverrideRecord* IssueLog::overrideBelow(const std::string& field) const {
  if (field.empty()) return nullptr;
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    const std::string& p = it->path;
    if (p.size() > field.size() && p.compare(0, field.size(), field) == 0 &&
        (p[field.size()] == '.' || p[field.size()] == '['))
      return &*it;
  }
  return nullptr;
}

std::string IssueLog::where(const YAML::Mark& mark, const std::string& field) const {
  if (const OverrideRecord* own = overrideFor(field)) return "--set " + own->argument;
  if (mark.line < 0) return file_;
  return fmt::format("{}:{}:{}", file_, mark.line + 1, mark.column + 1);
}

void IssueLog::add(const YAML::Mark& mark, std::string field, std::string value,
                   std::string message) {
  add(mark, std::move(field), std::move(value), std::move(message), {});
}

void IssueLog::add(const YAML::Mark& mark, std::string field, std::string value,
                   std::string message, const std::vector<std::string>& related) {
  SceneIssue issue;
  issue.file = file_;
  const OverrideRecord* own = overrideFor(field);
  if (own != nullptr) {
    issue.fromOverride = own->argument;
  } else if (mark.line >= 0) {
    issue.line = mark.line + 1;
    issue.column = mark.column + 1;
  }
  // Overrides that changed part of this field, or a field the issue follows from, are named
  // too (a region that --set gave a second shape; a domain set on the command line).
  std::vector<const OverrideRecord*> named;
  std::vector<std::string> involved{field};
  involved.insert(involved.end(), related.begin(), related.end());
  for (const std::string& r : involved) {
    const OverrideRecord* o = r == field ? overrideBelow(r) : overrideFor(r);
    if (o == nullptr) o = overrideBelow(r);
    if (o == nullptr || o == own || std::find(named.begin(), named.end(), o) != named.end()) continue;
    named.push_back(o);
    message += fmt::format(" ({} is from --set {})", o->path, o->argument);
  }
  issue.field = std::move(field);
  issue.value = std::move(value);
  issue.message = std::move(message);
  issues_.push_back(std::move(issue));
}

void IssueLog::addOverrideIssue(const std::string& argument, std::string message) {
  SceneIssue issue;
  issue.file = file_;
  issue.fromOverride = argument;
  issue.message = std::move(message);
  issues_.push_back(std::move(issue));
}

// ---------------------------------------------------------------------------- rules

namespace {
std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", v);
}
}  // namespace

bool NumberRule::accepts(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v)) return allowInfinity && v > 0;
  if (loOpen ? !(v > lo) : !(v >= lo)) return false;
  if (hiOpen ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string NumberRule::describe() const {
  const bool hasLo = std::isfinite(lo);
  const bool hasHi = std::isfinite(hi);
  std::string s = allowInfinity ? "a number" : "a finite number";
  if (hasLo && hasHi)
    s += fmt::format(" in {}{}, {}{}", loOpen ? "(" : "[", num(lo), num(hi), hiOpen ? ")" : "]");
  else if (hasLo)
    s += fmt::format(" {} {}", loOpen ? ">" : ">=", num(lo));
  else if (hasHi)
    s += fmt::format(" {} {}", hiOpen ? "<" : "<=", num(hi));
  if (allowInfinity) s += " (or .inf)";
  s += fmt::format(" [{}]", unit);
  return s;
}

NumberRule anyFinite(const char* unit) {
  NumberRule r;
  r.unit = unit;
  return r;
}
NumberRule positive(const char* unit) { return interval(0.0, true, NumberRule{}.hi, true, unit); }
NumberRule nonNegative(const char* unit) {
  return interval(0.0, false, NumberRule{}.hi, true, unit);
}
NumberRule interval(double lo, bool loOpen, double hi, bool hiOpen, const char* unit) {
  NumberRule r;
  r.lo = lo;
  r.loOpen = loOpen;
  r.hi = hi;
  r.hiOpen = hiOpen;
  r.unit = unit;
  return r;
}

std::string IntegerRule::describe() const {
  std::string s = "an integer";
  const bool hasLo = lo != std::numeric_limits<long long>::min();
  const bool hasHi = hi != std::numeric_limits<long long>::max();
  if (hasLo && hasHi) s += fmt::format(" in [{}, {}]", lo, hi);
  else if (hasLo) s += fmt::format(" >= {}", lo);
  else if (hasHi) s += fmt::format(" <= {}", hi);
  if (allowInfinity) s += " (or .inf for no limit)";
  return s;
}

// ---------------------------------------------------------------------------- scalars

bool parseReal(const std::string& text, double& out) {
  std::string t = text;
  bool negative = false;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    negative = t[0] == '-';
    t.erase(0, 1);
  }
  if (t == ".inf" || t == ".Inf" || t == ".INF") {
    out = negative ? -std::numeric_limits<double>::infinity()
                   : std::numeric_limits<double>::infinity();
    return true;
  }
  if (t == ".nan" || t == ".NaN" || t == ".NAN") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  // YAML 1.2 core float: digits, one optional '.', optional exponent; no "inf", "nan", hex.
  if (t.empty() || t.find_first_not_of("0123456789.eE+-") != std::string::npos) return false;
  if (t[0] == '+' || t[0] == '-') return false;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return false;
  out = negative ? -v : v;
  return true;
}

bool parseInteger(const std::string& text, long long& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return false;
  long long v = 0;
  const auto [p, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || p != end) return false;
  out = v;
  return true;
}

bool parseBool(const std::string& text, bool& out) {
  if (text == "true" || text == "True" || text == "TRUE") {
    out = true;
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE") {
    out = false;
    return true;
  }
  return false;
}

bool isPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

std::string displayValue(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(nothing)";
  std::string s;
  if (node.IsScalar()) {
    s = node.Tag() == "!" ? "\"" + node.Scalar() + "\"" : node.Scalar();
  } else {
    YAML::Emitter e;
    e << YAML::Flow << node;
    s = e.c_str();
  }
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  return closestName(word, candidates);
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

YAML::Mark markOr(const YAML::Node& node, const YAML::Mark& fallback) {
  if (!node.IsDefined() || node.IsNull()) return fallback;
  return node.Mark();
}

// ---------------------------------------------------------------------------- typed reads

bool readReal(IssueLog& log, const YAML::Node& node, const std::string& path,
              const YAML::Mark& where, double& out, const NumberRule& rule) {
  double v = 0.0;
  if (!isPlainScalar(node) || !parseReal(node.Scalar(), v)) {
    log.add(markOr(node, where), path, displayValue(node), "must be " + rule.describe());
    return false;
  }
  if (!rule.accepts(v)) {
    log.add(markOr(node, where), path, node.Scalar(), "must be " + rule.describe());
    return false;
  }
  out = v;
  return true;
}

bool readPoint(IssueLog& log, const YAML::Node& node, const std::string& path,
               const YAML::Mark& where, Point& out, const char* unit) {
  if (!node.IsSequence() || node.size() != 2) {
    log.add(markOr(node, where), path, displayValue(node),
            fmt::format("must be a point [x, y] of two finite numbers [{}]", unit));
    return false;
  }
  Point p;
  bool ok = readReal(log, node[0], path + "[0]", markOr(node, where), p.x, anyFinite(unit));
  ok = readReal(log, node[1], path + "[1]", markOr(node, where), p.y, anyFinite(unit)) && ok;
  if (ok) out = p;
  return ok;
}

namespace {
// Well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF): strings go
// into the manifest and the VTU files, whose readers reject anything else.
bool isUtf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) { ++i; continue; }
    if ((c >> 5) == 0x6) { n = 1; cp = c & 0x1f; }
    else if ((c >> 4) == 0xe) { n = 2; cp = c & 0x0f; }
    else if ((c >> 3) == 0x1e) { n = 3; cp = c & 0x07; }
    else return false;
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 0x2) return false;
      cp = (cp << 6) | (d & 0x3f);
    }
    const std::uint32_t least[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n + 1;
  }
  return true;
}
}  // namespace

bool readString(IssueLog& log, const YAML::Node& node, const std::string& path,
                const YAML::Mark& where, std::string& out) {
  if (!node.IsScalar()) {
    log.add(markOr(node, where), path, displayValue(node), "must be a string");
    return false;
  }
  if (!isUtf8(node.Scalar())) {
    log.add(markOr(node, where), path, "", "is not valid UTF-8 text (save the scene file as UTF-8)");
    return false;
  }
  out = node.Scalar();
  return true;
}

namespace {
// YAML value -> ParamValue: quoted scalars stay strings; plain ones become bool, long long or
// double when they read as one; maps nest.
bool readParamValue(IssueLog& log, const YAML::Node& node, const std::string& path,
                    const YAML::Mark& where, ParamValue& out) {
  if (node.IsMap()) {
    ParamList list;
    if (!readParams(log, node, path, where, list)) return false;
    out.value = std::move(list);
    return true;
  }
  if (!node.IsScalar()) {
    log.add(markOr(node, where), path, displayValue(node),
            "must be a bool, integer, number, string or a nested map (lists and empty values "
            "are not passed through)");
    return false;
  }
  const std::string& text = node.Scalar();
  if (isPlainScalar(node)) {
    bool b = false;
    long long i = 0;
    double d = 0.0;
    if (parseBool(text, b)) {
      out.value = b;
      return true;
    }
    if (parseInteger(text, i)) {
      out.value = i;
      return true;
    }
    if (parseReal(text, d)) {
      if (std::isnan(d)) {
        log.add(node.Mark(), path, text, "must not be NaN");
        return false;
      }
      out.value = d;
      return true;
    }
  }
  out.value = text;
  return true;
}
}  // namespace

bool readParams(IssueLog& log, const YAML::Node& node, const std::string& path,
                const YAML::Mark& where, ParamList& out) {
  if (!node.IsDefined() || node.IsNull()) {
    out = ParamList{};
    return true;
  }
  if (!node.IsMap()) {
    log.add(markOr(node, where), path, displayValue(node),
            "must be a map of parameter names to values");
    return false;
  }
  ParamList list;
  bool ok = true;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) {
      log.add(it->first.Mark(), path, displayValue(it->first), "parameter names must be strings");
      ok = false;
      continue;
    }
    const std::string key = it->first.Scalar();
    const std::string childPath = path + "." + key;
    if (list.find(key) != nullptr) {
      log.add(it->first.Mark(), childPath, "", "duplicate parameter name");
      ok = false;
      continue;
    }
    ParamValue value;
    if (readParamValue(log, it->second, childPath, it->first.Mark(), value))
      list.entries.push_back(ParamEntry{key, std::move(value), log.where(it->second.Mark(), childPath)});
    else
      ok = false;
  }
  if (ok) out = std::move(list);
  return ok;
}

// ---------------------------------------------------------------------------- MapNode

MapNode::MapNode(IssueLog& log, const YAML::Node& node, std::string path, const YAML::Mark& where)
    : log_(log), path_(std::move(path)), mark_(markOr(node, where)) {
  if (!node.IsDefined() || node.IsNull()) {
    ok_ = true;
    return;
  }
  if (!node.IsMap()) {
    log_.add(mark_, path_, displayValue(node), "must be a map (key: value pairs)");
    return;
  }
  ok_ = true;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) {
      log_.add(it->first.Mark(), path_, displayValue(it->first), "keys must be plain names");
      continue;
    }
    const std::string key = it->first.Scalar();
    if (const Entry* first = find(key)) {
      log_.add(it->first.Mark(), childPath(key), "",
               fmt::format("duplicate key (first given at line {})", first->keyMark.line + 1));
      continue;
    }
    entries_.push_back(Entry{key, it->second, it->first.Mark(), false});
  }
}

std::string MapNode::childPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

MapNode::Entry* MapNode::find(const std::string& key) {
  for (auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}
const MapNode::Entry* MapNode::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

bool MapNode::has(const std::string& key) {
  const YAML::Node n = get(key);
  return n.IsDefined() && !n.IsNull();
}

bool MapNode::present(const std::string& key) {
  get(key);
  return find(key) != nullptr;
}

YAML::Node MapNode::get(const std::string& key) {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
  if (Entry* e = find(key)) {
    e->known = true;
    return e->value;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Mark MapNode::markOf(const std::string& key) const {
  if (const Entry* e = find(key)) return markOr(e->value, e->keyMark);
  return mark_;
}

void MapNode::requiredMissing(const std::string& key, const std::string& what) {
  const Entry* e = find(key);
  log_.add(e ? e->keyMark : mark_, childPath(key), "",
           fmt::format("{} (required: {})", e ? "has no value" : "is missing", what));
}

bool MapNode::real(const std::string& key, double& out, const NumberRule& rule, bool required) {
  if (!has(key)) {
    // Absent and optional: keep the default. Absent and required, or "key:" with no value:
    // an issue.
    if (required || find(key)) requiredMissing(key, rule.describe());
    return !required && !find(key);
  }
  return readReal(log_, get(key), childPath(key), markOf(key), out, rule);
}

bool MapNode::integer(const std::string& key, std::int64_t& out, const IntegerRule& rule,
                      bool required) {
  if (!has(key)) {
    if (required || find(key)) requiredMissing(key, rule.describe());
    return !required && !find(key);
  }
  const YAML::Node node = get(key);
  long long v = 0;
  double inf = 0.0;
  if (rule.allowInfinity && isPlainScalar(node) && parseReal(node.Scalar(), inf) &&
      std::isinf(inf) && inf > 0) {
    out = std::numeric_limits<std::int64_t>::max();
    return true;
  }
  if (!isPlainScalar(node) || !parseInteger(node.Scalar(), v) || v < rule.lo || v > rule.hi) {
    log_.add(markOf(key), childPath(key), displayValue(node), "must be " + rule.describe());
    return false;
  }
  out = v;
  return true;
}

bool MapNode::integer(const std::string& key, int& out, const IntegerRule& rule, bool required) {
  std::int64_t v = out;
  if (!integer(key, v, rule, required)) return false;
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    log_.add(markOf(key), childPath(key), displayValue(get(key)),
             fmt::format("must be {} that fits in 32 bits", rule.describe()));
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool MapNode::boolean(const std::string& key, bool& out) {
  if (!has(key)) {
    if (find(key)) requiredMissing(key, "true or false");
    return !find(key);
  }
  const YAML::Node node = get(key);
  bool v = false;
  if (!isPlainScalar(node) || !parseBool(node.Scalar(), v)) {
    log_.add(markOf(key), childPath(key), displayValue(node), "must be true or false");
    return false;
  }
  out = v;
  return true;
}

bool MapNode::string(const std::string& key, std::string& out, bool required) {
  if (!has(key)) {
    if (required || find(key)) requiredMissing(key, "a string");
    return !required && !find(key);
  }
  return readString(log_, get(key), childPath(key), markOf(key), out);
}

bool MapNode::point(const std::string& key, Point& out, const char* unit, bool required) {
  if (!has(key)) {
    const std::string what = fmt::format("a point [x, y] [{}]", unit);
    if (required || find(key)) requiredMissing(key, what);
    return !required && !find(key);
  }
  return readPoint(log_, get(key), childPath(key), markOf(key), out, unit);
}

bool MapNode::params(const std::string& key, ParamList& out) {
  return readParams(log_, get(key), childPath(key), markOf(key), out);
}

void MapNode::finish() {
  for (const auto& e : entries_) {
    if (e.known) continue;
    std::string message = "unknown key '" + e.key + "'";
    if (const std::string near = closestMatch(e.key, asked_); !near.empty())
      message += " (did you mean '" + near + "'?)";
    else if (!asked_.empty())
      message += " (allowed here: " + joinNames(asked_) + ")";
    else
      message += " (no keys are allowed here)";
    log_.add(e.keyMark, childPath(e.key), "", message);
  }
}

}  // namespace fipsph::scene_detail

// Expression fields of the scene file (see expression_field.hpp).
#include "core/scene/expression_field.hpp"

#include <fmt/format.h>

namespace fipsph::scene_detail {

namespace {

// The text with the part an error is at in brackets ("y < [*] x"); muParser uses no brackets,
// so they cannot be mistaken for part of the expression. A long text is shown as the 30
// characters either side ("..." where it is cut): an expression may be as long as a scene.
std::string marked(const std::string& text, int position, const std::string& token) {
  constexpr std::size_t kContext = 30;
  const auto at = static_cast<std::size_t>(position);
  const auto cut = [&](std::size_t from, std::size_t to) {
    return std::string(from > 0 ? "..." : "") + text.substr(from, to - from) + (to < text.size() ? "..." : "");
  };
  if (at >= text.size()) return fmt::format("at the end of \"{}\"", cut(text.size() > 2 * kContext ? text.size() - 2 * kContext : 0, text.size()));
  std::size_t length = 1;
  if (!token.empty() && text.compare(at, token.size(), token) == 0) length = std::min<std::size_t>(token.size(), kContext);
  const std::size_t from = at > kContext ? at - kContext : 0, to = std::min(text.size(), at + length + kContext);
  return fmt::format("marked: \"{}{}[{}]{}{}\"", from > 0 ? "..." : "", text.substr(from, at - from),
                     text.substr(at, length), text.substr(at + length, to - at - length), to < text.size() ? "..." : "");
}

}  // namespace

const std::vector<std::string>& positionVariables() {
  static const std::vector<std::string> names = {"x", "y"};
  return names;
}

bool readExpression(MapNode& m, const std::string& key, Expression& out, const std::string& what,
                    bool required, ExpressionMarks& marks) {
  if (!m.has(key)) {
    if (required || m.present(key)) m.requiredMissing(key, what);
    return !required && !m.present(key);
  }
  const YAML::Node node = m.get(key);
  const std::string path = m.childPath(key);
  if (!node.IsScalar()) {
    m.log().add(m.markOf(key), path, displayValue(node), "must be " + what);
    return false;
  }
  const std::string& text = node.Scalar();
  try {
    out = Expression(path, text, positionVariables());
  } catch (const ExpressionError& e) {
    std::string message = "must be an expression in x, y [m] (muParser syntax): " + e.reason();
    if (e.position() >= 0) {
      if (e.reason().find("position") == std::string::npos)
        message += fmt::format(" at position {}", e.position());
      message += ", " + marked(text, e.position(), e.token());
    }
    if (!e.hint().empty()) message += "; " + e.hint();
    m.log().add(m.markOf(key), path, displayValue(node), message);
    return false;
  }
  marks[path] = m.markOf(key);
  return true;
}

}  // namespace fipsph::scene_detail

// Expressions through muParser (see expression.hpp).
//
// muParser accepts more than a scene should, and says less than a scene error needs: an
// undefined name is only an "unexpected token", an unknown function an "unexpected
// parenthesis", and `y = 0.5` assigns to y instead of comparing. Those three are caught here
// and named, so that the scene error says what was written wrong.
#include "core/scene/expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <muParser.h>

namespace fipsph {

// ---------------------------------------------------------------------------- errors

namespace {
std::string describeError(const std::string& reason, int position, const std::string& hint) {
  std::string s = reason;
  if (position >= 0 && reason.find("position") == std::string::npos)
    s += fmt::format(" at position {}", position);
  if (!hint.empty()) s += "; " + hint;
  return s;
}
}  // namespace

ExpressionError::ExpressionError(std::string reason, int position, std::string token,
                                 std::string hint)
    : std::runtime_error(describeError(reason, position, hint)),
      reason_(std::move(reason)),
      position_(position),
      token_(std::move(token)),
      hint_(std::move(hint)) {}

namespace {
// "nan", "inf", "-inf" (fmt writes "-nan" for a NaN with its sign bit set, which means nothing).
std::string number(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

std::string describePoint(const std::vector<std::string>& variables,
                          const std::vector<double>& values) {
  std::string out;
  for (std::size_t k = 0; k < variables.size() && k < values.size(); ++k)
    out += fmt::format("{}{} = {:.6g}", out.empty() ? "" : ", ", variables[k], values[k]);
  return out;
}
}  // namespace

// An expression as an error message quotes it: at most 60 characters of it (an expression may
// be as long as a scene file).
std::string quotedExcerpt(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

ExpressionValueError::ExpressionValueError(const std::string& name, const std::string& text,
                                           const std::vector<std::string>& variables,
                                           std::vector<double> values, double result)
    : std::invalid_argument(fmt::format(
          "{}{}\"{}\" evaluates to {} at {}: an expression must be finite wherever it is evaluated",
          name, name.empty() ? "" : " = ", quotedExcerpt(text), number(result), describePoint(variables, values))),
      name_(name),
      text_(text),
      values_(std::move(values)),
      result_(result),
      where_(describePoint(variables, values_)) {}

// ---------------------------------------------------------------------------- compiling

struct Expression::Compiled {
  // muParser reads the variables from these addresses: the vector is sized once and the
  // whole object lives on the heap, so they never move.
  std::vector<double> values;
  mu::Parser parser;
};

namespace {

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Position of `name` as a whole identifier in `text`, or -1.
int findIdentifier(const std::string& text, const std::string& name) {
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool startOk = at == 0 || !isNameChar(text[at - 1]);
    const bool endOk = at + name.size() >= text.size() || !isNameChar(text[at + name.size()]);
    if (startOk && endOk) return static_cast<int>(at);
  }
  return -1;
}

// Position of a lone `=` (muParser's assignment), or -1; ==, <=, >= and != compare.
int findAssignment(const std::string& text) {
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] != '=') continue;
    if (k + 1 < text.size() && text[k + 1] == '=') {
      ++k;  // "==": skip both
      continue;
    }
    const char before = k > 0 ? text[k - 1] : ' ';
    if (before != '<' && before != '>' && before != '!') return static_cast<int>(k);
  }
  return -1;
}

// The identifier that ends just before `position` (spaces skipped), and where it starts.
std::string identifierBefore(const std::string& text, int position, int& start) {
  int end = std::min(position, static_cast<int>(text.size()));
  while (end > 0 && text[static_cast<std::size_t>(end - 1)] == ' ') --end;
  start = end;
  while (start > 0 && isNameChar(text[static_cast<std::size_t>(start - 1)])) --start;
  if (start == end || std::isdigit(static_cast<unsigned char>(text[static_cast<std::size_t>(start)])))
    return "";
  return text.substr(static_cast<std::size_t>(start), static_cast<std::size_t>(end - start));
}

std::string withoutFinalStop(std::string s) {
  while (!s.empty() && (s.back() == '.' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// muParser's error as an ExpressionError; an "unexpected parenthesis" after a name that is not
// a function is an unknown function.
ExpressionError translate(const mu::Parser& parser, const std::string& text,
                          const mu::Parser::exception_type& e) {
  const int position = e.GetPos();
  if (e.GetCode() == mu::ecUNEXPECTED_PARENS && position >= 0) {
    int start = 0;
    const std::string name = identifierBefore(text, position, start);
    const auto& functions = parser.GetFunDef();
    if (!name.empty() && functions.find(name) == functions.end() &&
        parser.GetVar().find(name) == parser.GetVar().end()) {
      std::vector<std::string> known;
      for (const auto& f : functions) known.push_back(f.first);
      return ExpressionError(fmt::format("unknown function '{}'", name), start, name,
                             "the functions are " + join(known));
    }
  }
  return ExpressionError(withoutFinalStop(e.GetMsg()), position, e.GetToken());
}

}  // namespace

const std::vector<std::string>& Expression::constants() {
  static const std::vector<std::string> names = {"pi", "_pi", "_e"};
  return names;
}

std::unique_ptr<Expression::Compiled> Expression::prepare(const std::vector<std::string>& variables) {
  auto c = std::make_unique<Compiled>();
  c->values.assign(variables.size(), 0.0);
  for (std::size_t k = 0; k < variables.size(); ++k)
    c->parser.DefineVar(variables[k], &c->values[k]);
  c->parser.DefineConst("pi", std::numbers::pi);
  return c;
}

Expression::Expression() = default;

Expression::Expression(std::string name, std::string text, std::vector<std::string> variables)
    : name_(std::move(name)), text_(std::move(text)), variables_(std::move(variables)) {
  if (text_.find_first_not_of(" \t") == std::string::npos)
    throw ExpressionError("the expression is empty", -1, "");
  if (const int at = findAssignment(text_); at >= 0)
    throw ExpressionError("'=' assigns a value in muParser", at, "=",
                          "compare with == (or <, >, <=, >=, !=)");
  std::unique_ptr<Compiled> c = prepare(variables_);
  try {
    c->parser.SetExpr(text_);
    // Parses with undefined names collected instead of rejected, so that an unknown variable
    // is reported by name rather than as an unexpected token.
    const mu::varmap_type used = c->parser.GetUsedVar();
    for (const auto& entry : used) {
      const std::string& var = entry.first;
      if (std::find(variables_.begin(), variables_.end(), var) != variables_.end()) continue;
      throw ExpressionError(fmt::format("unknown variable '{}'", var),
                            findIdentifier(text_, var), var,
                            fmt::format("the variables are {}, the constants {}",
                                        join(variables_), join(constants())));
    }
    (void)c->parser.Eval();  // builds the bytecode: whatever muParser finds only then is reported here
  } catch (const mu::Parser::exception_type& e) {
    throw translate(c->parser, text_, e);
  }
  compiled_ = std::move(c);
}

Expression::Expression(const Expression& other)
    : name_(other.name_), text_(other.text_), variables_(other.variables_) {
  if (other.compiled_) {
    compiled_ = prepare(variables_);
    compiled_->parser.SetExpr(text_);  // checked when `other` was compiled
  }
}

Expression& Expression::operator=(const Expression& other) {
  if (this != &other) {
    Expression copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

// ---------------------------------------------------------------------------- evaluating

double Expression::operator()(std::span<const double> values) const {
  if (!compiled_) return 0.0;
  if (values.size() != compiled_->values.size())
    throw std::invalid_argument(fmt::format("{}: \"{}\" takes {} values ({}), not {}", name_, quotedExcerpt(text_),
                                            compiled_->values.size(), join(variables_),
                                            values.size()));
  std::copy(values.begin(), values.end(), compiled_->values.begin());
  try {
    return compiled_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw translate(compiled_->parser, text_, e);
  }
}

double Expression::operator()(double x, double y) const {
  const double values[2] = {x, y};
  return (*this)(std::span<const double>(values, 2));
}

double Expression::finite(double x, double y) const {
  const double v = (*this)(x, y);
  if (!std::isfinite(v)) throw ExpressionValueError(name_, text_, variables_, {x, y}, v);
  return v;
}

}  // namespace fipsph

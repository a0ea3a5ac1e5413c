// An arithmetic expression of named variables, written in a scene file ("y < 0.5 + 0.01*cos(2*pi*x)")
// and compiled once by muParser (Debian's libmuparser, the expression parser deal.II uses).
//
// Expressions are evaluated once per generated particle (a region membership, an initial
// velocity), never in the time loop, so muParser's bytecode interpreter is fast enough and no
// expression ever costs anything during a run. muParser stays behind this header: nothing that
// includes scene.hpp sees <muParser.h>.
#pragma once

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace fipsph {

// The text does not compile: a syntax error, an unknown variable or function, an assignment.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(std::string reason, int position, std::string token, std::string hint = "");
  // What is wrong, e.g. `Unexpected operator "*" found at position 4` or `unknown variable 'z'`.
  [[nodiscard]] const std::string& reason() const { return reason_; }
  // What is allowed instead, e.g. "the variables are x, y; the constants pi, _pi, _e"; may be empty.
  [[nodiscard]] const std::string& hint() const { return hint_; }
  // 0-based character index in the text the error is at; -1 when it is not at one place.
  [[nodiscard]] int position() const { return position_; }
  // The offending token as written at `position` ("*", "z", "foo"); may be empty.
  [[nodiscard]] const std::string& token() const { return token_; }

 private:
  std::string reason_;
  int position_;
  std::string token_;
  std::string hint_;
};

// An evaluation gave NaN or an infinity (sqrt(x) at x < 0, 1/x at x = 0).
class ExpressionValueError : public std::invalid_argument {
 public:
  ExpressionValueError(const std::string& name, const std::string& text,
                       const std::vector<std::string>& variables, std::vector<double> values,
                       double result);
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] const std::vector<double>& values() const { return values_; }  // where
  [[nodiscard]] double result() const { return result_; }
  // "x = -0.5, y = 0.25"
  [[nodiscard]] const std::string& where() const { return where_; }

 private:
  std::string name_;
  std::string text_;
  std::vector<double> values_;
  double result_;
  std::string where_;
};

class Expression {
 public:
  // The names every expression may use besides its variables: pi (the same as muParser's own
  // _pi), _pi and _e.
  static const std::vector<std::string>& constants();

  // No expression: text() is empty and every evaluation gives 0.
  Expression();
  // Compiles `text` in `variables` (evaluated in that order). `name` says where the expression
  // comes from ("fluids[0].region.expression") for evaluation errors. Throws ExpressionError.
  Expression(std::string name, std::string text, std::vector<std::string> variables);

  // muParser binds the addresses of the variables into its bytecode, so a copy compiles its
  // own parser over its own variables rather than sharing (or dangling on) the original's.
  Expression(const Expression& other);
  Expression& operator=(const Expression& other);
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  ~Expression();

  [[nodiscard]] bool empty() const { return compiled_ == nullptr; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] const std::vector<std::string>& variables() const { return variables_; }

  // The value at `values` (one per variable, in the order of variables()); NaN and infinities
  // are returned as they are. Not thread-safe: one Expression evaluated from two threads at
  // once races on its variables (copies are independent).
  [[nodiscard]] double operator()(std::span<const double> values) const;
  [[nodiscard]] double operator()(double x, double y) const;  // two variables
  // The same, but throws ExpressionValueError unless the value is finite.
  [[nodiscard]] double finite(double x, double y) const;

  // Same text in the same variables (the name is only a label).
  friend bool operator==(const Expression& a, const Expression& b) {
    return a.text_ == b.text_ && a.variables_ == b.variables_;
  }

 private:
  struct Compiled;
  // A parser over its own variables (and pi), with no expression set yet.
  static std::unique_ptr<Compiled> prepare(const std::vector<std::string>& variables);
  std::string name_;
  std::string text_;
  std::vector<std::string> variables_;
  std::unique_ptr<Compiled> compiled_;
};

}  // namespace fipsph

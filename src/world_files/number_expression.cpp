#include "number_expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace swarmbox {
namespace {

// Thrown inside the parser only; evaluate_number_expression turns it into a result.
struct ParseError {
  std::size_t at;
  std::string problem;
};

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  double whole() {
    const double value = sum();
    skip_spaces();
    if (pos_ < text_.size())
      throw ParseError{pos_, "unexpected '" + std::string(1, text_[pos_]) + "' after a complete number"};
    return value;
  }

 private:
  // nesting deeper than this is no one's number, and would only grow the stack (fuzzed input)
  static constexpr int kMaxDepth = 64;

  void skip_spaces() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }

  bool accept(char c) {
    skip_spaces();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  // sum := product (('+' | '-') product)*
  double sum() {
    double value = product();
    for (;;) {
      if (accept('+'))
        value += operand('+');
      else if (accept('-'))
        value -= operand('-');
      else
        return value;
    }
  }

  // product := unary (('*' | '/') unary)*
  double product() {
    double value = unary();
    for (;;) {
      if (accept('*'))
        value *= operand('*');
      else if (accept('/'))
        value /= operand('/');
      else
        return value;
    }
  }

  // the right-hand side of an operator, with an error naming the operator when it is missing
  double operand(char op) {
    skip_spaces();
    if (pos_ >= text_.size() || !starts_operand(text_[pos_]))
      throw ParseError{pos_, "expected a number or pi after '" + std::string(1, op) + "'"};
    return op == '+' || op == '-' ? product() : unary();
  }

  static bool starts_operand(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || std::isalpha(static_cast<unsigned char>(c)) || c == '.' ||
           c == '(' || c == '+' || c == '-';
  }

  // unary := ('+' | '-') unary | primary
  double unary() {
    if (++depth_ > kMaxDepth) throw ParseError{pos_, "nested too deeply"};
    double value;
    if (accept('-'))
      value = -operand('-');
    else if (accept('+'))
      value = operand('+');
    else
      value = primary();
    --depth_;
    return value;
  }

  // primary := number | 'pi' | '(' sum ')'
  double primary() {
    skip_spaces();
    if (pos_ >= text_.size()) throw ParseError{pos_, "expected a number or pi"};
    const std::size_t start = pos_;
    const char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      const double value = sum();
      if (!accept(')'))
        throw ParseError{pos_, "expected ')' to close the '(' at character " + std::to_string(start + 1)};
      return value;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        ++pos_;
      const std::string name = text_.substr(start, pos_ - start);
      if (name == "pi") return std::numbers::pi;
      throw ParseError{start, "unknown name '" + name + "' (a number may use pi, + - * / and parentheses)"};
    }
    return number();
  }

  // digits [. digits] [e [+-] digits], at least one digit before the exponent
  double number() {
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t from = pos_;
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      return pos_ - from;
    };
    std::size_t mantissa = digits();
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      mantissa += digits();
    }
    if (mantissa == 0) throw ParseError{start, "expected a number or pi, got '" + std::string(1, text_[start]) + "'"};
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (digits() == 0) throw ParseError{pos_, "expected the exponent's digits after 'e'"};
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(text_.data() + start, text_.data() + pos_, value);
    // out of range: an overflow reads as infinity (callers refuse it), an underflow as zero
    if (error == std::errc::result_out_of_range) {
      const std::size_t e = text_.find_first_of("eE", start);
      const bool tiny = e < pos_ && e + 1 < pos_ && text_[e + 1] == '-';
      return tiny ? 0.0 : HUGE_VAL;
    }
    if (error != std::errc() || end != text_.data() + pos_) throw ParseError{start, "not a number"};
    return value;
  }

  const std::string& text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

NumberExpression evaluate_number_expression(const std::string& text) {
  NumberExpression result;
  try {
    result.value = Parser(text).whole();
    result.ok = true;
  } catch (const ParseError& e) {
    result.error_at = e.at;
    result.problem = e.problem;
  }
  return result;
}

}  // namespace swarmbox

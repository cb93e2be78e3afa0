#pragma once
// The arithmetic a number in a world may be written with, as in the lab's x = [2; 1; 1; π/4]:
// decimal numbers, pi, + − * / and parentheses, with the usual precedence. A small
// recursive-descent parser: nothing else is evaluated.
#include <cstddef>
#include <string>

namespace swarmbox {

struct NumberExpression {
  bool ok = false;
  double value = 0.0;
  std::size_t error_at = 0;  ///< when !ok: the offset of the offending character (text.size() at the end)
  std::string problem;       ///< when !ok: what is wrong there, e.g. "expected a number or pi after '/'"
};

/// Evaluates `text`, e.g. "-3*pi/4" → −2.35619…; "pi/" fails at offset 3. Spaces between tokens are
/// allowed. The value may be infinite (1/0): callers that need a finite number check it.
NumberExpression evaluate_number_expression(const std::string& text);

}  // namespace swarmbox

#pragma once
// What a report says about a world's law: its equation (LaTeX subset, report/tex_mathml.hpp) and a
// table of its parameters with symbols, values and units — the world's own numbers, not defaults.
#include <string>
#include <vector>

#include "swarmbox/world.hpp"

namespace swarmbox {

struct ParameterRow {
  std::string symbol;   ///< LaTeX subset ("\alpha", "K_1"); empty: none
  std::string value;    ///< as the report prints it (4 significant figures)
  std::string unit;     ///< "m", "1/s", ""
  std::string meaning;  ///< "attractive gain"
};

struct LawDescription {
  std::string title;                   ///< "consensus of single integrators"
  std::vector<std::string> equations;  ///< LaTeX subset, one displayed line each; empty: none known
  std::vector<ParameterRow> parameters;
};

/// The world's law (its controller) with the world's own parameters, and the run's setting (N, dt,
/// T, the network) at the end of the table. A user's law gives its `equation:` if it has one.
LawDescription describe_law(const World& world);

/// A number at 4 significant figures, trailing zeros dropped, powers of ten as ×10⁻¹⁵ (Unicode):
/// 0.585786 → "0.5858", 1.55431e-15 → "1.554×10⁻¹⁵", 4 → "4", ∞ → "∞".
std::string significant(double value, int digits = 4);

/// Every decimal number in a sentence rewritten by significant(); integers (counts, robot numbers,
/// steps) are left as written: "reached within 8.88178e-16 m" → "reached within 8.882×10⁻¹⁶ m";
/// " -> " becomes " → ".
std::string tidy_numbers(const std::string& sentence);

}  // namespace swarmbox

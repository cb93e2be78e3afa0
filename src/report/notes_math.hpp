#pragma once
// Math in the students' notes: $…$ inline and $$…$$ displayed, in the TeX subset of a law's
// `equation:` (tex_mathml.hpp). Taken out before the Markdown parser, which would read its
// backslashes as escapes (\| → |), and put back as MathML after it.
#include <string>
#include <vector>

namespace swarmbox {

struct NotesMath {
  std::string markdown;          ///< the notes with each formula replaced by a token
  std::vector<std::string> html;  ///< each formula's MathML, in token order
};

/// Finds the formulas outside code (fenced blocks, `spans`); `\$` is a dollar sign. An inline
/// formula opens at a `$` not followed by a space and closes at the next `$` not preceded by one nor
/// followed by a digit, within its paragraph and before any code (so "$5 and $10" stays text). Throws std::invalid_argument naming file:line:column and the
/// problem for a formula outside the subset or a `$$` never closed.
NotesMath extract_math(const std::string& markdown, const std::string& file);

/// The rendered HTML with each token replaced by its formula's MathML.
std::string restore_math(std::string html, const std::vector<std::string>& formulas);

}  // namespace swarmbox

#pragma once
// A law's equation, as a report shows it: a small subset of LaTeX math turned into MathML, which
// Chromium (and so the PDF) renders without any script. The built-in laws are written in it, and a
// user law gives its own under `equation:` (or MathML itself, passed through).
//
// The subset: letters and digits; + − = < > ( ) [ ] , . | / ' ! :; _ and ^ with a token or a {group};
// \frac{a}{b}, \sqrt{x}; accents \dot \ddot \hat \bar \vec \tilde; \mathcal{N}, \mathrm{rep},
// \text{words}; \left and \right before a delimiter; Greek letters (\alpha … \Omega); operators
// \sum \prod \int \nabla \partial \cdot \times \in \notin \le \ge \leq \geq \ne \neq \approx \sim
// \to \mapsto \infty \pm \mp \ldots \cdots \| \{ \} \min \max \exp \log \sin \cos \tan \arctan \atan2
// \operatorname{name}; spacing \, \; \quad \qquad.
#include <stdexcept>
#include <string>
#include <string_view>

namespace swarmbox {

/// A mistake in an equation, at `offset` bytes into its text.
class EquationError : public std::invalid_argument {
 public:
  EquationError(std::size_t offset, const std::string& problem) : std::invalid_argument(problem), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

/// `<math display="block|inline">…</math>` for the LaTeX-subset text; text that already is one
/// MathML <math> element is checked (no script, no event attribute) and returned as it is.
/// Throws EquationError on anything outside the subset.
std::string tex_to_mathml(std::string_view tex, bool display = true);

}  // namespace swarmbox

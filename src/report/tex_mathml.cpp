#include "swarmbox/report/tex_mathml.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <regex>
#include <vector>

namespace swarmbox {
namespace {

std::string escape_text(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// UTF-8 of one code point.
std::string utf8(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

const std::map<std::string, std::string>& greek() {
  static const std::map<std::string, std::string> letters{
      {"alpha", "α"},   {"beta", "β"},     {"gamma", "γ"},   {"delta", "δ"},     {"epsilon", "ϵ"},
      {"varepsilon", "ε"}, {"zeta", "ζ"}, {"eta", "η"},     {"theta", "θ"},     {"vartheta", "ϑ"},
      {"iota", "ι"},    {"kappa", "κ"},    {"lambda", "λ"},  {"mu", "μ"},        {"nu", "ν"},
      {"xi", "ξ"},      {"pi", "π"},       {"rho", "ρ"},     {"sigma", "σ"},     {"tau", "τ"},
      {"upsilon", "υ"}, {"phi", "ϕ"},      {"varphi", "φ"},  {"chi", "χ"},       {"psi", "ψ"},
      {"omega", "ω"},   {"ell", "ℓ"}};
  return letters;
}

const std::map<std::string, std::string>& upright_letters() {
  static const std::map<std::string, std::string> letters{
      {"Gamma", "Γ"}, {"Delta", "Δ"}, {"Theta", "Θ"}, {"Lambda", "Λ"}, {"Xi", "Ξ"},   {"Pi", "Π"},
      {"Sigma", "Σ"}, {"Phi", "Φ"},   {"Psi", "Ψ"},   {"Omega", "Ω"},  {"nabla", "∇"}, {"partial", "∂"},
      {"infty", "∞"}};
  return letters;
}

const std::map<std::string, std::string>& operators() {
  static const std::map<std::string, std::string> ops{
      {"cdot", "⋅"},  {"times", "×"},  {"in", "∈"},     {"notin", "∉"},  {"le", "≤"},    {"leq", "≤"},
      {"ge", "≥"},    {"geq", "≥"},    {"ne", "≠"},     {"neq", "≠"},    {"approx", "≈"}, {"sim", "∼"},
      {"to", "→"},    {"mapsto", "↦"}, {"pm", "±"},     {"mp", "∓"},     {"ldots", "…"},  {"cdots", "⋯"},
      {"|", "‖"},     {"{", "{"},      {"}", "}"},      {"circ", "∘"},   {"forall", "∀"}, {"equiv", "≡"},
      {"langle", "⟨"}, {"rangle", "⟩"}, {"leftarrow", "←"}, {"rightarrow", "→"}, {"Rightarrow", "⇒"}};
  return ops;
}

const std::map<std::string, std::string>& big_operators() {
  static const std::map<std::string, std::string> ops{{"sum", "∑"}, {"prod", "∏"}, {"int", "∫"}};
  return ops;
}

const std::map<std::string, std::string>& accents() {
  static const std::map<std::string, std::string> marks{{"dot", "˙"}, {"ddot", "¨"}, {"hat", "^"},
                                                        {"bar", "¯"}, {"vec", "→"}, {"tilde", "~"}};
  return marks;
}

const std::vector<std::string>& functions() {
  static const std::vector<std::string> names{"min", "max", "exp", "log", "ln",  "sin", "cos", "tan",
                                              "arctan", "atan2", "sgn", "sign", "det", "lim", "argmin", "argmax"};
  return names;
}

const std::map<std::string, std::string>& spaces() {
  static const std::map<std::string, std::string> widths{
      {",", "0.1667em"}, {";", "0.2778em"}, {":", "0.2222em"}, {" ", "0.25em"}, {"quad", "1em"}, {"qquad", "2em"}};
  return widths;
}

// U+1D49C… script capitals, with the holes Unicode filled earlier (ℬ ℰ ℱ ℋ ℐ ℒ ℳ ℛ).
std::string script_capital(char c) {
  static const std::map<char, char32_t> holes{{'B', 0x212C}, {'E', 0x2130}, {'F', 0x2131}, {'H', 0x210B},
                                             {'I', 0x2110}, {'L', 0x2112}, {'M', 0x2133}, {'R', 0x211B}};
  if (const auto h = holes.find(c); h != holes.end()) return utf8(h->second);
  return utf8(0x1D49C + static_cast<char32_t>(c - 'A'));
}

// An <mo> (not an <mover> or <mover accent>): what a sign may follow.
bool is_operator(const std::string& item) {
  return item.rfind("<mo>", 0) == 0 || item.rfind("<mo ", 0) == 0;
}

// Operators that end an operand: after them a minus is binary.
bool closes(const std::string& item) {
  for (const char* closer : {")", "]", "|", "‖", "′", "}", "⟩"})
    if (item.find(std::string(">") + closer + "</mo>") != std::string::npos) return true;
  return false;
}

constexpr int kMaxDepth = 100;  // groups within groups: deeper is an error, not a stack overflow

class Parser {
 public:
  Parser(std::string_view text, bool display) : s_(text), display_(display) {}

  std::string parse_all() {
    std::string row = parse_row(false);
    if (i_ < s_.size()) fail("a '}' with no '{' before it");
    return row;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw EquationError(i_, problem); }

  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }

  // Items up to the end, or a '}' (consumed) when in a group; "\right" ends a \left's row.
  std::string parse_row(bool in_group) {
    if (++depth_ > kMaxDepth) fail("groups nest more than " + std::to_string(kMaxDepth) + " deep");
    struct Leave {
      int& d;
      ~Leave() { --d; }
    } leave{depth_};
    std::string out;
    after_operator_ = true;
    while (true) {
      skip_space();
      if (i_ >= s_.size()) {
        if (in_group) fail("a '{' is not closed");
        return out;
      }
      if (s_[i_] == '}') {
        if (!in_group) return out;
        ++i_;
        return out;
      }
      if (s_.substr(i_, 6) == "\\right" && (i_ + 6 >= s_.size() || !std::isalpha(static_cast<unsigned char>(s_[i_ + 6])))) {
        if (!in_left_) fail("\\right without \\left");
        return out;
      }
      const std::string item = scripted();
      // a minus or plus after an operator (or first) is a sign: no space around it
      after_operator_ = is_operator(item) && !closes(item);
      out += item;
    }
  }

  std::string group() {
    skip_space();
    if (i_ >= s_.size() || s_[i_] != '{') fail("expected a {group} here");
    ++i_;
    return "<mrow>" + parse_row(true) + "</mrow>";
  }

  std::string raw_group() {
    skip_space();
    if (i_ >= s_.size() || s_[i_] != '{') fail("expected a {group} here");
    const std::size_t start = ++i_;
    const std::size_t end = s_.find('}', start);
    if (end == std::string_view::npos) fail("a '{' is not closed");
    i_ = end + 1;
    return std::string(s_.substr(start, end - start));
  }

  // An item with its _ and ^, as msub/msup/msubsup (munder/mover for a displayed sum).
  std::string scripted() {
    bool big = false;
    std::string base = atom(&big);
    std::string sub, sup;
    while (true) {
      skip_space();
      if (i_ >= s_.size() || (s_[i_] != '_' && s_[i_] != '^')) break;
      const char which = s_[i_++];
      std::string& slot = which == '_' ? sub : sup;
      if (!slot.empty()) fail(std::string("a second '") + which + "' on the same item (group it with {})");
      skip_space();
      if (i_ >= s_.size()) fail(std::string("nothing after '") + which + "'");
      slot = atom(nullptr);
    }
    if (sub.empty() && sup.empty()) return base;
    const char* under = big ? "munder" : "msub";
    const char* over = big ? "mover" : "msup";
    const char* both = big ? "munderover" : "msubsup";
    if (!sub.empty() && !sup.empty()) return std::string("<") + both + ">" + base + sub + sup + "</" + both + ">";
    if (!sub.empty()) return std::string("<") + under + ">" + base + sub + "</" + under + ">";
    return std::string("<") + over + ">" + base + sup + "</" + over + ">";
  }

  std::string delimiter() {
    skip_space();
    if (i_ >= s_.size()) fail("a delimiter must follow \\left or \\right");
    const char c = s_[i_];
    if (c == '.') {
      ++i_;
      return "";
    }
    if (std::string("()[]|").find(c) != std::string::npos) {
      ++i_;
      return "<mo stretchy=\"true\">" + std::string(1, c) + "</mo>";
    }
    if (c == '\\' && i_ + 1 < s_.size()) {
      const std::string name(1, s_[i_ + 1]);
      if (name == "|" || name == "{" || name == "}") {
        i_ += 2;
        return "<mo stretchy=\"true\">" + operators().at(name) + "</mo>";
      }
      for (const char* word : {"langle", "rangle"})
        if (s_.substr(i_ + 1, std::string_view(word).size()) == word) {
          i_ += 1 + std::string_view(word).size();
          return "<mo stretchy=\"true\">" + operators().at(word) + "</mo>";
        }
    }
    fail("\\left and \\right take ( ) [ ] | \\| \\{ \\} \\langle \\rangle or .");
  }

  std::string command(bool* big) {
    const std::size_t start = i_;
    ++i_;  // the backslash
    if (i_ >= s_.size()) fail("a '\\' at the end");
    std::string name;
    if (std::isalpha(static_cast<unsigned char>(s_[i_]))) {
      while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) name += s_[i_++];
    } else {
      name = std::string(1, s_[i_++]);
    }
    if (const auto g = greek().find(name); g != greek().end()) return "<mi>" + g->second + "</mi>";
    if (const auto u = upright_letters().find(name); u != upright_letters().end())
      return "<mi mathvariant=\"normal\">" + u->second + "</mi>";
    if (const auto o = operators().find(name); o != operators().end()) return "<mo>" + o->second + "</mo>";
    if (const auto b = big_operators().find(name); b != big_operators().end()) {
      if (big) *big = name != "int" && display_;
      return "<mo largeop=\"true\" movablelimits=\"false\">" + b->second + "</mo>";
    }
    if (const auto a = accents().find(name); a != accents().end())
      return "<mover accent=\"true\">" + group_or_atom() + "<mo>" + a->second + "</mo></mover>";
    if (const auto w = spaces().find(name); w != spaces().end()) return "<mspace width=\"" + w->second + "\"/>";
    if (name == "!") return "";
    if (std::find(functions().begin(), functions().end(), name) != functions().end()) return "<mi>" + name + "</mi>";
    if (name == "frac") {
      std::string num = group();
      return "<mfrac>" + num + group() + "</mfrac>";
    }
    if (name == "sqrt") return "<msqrt>" + group() + "</msqrt>";
    if (name == "mathcal") {
      const std::string letters = raw_group();
      std::string out;
      for (char c : letters) {
        if (c < 'A' || c > 'Z') fail("\\mathcal takes capital letters");
        out += script_capital(c);
      }
      return "<mi>" + out + "</mi>";
    }
    if (name == "mathrm" || name == "operatorname")
      return "<mi mathvariant=\"normal\">" + escape_text(raw_group()) + "</mi>";
    if (name == "text") return "<mtext>" + escape_text(raw_group()) + "</mtext>";
    if (name == "left") {
      const std::string open = delimiter();
      const bool was = in_left_;
      in_left_ = true;
      std::string inside = parse_row(false);
      in_left_ = was;
      if (s_.substr(i_, 6) != "\\right") fail("\\left without \\right");
      i_ += 6;
      return "<mrow>" + open + inside + delimiter() + "</mrow>";
    }
    i_ = start;
    fail("\\" + name + " is not in swarmbox's equation subset (see report/tex_mathml.hpp)");
  }

  std::string group_or_atom() {
    skip_space();
    if (i_ < s_.size() && s_[i_] == '{') return group();
    return atom(nullptr);
  }

  std::string atom(bool* big) {
    skip_space();
    if (i_ >= s_.size()) fail("an item is missing at the end");
    const char c = s_[i_];
    if (c == '{') return group();
    if (c == '\\') return command(big);
    if (std::isalpha(static_cast<unsigned char>(c))) {
      ++i_;
      return "<mi>" + std::string(1, c) + "</mi>";
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i_ + 1 < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_ + 1])))) {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.')) ++i_;
      return "<mn>" + std::string(s_.substr(start, i_ - start)) + "</mn>";
    }
    ++i_;
    switch (c) {
      case '-': return after_operator_ ? "<mo form=\"prefix\">−</mo>" : "<mo>−</mo>";
      case '(': case ')': case '[': case ']': case '|':  // as TeX: only \left and \right stretch
        return "<mo stretchy=\"false\">" + std::string(1, c) + "</mo>";
      case '<': return "<mo>&lt;</mo>";
      case '>': return "<mo>&gt;</mo>";
      case '\'': return "<mo>′</mo>";
      case '+': case '=': case ',': case '.': case '/':
      case '!': case ':': case ';': case '*':
        return "<mo>" + std::string(1, c) + "</mo>";
      case '}': --i_; fail("a '}' with nothing to close");
      case '_': case '^': --i_; fail(std::string("'") + c + "' with nothing before it");
      default: break;
    }
    if (static_cast<unsigned char>(c) >= 0x80) {  // a UTF-8 character as written (α, ẋ): one identifier
      std::size_t end = i_;
      while (end < s_.size() && (static_cast<unsigned char>(s_[end]) & 0xC0) == 0x80) ++end;
      std::string ch(s_.substr(i_ - 1, end - i_ + 1));
      i_ = end;
      return "<mi>" + ch + "</mi>";
    }
    --i_;
    fail(std::string("'") + c + "' is not in swarmbox's equation subset");
  }

  std::string_view s_;
  std::size_t i_ = 0;
  bool display_ = true;
  bool in_left_ = false;
  bool after_operator_ = true;
  int depth_ = 0;
};

// MathML given as it is: every tag an allowed MathML element, every attribute a presentation
// attribute — so no HTML (an <mtext> holds HTML in a browser), no script, no link, no fetch.
std::string checked_mathml(std::string_view text) {
  static const std::vector<std::string> elements{
      "math", "mrow", "mi", "mn", "mo", "ms", "mtext", "mspace", "msub", "msup", "msubsup", "munder", "mover",
      "munderover", "mfrac", "msqrt", "mroot", "mstyle", "mtable", "mtr", "mtd", "mpadded", "mphantom", "menclose",
      "semantics", "annotation", "mmultiscripts", "mprescripts", "none", "merror"};
  static const std::vector<std::string> attributes{
      "display", "mathvariant", "stretchy", "largeop", "movablelimits", "accent", "accentunder", "form", "fence",
      "separator", "lspace", "rspace", "width", "height", "depth", "linethickness", "displaystyle", "scriptlevel",
      "columnalign", "rowalign", "columnspacing", "rowspacing", "xmlns", "encoding", "notation", "mathsize",
      "minsize", "maxsize", "symmetric", "voffset", "columnspan", "rowspan"};
  const std::string s(text);
  static const std::regex tag(R"re(<(/?)([A-Za-z][A-Za-z0-9]*)((?:\s+[A-Za-z][A-Za-z0-9-]*\s*=\s*"[^"<>&]*")*)\s*(/?)>)re");
  static const std::regex attribute(R"(([A-Za-z][A-Za-z0-9-]*)\s*=)");
  std::size_t at = 0;
  while ((at = s.find('<', at)) != std::string::npos) {
    std::smatch m;
    const std::string rest = s.substr(at);
    if (!std::regex_search(rest, m, tag, std::regex_constants::match_continuous))
      throw EquationError(at, "MathML here is not a plain tag of MathML elements with quoted attributes");
    if (std::find(elements.begin(), elements.end(), m[2].str()) == elements.end())
      throw EquationError(at, "<" + m[2].str() + "> is not a MathML element the report shows");
    const std::string attrs = m[3].str();
    for (auto it = std::sregex_iterator(attrs.begin(), attrs.end(), attribute); it != std::sregex_iterator(); ++it)
      if (std::find(attributes.begin(), attributes.end(), (*it)[1].str()) == attributes.end())
        throw EquationError(at, "the attribute " + (*it)[1].str() + " is not a MathML presentation attribute");
    at += static_cast<std::size_t>(m.length(0));
  }
  if (s.find('>') != std::string::npos && std::count(s.begin(), s.end(), '>') != std::count(s.begin(), s.end(), '<'))
    throw EquationError(0, "a '>' outside a tag (write &gt;)");
  const std::size_t last = s.rfind("</math>");
  if (s.rfind("<math", 0) != 0 || last == std::string::npos || s.find_first_not_of(" \t\r\n", last + 7) != std::string::npos)
    throw EquationError(s.size(), "MathML must be one <math> element, ending in </math>");
  return s;
}

}  // namespace

std::string tex_to_mathml(std::string_view tex, bool display) {
  const std::size_t first = tex.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) throw EquationError(0, "the equation is empty");
  tex.remove_prefix(first);
  if (tex.substr(0, 5) == "<math") return checked_mathml(tex);
  Parser parser(tex, display);
  std::string row;
  try {
    row = parser.parse_all();
  } catch (const EquationError& e) {
    throw EquationError(e.offset() + first, e.what());
  }
  return std::string("<math display=\"") + (display ? "block" : "inline") + "\"><mstyle displaystyle=\"" +
         (display ? "true" : "false") + "\"><mrow>" + row + "</mrow></mstyle></math>";
}

}  // namespace swarmbox

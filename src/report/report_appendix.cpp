#include "report_appendix.hpp"

#include <filesystem>

#include "outputs/html_page.hpp"
#include "swarmbox/report/law_description.hpp"
#include "swarmbox/report/tex_mathml.hpp"

namespace swarmbox {
namespace {

constexpr std::size_t kMaxRobotRows = 12;   // more robots: their table is robots.csv
constexpr std::size_t kMaxEigenvalues = 12;  // more: the smallest and the largest
constexpr std::size_t kMaxMatrix = 6;        // the Laplacian printed up to 6 × 6

using Row = std::vector<std::string>;  // HTML cells

std::string number(const Json& j) {
  if (j.is_null()) return "—";
  if (j.is_boolean()) return j.get<bool>() ? "yes" : "no";
  if (j.is_number_integer() || j.is_number_unsigned()) return j.dump();
  if (j.is_number()) return significant(j.get<double>());
  if (j.is_string()) return html::escape(tidy_numbers(j.get<std::string>()));
  if (j.is_array() && j.size() <= 4) {
    std::string out = "(";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + number(j[i]);
    return out + ")";
  }
  return j.is_array() ? std::to_string(j.size()) + " values" : "…";
}

const Json* at(const Json& j, std::initializer_list<const char*> path) {
  const Json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
  }
  return node;
}

std::string table(const std::string& caption, const Row& header, const std::vector<Row>& rows,
                  const std::string& css = "") {
  if (rows.empty()) return "";
  std::string out = "<table class=\"data" + (css.empty() ? "" : " " + css) + "\"><caption>" + caption + "</caption>";
  if (!header.empty()) {
    out += "<tr>";
    for (const std::string& h : header) out += "<th>" + h + "</th>";
    out += "</tr>";
  }
  for (const Row& r : rows) {
    out += "<tr>";
    // a key–value table's first cell names the row (not a matrix's, nor a row of (symbol, value) pairs)
    const bool label = header.empty() && css != "matrix" && css.find("pairs") == std::string::npos;
    for (std::size_t c = 0; c < r.size(); ++c) out += std::string(c == 0 && label ? "<th>" : "<td>") + r[c] + (c == 0 && label ? "</th>" : "</td>");
    out += "</tr>";
  }
  return out + "</table>\n";
}

// (label HTML, value) rows of the keys present
void add(std::vector<Row>& rows, const std::string& label, const Json* value, const std::string& unit = "") {
  if (!value) return;
  rows.push_back({label, number(*value) + (unit.empty() || value->is_null() ? "" : " " + unit)});
}


std::string robots_table(const Json& s) {
  const Json* list = at(s, {"robots", "list"});
  if (!list || !list->is_array() || list->empty()) return "";
  if (list->size() > kMaxRobotRows)
    return "<p class=\"note\">" + std::to_string(list->size()) + " robots: their starts and ends are in robots.csv.</p>\n";
  std::vector<Row> rows;
  for (const Json& r : *list) {
    const auto cell = [&](const char* when, const char* key) {
      const Json* v = at(r, {when, key});
      return v ? number(*v) : "—";
    };
    rows.push_back({number(r.value("robot", Json())), html::escape(r.value("model", "")), number(r.value("radius", Json())),
                    cell("initial", "x"), cell("initial", "y"), cell("final", "x"), cell("final", "y")});
  }
  return table("Robots (positions in m)",
               {"robot", "model", "radius [m]", "x(0)", "y(0)", "x(T)", "y(T)"},
               rows, "num");
}


std::string eigenvalue_cell(const Json& e) {
  if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number()) return number(e);
  const double re = e[0].get<double>(), im = e[1].get<double>();
  if (im == 0.0) return significant(re);
  return significant(re) + (im < 0 ? " − " : " + ") + significant(std::abs(im)) + "i";
}

std::string eigenvalues_table(const Json& g, const std::string& caption) {
  const Json* values = at(g, {"eigenvalues"});
  if (!values || !values->is_array() || values->empty()) return "";
  // (λ_k, value) pairs, three to a row: a row of twelve complex values runs past a column of the page
  constexpr std::size_t kPerRow = 3;
  std::vector<Row> rows;
  const std::size_t n = values->size();
  const auto add = [&](const std::string& symbol, const std::string& value) {
    if (rows.empty() || rows.back().size() == 2 * kPerRow) rows.emplace_back();
    rows.back().push_back(symbol);
    rows.back().push_back(value);
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (n > kMaxEigenvalues && k == kMaxEigenvalues / 2) {
      add("…", "");
      k = n - kMaxEigenvalues / 2;
    }
    add(symbol_html("\\lambda_{" + std::to_string(k + 1) + "}"), eigenvalue_cell((*values)[k]));
  }
  for (Row& r : rows) r.resize(2 * kPerRow, "");
  std::string note;
  if (const Json* listed = at(g, {"eigenvalues_listed"}); listed && listed->is_string())
    note = "<p class=\"note\">" + html::escape(listed->get<std::string>()) + "</p>";
  return table(caption, {}, rows, "num pairs") + note;
}

std::string matrix_table(const Json& m, const std::string& caption) {
  if (!m.is_array() || m.empty() || m.size() > kMaxMatrix) return "";
  std::vector<Row> rows;
  for (const Json& r : m) {
    Row row;
    for (const Json& e : r) row.push_back(number(e));
    rows.push_back(row);
  }
  return table(caption, {}, rows, "matrix");
}

std::string network_tables(const Json& s) {
  const Json* g = at(s, {"graph"});
  if (!g) return "";
  std::vector<Row> rows;
  add(rows, "robots", at(*g, {"N"}));
  add(rows, "directed", at(*g, {"directed"}));
  add(rows, "algebraic connectivity " + symbol_html("\\lambda_2"), at(*g, {"algebraic_connectivity"}));
  add(rows, "largest eigenvalue", at(*g, {"largest_eigenvalue"}));
  if (const Json* c = at(*g, {"components"}); c && c->is_array()) rows.push_back({"components", std::to_string(c->size())});
  add(rows, "spanning tree", at(*g, {"spanning_tree"}));
  std::string out = table("Network", {}, rows, "kv");
  out += eigenvalues_table(*g, "Eigenvalues of the Laplacian " + symbol_html("L = D - A"));
  if (const Json* l = at(*g, {"laplacian"})) out += matrix_table(*l, "Laplacian " + symbol_html("L"));
  return out;
}

// What the glance table leaves out: the prediction's reasoning and the points.
std::string consensus_tables(const Json& s) {
  const Json* c = at(s, {"consensus"});
  if (!c) return "";
  std::vector<Row> p;
  const Json* whose = at(*c, {"predicted", "for_comparison"});
  add(p, whose && whose->is_string() ? "predicted (" + html::escape(whose->get<std::string>()) + ")" : "predicted",
      at(*c, {"predicted", "explanation"}));
  if (const Json* why = at(*c, {"measured", "rate_not_comparable_because"}); why && why->is_string())
    p.push_back({"rate not comparable", html::escape(why->get<std::string>())});
  if (const Json* pts = at(*c, {"predicted", "points"}); pts && pts->is_array() && pts->size() <= 4)
    for (const Json& pt : *pts) p.push_back({"meeting point", number(pt) + " m"});
  add(p, "step factor", at(*c, {"predicted", "step_factor"}));
  add(p, "stable for " + symbol_html("\\Delta t") + " below", at(*c, {"predicted", "dt_bound"}), "s");
  add(p, "final centroid", at(*c, {"measured", "final_centroid"}), "m");
  add(p, "distance to the predicted point", at(*c, {"measured", "point_error"}), "m");
  add(p, "initial disagreement", at(*c, {"measured", "initial_disagreement"}), "m");
  add(p, "rate fitted over", at(*c, {"measured", "fit_window"}), "s");
  return table("Consensus", {}, p, "kv");
}

std::string label_of(std::string key) {
  for (char& c : key)
    if (c == '_') c = ' ';
  return key;
}

// Any other block (flocking, navigation, analyses, metrics): its scalar leaves under readable
// labels, nested blocks one table each.
std::string generic_tables(const std::string& caption, const Json& block) {
  if (!block.is_object()) return "";
  std::vector<Row> rows;
  std::string nested;
  for (const auto& [key, value] : block.items()) {
    if (key == "verdicts") continue;
    if (value.is_object()) nested += generic_tables(caption + ": " + label_of(key), value);
    else if (!value.is_array() || value.size() <= 4) rows.push_back({html::escape(label_of(key)), number(value)});
  }
  return table(html::escape(caption), {}, rows, "kv") + nested;
}

std::string expectations_table(const Json& s) {
  const Json* checks = at(s, {"expectations", "checks"});
  if (!checks || !checks->is_array()) return "";
  std::vector<Row> rows;
  for (const Json& c : *checks)
    rows.push_back({html::escape(c.value("check", "")), c.value("passed", false) ? "passed" : "<strong>failed</strong>",
                    html::escape(tidy_numbers(c.value("message", "")))});
  return table("Checks (expect:)", {"check", "result", "what was measured"}, rows);
}

}  // namespace

std::string symbol_html(const std::string& tex) {
  return tex.empty() ? "" : tex_to_mathml(tex, false);
}

std::string runs_glance_html(const std::vector<std::pair<std::string, const Json*>>& runs) {
  bool consensus = false;
  for (const auto& r : runs) consensus = consensus || at(*r.second, {"consensus"});
  Row header{"run", symbol_html("N"), symbol_html("\\Delta t") + " [s]", symbol_html("T") + " [s]", "contacts",
             "min. clearance [m]"};
  if (consensus)
    for (const std::string& h : {symbol_html("\\lambda_2"), std::string("predicted rate [1/s]"), std::string("measured rate [1/s]"),
                                 std::string("time to consensus [s]"), std::string("final disagreement [m]")})
      header.push_back(h);
  std::vector<Row> rows;
  constexpr std::size_t kMaxRows = 30;
  for (const auto& [name, s] : runs) {
    if (rows.size() == kMaxRows) {
      Row more(header.size(), "");
      more[0] = "… " + std::to_string(runs.size() - kMaxRows) + " more (sweep.csv)";
      rows.push_back(more);
      break;
    }
    const auto cell = [&](std::initializer_list<const char*> path) {
      const Json* v = at(*s, path);
      return v ? number(*v) : "—";
    };
    Row row{html::escape(name), cell({"robots", "count"}), cell({"dt"}), cell({"duration"}), cell({"collisions", "count"}),
            cell({"min_clearance"})};
    if (consensus)
      for (const auto& path : std::vector<std::vector<const char*>>{{"graph", "algebraic_connectivity"},
                                                                   {"consensus", "predicted", "rate_discrete"},
                                                                   {"consensus", "measured", "rate"},
                                                                   {"consensus", "measured", "time_to_consensus"},
                                                                   {"consensus", "measured", "final_disagreement"}}) {
        const Json* v = s;
        for (const char* key : path) v = v && v->is_object() && v->contains(key) ? &(*v)[key] : nullptr;
        std::string text = v ? number(*v) : "—";
        // a prediction of a law that did not drive the run, a rate that does not measure the graph: said
        if (v && !v->is_null() && std::string(path.back()) == "rate_discrete" && at(*s, {"consensus", "predicted", "for_comparison"}))
          text += " (for comparison)";
        if (v && !v->is_null() && std::string(path.back()) == "rate")
          if (const Json* ok = at(*s, {"consensus", "measured", "rate_comparable"}); ok && ok->is_boolean() && !ok->get<bool>())
            text += " (not comparable)";
        row.push_back(text);
      }
    rows.push_back(row);
  }
  return table("The runs at a glance", header, rows, "num glance");
}

std::string run_appendix_html(const Json& s) {
  std::string out = robots_table(s) + network_tables(s) + consensus_tables(s);
  for (const char* block : {"flocking", "navigation", "arrival", "safety"})
    if (const Json* b = at(s, {block})) out += generic_tables(label_of(block), *b);
  if (const Json* analyses = at(s, {"analyses"}); analyses && analyses->is_object())
    for (const auto& [name, b] : analyses->items()) out += generic_tables(label_of(name), b);
  if (const Json* metrics = at(s, {"metrics"}); metrics && metrics->is_object()) out += generic_tables("metrics", *metrics);
  return out + expectations_table(s);
}

std::string sweep_appendix_html(const ReportSource& sweep) {
  std::string out;
  Row header{"run"};
  std::vector<Row> eigen_rows;
  std::size_t n = 0;
  for (const ReportSource::Run& r : sweep.runs) {
    const Json* values = at(r.run.summary, {"graph", "eigenvalues"});
    if (!values || !values->is_array() || values->size() > kMaxEigenvalues || eigen_rows.size() == kMaxRobotRows * 2) {
      eigen_rows.clear();
      break;
    }
    n = std::max(n, values->size());
    Row row{html::escape(r.label)};
    for (const Json& e : *values) row.push_back(eigenvalue_cell(e));
    eigen_rows.push_back(row);
  }
  for (std::size_t k = 0; k < n; ++k) header.push_back(symbol_html("\\lambda_{" + std::to_string(k + 1) + "}"));
  for (Row& row : eigen_rows) row.resize(header.size(), "");
  out += table("Eigenvalues of each run's Laplacian", header, eigen_rows, "num");
  return out;
}

}  // namespace swarmbox

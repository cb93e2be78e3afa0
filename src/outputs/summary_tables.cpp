#include "summary_tables.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <vector>

#include "html_page.hpp"

namespace swarmbox::html {
namespace {

constexpr std::size_t kMaxListed = 12;  // scalars shown inline; past this an array is counted
constexpr std::size_t kMaxRows = 25;    // records or matrix rows shown as a table
constexpr std::size_t kMaxColumns = 12;

bool scalar(const Json& j) {
  return !j.is_object() && !j.is_array();
}

std::string number_text(double v) {
  if (v == 0.0) return "0";  // -0 too
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string scalar_text(const Json& j) {
  if (j.is_null()) return "—";
  if (j.is_boolean()) return j.get<bool>() ? "yes" : "no";
  if (j.is_number_integer() || j.is_number_unsigned()) return j.dump();
  if (j.is_number_float()) return number_text(j.get<double>());
  return j.get<std::string>();
}

bool all_scalars(const Json& array) {
  for (const Json& e : array)
    if (!scalar(e)) return false;
  return true;
}

bool is_matrix(const Json& array) {
  if (array.empty() || array.size() > kMaxRows) return false;
  for (const Json& row : array)
    if (!row.is_array() || row.size() != array.front().size() || row.size() > kMaxColumns || !all_scalars(row))
      return false;
  return true;
}

bool is_records(const Json& array) {
  for (const Json& e : array)
    if (!e.is_object()) return false;
  return !array.empty();
}

// A record's cells, nested keys dotted: {"initial": {"x": 1}} gives "initial.x" → "1".
void flatten(const Json& j, const std::string& prefix, std::vector<std::pair<std::string, const Json*>>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) flatten(value, prefix.empty() ? key : prefix + "." + key, out);
  } else {
    out.emplace_back(prefix, &j);
  }
}

std::string value_html(const Json& j);

std::string matrix_html(const Json& m) {
  std::string out = "<table class=\"matrix\">";
  for (const Json& row : m) {
    out += "<tr>";
    for (const Json& e : row) out += "<td>" + escape(scalar_text(e)) + "</td>";
    out += "</tr>";
  }
  return out + "</table>";
}

std::string records_html(const Json& records) {
  std::vector<std::string> columns;
  for (const Json& r : records) {
    std::vector<std::pair<std::string, const Json*>> cells;
    flatten(r, "", cells);
    for (const auto& [key, value] : cells)
      if (std::find(columns.begin(), columns.end(), key) == columns.end()) columns.push_back(key);
  }
  std::string out = "<div class=\"wide\"><table>\n<tr>";
  for (const std::string& c : columns) out += "<th>" + escape(c) + "</th>";
  out += "</tr>\n";
  for (const Json& r : records) {
    std::vector<std::pair<std::string, const Json*>> cells;
    flatten(r, "", cells);
    out += "<tr>";
    for (const std::string& c : columns) {
      const auto at = std::find_if(cells.begin(), cells.end(), [&](const auto& cell) { return cell.first == c; });
      if (at == cells.end()) {
        out += "<td></td>";
      } else {
        const bool numeric = at->second->is_number();
        out += std::string(numeric ? "<td class=\"num\">" : "<td>") + value_html(*at->second) + "</td>";
      }
    }
    out += "</tr>\n";
  }
  return out + "</table></div>";
}

std::string counted(std::size_t n, const char* what) {
  return "<span class=\"note\">" + std::to_string(n) + " " + what + " (in summary.json)</span>";
}

std::string value_html(const Json& j) {
  if (scalar(j)) return escape(scalar_text(j));
  if (j.is_object()) {
    std::vector<std::pair<std::string, const Json*>> cells;
    flatten(j, "", cells);
    std::string out;
    for (const auto& [key, value] : cells) out += (out.empty() ? "" : "; ") + escape(key) + " " + value_html(*value);
    return out;
  }
  if (j.empty()) return "<span class=\"note\">none</span>";
  if (all_scalars(j)) {
    if (j.size() > kMaxListed) return counted(j.size(), "values");
    std::string out = "[";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + escape(scalar_text(j[i]));
    return out + "]";
  }
  if (is_matrix(j)) return matrix_html(j);
  if (is_records(j)) return j.size() > kMaxRows ? counted(j.size(), "entries") : records_html(j);
  return counted(j.size(), "entries");
}

// A block's rows: nested objects are dotted into their keys, anything else is one cell.
void block_rows(const Json& j, const std::string& prefix, std::string& out) {
  for (const auto& [key, value] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (key == "verdicts") continue;  // report.html shows them at the top
    if (value.is_object() && !value.empty()) {
      block_rows(value, name, out);
      continue;
    }
    out += "<tr><td>" + escape(name) + "</td><td>" + value_html(value) + "</td></tr>\n";
  }
}

std::string heading(std::string key) {
  std::replace(key.begin(), key.end(), '_', ' ');
  if (!key.empty()) key[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(key[0])));
  return key;
}

}  // namespace

std::string summary_tables(const Json& summary) {
  // first the run at a glance: the top-level scalars with the world block
  std::string run;
  Json glance = Json::object();
  for (const auto& [key, value] : summary.items())
    if (scalar(value) || key == "world") glance[key] = value;
  block_rows(glance, "", run);
  std::string out = "<h3>Run</h3>\n<table class=\"kv\">\n" + run + "</table>\n";
  for (const auto& [key, value] : summary.items()) {
    if (glance.contains(key) || key == "warnings" || key == "verdicts") continue;  // shown at the top
    out += "<h3>" + escape(heading(key)) + "</h3>\n";
    if (value.is_object()) {
      std::string rows;
      block_rows(value, "", rows);
      out += "<table class=\"kv\">\n" + rows + "</table>\n";
    } else {
      out += "<div>" + value_html(value) + "</div>\n";
    }
  }
  return out;
}

}  // namespace swarmbox::html

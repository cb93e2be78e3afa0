#include "figure_layout.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "swarmbox/analysis/analysis_plan.hpp"
#include "swarmbox/outputs/world_json.hpp"

namespace swarmbox {

const Font& font() {
  return Font::standard();
}

namespace {

// the lab's symbols for the parameters that have one; other keys keep their names
std::string symbol(const std::string& key) {
  static const std::map<std::string, std::string> symbols{
      {"alpha", "α"},      {"beta", "β"},       {"gamma", "γ"},     {"omega", "ω"},          {"epsilon", "ε"},
      {"rho", "ρ"},        {"k1", "k₁"},        {"k2", "k₂"},       {"h_alpha", "h_α"},      {"h_beta", "h_β"},
      {"c1_alpha", "c₁α"}, {"c2_alpha", "c₂α"}, {"c1_beta", "c₁β"}, {"c2_beta", "c₂β"},      {"c1_gamma", "c₁γ"},
      {"c2_gamma", "c₂γ"}, {"gain", "k"},       {"radius", "R"},    {"d_obstacle", "d_obs"}, {"r_obstacle", "r_obs"}};
  const auto it = symbols.find(key);
  return it == symbols.end() ? key : it->second;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << v;
  return s.str();
}

// A JSON value as short text: 0.5, ∞ (null), (6, 6), or a nested block's values
std::string value_text(const Json& v) {
  if (v.is_null()) return "∞";
  if (v.is_number()) return number_text(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array() && v.size() > 3 && v[0].is_array()) return std::to_string(v.size()) + " points";
  if (v.is_array()) {
    std::string text = "(";
    for (std::size_t k = 0; k < v.size(); ++k) text += (k ? ", " : "") + value_text(v[k]);
    return text + ")";
  }
  std::string text;
  for (const auto& [key, item] : v.items()) {
    if (!text.empty()) text += ", ";
    // a block's kind names it: "power, n 1" rather than "kind power, n 1"
    text += key == "kind" || key == "type" ? value_text(item) : symbol(key) + " " + value_text(item);
  }
  return text;
}

}  // namespace

std::string describe_parameters(const World& w) {
  std::string text;
  if (!w.driven_by.empty()) {
    // another law drove the run: name it, and never the parameters of the one that did not run
    text = "driven by " + w.driven_by;
    if (const std::string note = unused_law_note(w); !note.empty()) text += " (" + note + ")";
  } else {
    Json controller = controller_json(w.controller);
    // a tolerance is the analysis's criterion: the one it judged by, where analysis: sets its own
    const AnalysisPlan plan = plan_analyses(w);
    if (controller.contains("tolerance")) {
      if (plan.consensus && std::holds_alternative<ConsensusSpec>(w.controller)) controller["tolerance"] = plan.consensus->tolerance;
      if (plan.flocking && std::holds_alternative<FlockingSpec>(w.controller)) controller["tolerance"] = plan.flocking->tolerance;
      if (plan.formation && std::holds_alternative<FormationSpec>(w.controller)) controller["tolerance"] = plan.formation->tolerance;
    }
    // gains of terms that did not act: the unicycle tracker's on single integrators, a separation of gain 0
    const bool unicycles = std::any_of(w.robots.begin(), w.robots.end(), [](const Robot& r) { return r.model == Model::unicycle; });
    if (std::holds_alternative<PotentialFieldSpec>(w.controller) && !unicycles) controller.erase("k1"), controller.erase("k2");
    if (const auto* f = std::get_if<FlockingSpec>(&w.controller); f && f->law == FlockingSpec::Law::reynolds && f->gamma == 0.0)
      controller.erase("separation");
    if (const auto* f = std::get_if<FlockingSpec>(&w.controller); f && f->law == FlockingSpec::Law::olfati_saber) {
      if (w.obstacles.empty() && f->walls.empty())
        for (const char* key : {"h_beta", "d_obstacle", "r_obstacle", "c1_beta", "c2_beta"}) controller.erase(key);
      if (!f->goal)
        for (const char* key : {"c1_gamma", "c2_gamma"}) controller.erase(key);
    }
    text = controller.value("type", std::string("controller"));
    std::string items;
    for (const auto& [key, value] : controller.items()) {
      // the law's equation is the report's (rendered there); its TeX source is no caption
      if (key == "type" || key == "equation") continue;
      items += (items.empty() ? " " : " · ") + symbol(key) + (value.is_object() ? ": " : " ") + value_text(value);
    }
    text += items.empty() ? "" : ":" + items;
  }
  if (w.network) {
    text += " · network " + std::string(w.network->type == NetworkSpec::Type::complete ? "complete"
                                        : w.network->type == NetworkSpec::Type::graph  ? "graph"
                                                                                       : "radius");
    if (w.network->type == NetworkSpec::Type::radius) text += " ρ " + number_text(w.network->rho) + " m";
    if (w.network->directed) text += ", directed";
    if (w.network->dropout > 0.0) text += ", loses " + number_text(w.network->dropout);
    if (w.network->delay > 0) text += ", " + std::to_string(w.network->delay) + " steps late";
  }
  if (w.sensing && w.sensing->position_noise > 0.0) text += " · sensed σ " + number_text(w.sensing->position_noise) + " m";
  if (w.mapping)
    text += w.mapping->kind == SiToUnicycleMapping::Kind::projection
                ? " · through si_to_unicycle, l " + number_text(w.mapping->projection_distance) + " m"
                : " · through si_to_unicycle_heading, k_v " + number_text(w.mapping->linear_velocity_gain);
  if (w.safety)
    text += " · barrier γ " + number_text(w.safety->gain) + ", r " + number_text(w.safety->safety_radius) + " m" +
            (w.safety->boundary ? ", in the arena" : "");
  for (const std::string& set : w.sets) text += " · --set " + set;
  return text;
}

std::string describe_run(const World& w) {
  std::ostringstream s;
  s << w.name << " · " << w.robots.size() << (w.robots.size() == 1 ? " robot" : " robots") << " · " << w.time.duration
    << " s · dt " << w.time.dt << " s · " << to_string(w.physics) << "\n"
    << describe_parameters(w);
  return s.str();
}

std::vector<std::size_t> shown_robots(std::size_t n, std::size_t limit) {
  std::vector<std::size_t> shown;
  const std::size_t count = std::min(n, limit);
  for (std::size_t k = 0; k < count; ++k) shown.push_back(k * n / count);
  return shown;
}

std::vector<Vec2> path(const Record& r, std::size_t robot) {
  std::vector<Vec2> points(r.samples());
  for (std::size_t k = 0; k < r.samples(); ++k) points[k] = {r.x[r.at(k, robot)], r.y[r.at(k, robot)]};
  return points;
}

std::vector<Axes> stacked_panels(DrawList& list, int width, int height, Range x, const std::vector<Range>& ys,
                                 double right) {
  constexpr double kGap = 24;       // between panels [px]
  constexpr double kMinPanel = 60;  // a panel's height, below which three or more reflow into columns
  constexpr double kMinWidth = 160;  // a column's plot, at the least
  const std::size_t n = ys.size();
  const auto panel_height = [&](std::size_t columns) {
    const auto rows = static_cast<double>((n + columns - 1) / columns);
    return (height - kTop - kBottom - kGap * (rows - 1)) / rows;
  };
  const auto panel_width = [&](std::size_t columns) {
    const auto c = static_cast<double>(columns);
    return (width - kLeft - right - kLeft * (c - 1)) / c;  // each column its own room for ticks and a title
  };
  std::size_t columns = 1;
  while (n >= 3 && columns < n && panel_height(columns) < kMinPanel && panel_width(columns + 1) >= kMinWidth) ++columns;
  const double h = panel_height(columns), w = panel_width(columns);
  std::vector<Axes> panels;
  for (std::size_t k = 0; k < n; ++k) {
    const double top = kTop + static_cast<double>(k / columns) * (h + kGap);
    const double left = kLeft + static_cast<double>(k % columns) * (w + kLeft);
    panels.emplace_back(Box{left, top, left + w, top + h}, x, ys[k]);
    panels.back().draw_background(list);
  }
  return panels;
}

const Axes& row_end(const std::vector<Axes>& panels, std::size_t k) {
  const Axes* end = &panels[k];
  for (const Axes& other : panels)
    if (other.box().y0 == panels[k].box().y0 && other.box().x1 > end->box().x1) end = &other;
  return *end;
}

bool bottom_of_column(const std::vector<Axes>& panels, std::size_t k) {
  for (const Axes& other : panels)
    if (other.box().x0 == panels[k].box().x0 && other.box().y0 > panels[k].box().y0) return false;
  return true;
}

std::pair<Axes, Axes> stacked_axes(DrawList& list, int width, int height, Range x, Range top, Range bottom,
                                   double right) {
  const std::vector<Axes> panels = stacked_panels(list, width, height, x, {top, bottom}, right);
  return {panels[0], panels[1]};
}

}  // namespace swarmbox

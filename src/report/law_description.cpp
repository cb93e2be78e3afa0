#include "swarmbox/report/law_description.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

#include "../world_files/controller_params_impl.hpp"
#include "swarmbox/analysis/analysis_plan.hpp"
#include "swarmbox/controller_params.hpp"

namespace swarmbox {
namespace {

std::string superscript(int exponent) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = exponent < 0 ? "⁻" : "";
  const std::string text = std::to_string(std::abs(exponent));
  for (char c : text) out += digits[c - '0'];
  return out;
}

std::string point(Vec2 p) {
  return "(" + significant(p.x) + ", " + significant(p.y) + ")";
}

std::string model_name(Model m) {
  switch (m) {
    case Model::single_integrator: return "single integrators";
    case Model::double_integrator: return "double integrators";
    case Model::unicycle: return "unicycles";
    case Model::unicycle_kinematic: return "kinematic unicycles";
    case Model::differential_drive: return "differential drives";
  }
  return "robots";
}

bool all_unicycles(const World& w) {
  if (w.robots.empty()) return false;
  for (const Robot& r : w.robots)
    if (r.model != Model::unicycle) return false;
  return true;
}

void add_repulsive(std::vector<ParameterRow>& rows, const RepulsiveSpec& r, const std::string& what) {
  if (r.kind == RepulsiveKind::power) {
    rows.push_back({"n", significant(r.n), "", what + ": power of U_rep = 1/(n‖d‖ⁿ)"});
  } else {
    rows.push_back({"\\rho_0", significant(r.influence), "m", what + ": Khatib's influence distance"});
  }
}

std::string repulsive_tex(const RepulsiveSpec& r) {
  return r.kind == RepulsiveKind::power ? "U_{\\mathrm{rep}}(d) = \\frac{1}{n \\|d\\|^n}"
                                        : "U_{\\mathrm{rep}}(d) = \\frac{1}{2} \\left(\\frac{1}{\\|d\\|} - \\frac{1}{\\rho_0}\\right)^2 "
                                          "\\text{ for } \\|d\\| < \\rho_0";
}

LawDescription potential_field(const World& w, const PotentialFieldSpec& s) {
  LawDescription d;
  const bool unicycle = all_unicycles(w);
  d.title = std::string("artificial potential field, ") + (unicycle ? "unicycles through a speed and heading tracker"
                                                                     : "single integrators");
  d.equations.push_back(s.attractive == AttractiveKind::quadratic
                            ? "U(p) = \\frac{\\alpha}{2} \\|p - g\\|^2 + \\beta \\sum_{o} U_{\\mathrm{rep}}(d_o(p))"
                            : "U(p) = \\alpha \\|p - g\\| + \\beta \\sum_{o} U_{\\mathrm{rep}}(d_o(p))");
  d.equations.push_back(repulsive_tex(s.repulsive));
  if (unicycle) {
    d.equations.push_back("v_{\\mathrm{ref}} = \\|\\nabla U\\|, \\quad \\theta_{\\mathrm{ref}} = \\operatorname{atan2}(-\\nabla U)");
    d.equations.push_back("\\dot{v} = -K_1 (v - v_{\\mathrm{ref}}), \\quad \\dot{\\theta} = -K_2 \\arctan\\left(\\tan\\frac{\\theta - \\theta_{\\mathrm{ref}}}{2}\\right)");
  } else {
    d.equations.push_back("\\dot{p} = u = -\\nabla U(p)");
  }
  d.parameters = {{"g", point(s.goal), "m", "goal"},
                  {"\\alpha", significant(s.alpha), s.attractive == AttractiveKind::quadratic ? "1/s" : "m/s", "attractive gain"},
                  {"\\beta", significant(s.beta), "", "repulsive gain"}};
  add_repulsive(d.parameters, s.repulsive, "obstacles");
  if (unicycle) {
    d.parameters.push_back({"K_1", significant(s.k1), "1/s", "speed gain"});
    d.parameters.push_back({"K_2", significant(s.k2), "1/s", "heading gain"});
  }
  if (std::isfinite(s.vmax)) d.parameters.push_back({"v_{\\max}", significant(s.vmax), "m/s", "speed limit"});
  d.parameters.push_back({"", significant(s.goal_tolerance), "m", "goal counts as reached within"});
  d.parameters.push_back({"", std::to_string(w.obstacles.size()), "", "obstacles"});
  return d;
}

LawDescription consensus(const ConsensusSpec& s) {
  LawDescription d;
  d.title = "consensus of single integrators";
  std::string eq = "\\dot{p}_i = u_i = k \\sum_{j \\in \\mathcal{N}_i} a_{ij} (p_j - p_i)";
  if (s.repulsion.beta > 0.0) eq += " - \\beta \\sum_{j \\in \\mathcal{N}_i} \\nabla U_{\\mathrm{rep}}(p_i - p_j)";
  d.equations.push_back(eq);
  if (s.repulsion.beta > 0.0) d.equations.push_back(repulsive_tex(s.repulsion.potential));
  else d.equations.push_back("\\dot{P} = -k L P, \\quad L = D - A");
  d.parameters = {{"k", significant(s.gain), "1/s", "consensus gain"}};
  if (s.repulsion.beta > 0.0) {
    d.parameters.push_back({"\\beta", significant(s.repulsion.beta), "", "robot–robot repulsive gain"});
    add_repulsive(d.parameters, s.repulsion.potential, "robots");
  }
  d.parameters.push_back({"", significant(s.tolerance), "m", "consensus when every robot is within this of the centroid"});
  return d;
}

LawDescription flocking(const World& w, const FlockingSpec& s) {
  LawDescription d;
  if (s.law == FlockingSpec::Law::olfati_saber) {
    const OlfatiSaberSpec& o = s.olfati;
    d.title = "Olfati-Saber's flocking of double integrators";
    // the β-term acts only near obstacles or walls, the γ-term only toward a goal: no term that did not run
    const bool beta = !w.obstacles.empty() || !s.walls.empty(), gamma = s.goal.has_value();
    d.equations = {std::string("u_i = \\sum_{j \\in \\mathcal{N}_i} \\phi_\\alpha(\\|p_j - p_i\\|_\\sigma) n_{ij} + \\sum_{j \\in \\mathcal{N}_i} a_{ij}(p) (v_j - v_i)") +
                       (beta ? " + u_i^\\beta" : "") + (gamma ? " + u_i^\\gamma" : ""),
                   "\\|z\\|_\\sigma = \\frac{1}{\\epsilon} \\left(\\sqrt{1 + \\epsilon \\|z\\|^2} - 1\\right)"};
    d.parameters = {{"d", significant(o.d), "m", "lattice distance"},
                    {"r", significant(o.r), "m", "interaction range"},
                    {"\\epsilon", significant(o.epsilon), "", "σ-norm parameter"},
                    {"a, b", significant(o.a) + ", " + significant(o.b), "", "shape of φ"},
                    {"h_\\alpha", significant(o.h_alpha), "", "bump of the α-net"},
                    {"c_1^\\alpha, c_2^\\alpha", significant(o.c1_alpha) + ", " + significant(o.c2_alpha), "", "α-term gains"}};
    if (beta) {
      d.parameters.push_back({"h_\\beta", significant(o.h_beta), "", "bump of the β-net"});
      d.parameters.push_back({"d'", significant(o.d_obstacle), "m", "distance kept from obstacles"});
      d.parameters.push_back({"r'", significant(o.r_obstacle), "m", "range of the β-agents"});
      d.parameters.push_back({"c_1^\\beta, c_2^\\beta", significant(o.c1_beta) + ", " + significant(o.c2_beta), "", "β-term gains"});
    }
    if (gamma)
      d.parameters.push_back({"c_1^\\gamma, c_2^\\gamma", significant(o.c1_gamma) + ", " + significant(o.c2_gamma), "", "γ-term gains"});
  } else {
    d.title = "Reynolds flocking of double integrators";
    std::string eq = "u_i =";
    std::string plus;
    const auto term = [&](const std::string& t) {
      eq += plus + " " + t;
      plus = " +";
    };
    if (s.alpha != 0.0) term("\\alpha \\sum_{j} a_{ij} (v_j - v_i)");
    if (s.beta != 0.0) term("\\beta \\sum_{j} a_{ij} (p_j - p_i)");
    if (s.gamma != 0.0) term("\\gamma \\sum_{j} a_{ij} s(p_i - p_j)");
    if (s.reference) term("k (v_{\\mathrm{ref}}(t) - v_i)");
    if (s.avoid) term("\\beta_o \\sum_{o} s_o(d_o(p_i))");
    if (s.goal) term("c_1 (g - p_i) - c_2 v_i");
    if (plus.empty()) term("0");
    d.equations.push_back(eq);
    if (s.gamma != 0.0) d.equations.push_back("s = -\\nabla U_{\\mathrm{rep}}, \\quad " + repulsive_tex(s.separation));
    if (s.avoid)  // the obstacles' own potential, not the separation's
      d.equations.push_back("s_o = -\\nabla U_{o}, \\quad " +
                            std::regex_replace(repulsive_tex(s.avoid->potential), std::regex("U_\\{\\\\mathrm\\{rep\\}\\}"), "U_{o}"));
    if (s.reference)
      d.equations.push_back("v_{\\mathrm{ref}}(t) = R \\omega (-\\sin \\omega t, \\cos \\omega t)");
    d.parameters = {{"\\alpha", significant(s.alpha), "1/s", "alignment gain (R1)"},
                    {"\\beta", significant(s.beta), "1/s²", "cohesion gain (R2)"},
                    {"\\gamma", significant(s.gamma), "", "separation gain (R3)"}};
    if (s.gamma != 0.0) add_repulsive(d.parameters, s.separation, "separation");
    if (s.reference) {
      d.parameters.push_back({"R", significant(s.reference->radius), "m", "reference circle's radius"});
      d.parameters.push_back({"\\omega", significant(s.reference->omega), "rad/s", "reference's angular speed"});
      d.parameters.push_back({"k", significant(s.reference->gain), "1/s", "reference tracking gain"});
    }
    if (s.avoid) {
      d.parameters.push_back({"\\beta_o", significant(s.avoid->beta), "", "obstacle avoidance gain"});
      add_repulsive(d.parameters, s.avoid->potential, "obstacles");
    }
    if (s.goal) {
      d.parameters.push_back({"g", point(s.goal->position), "m", "goal"});
      d.parameters.push_back({"c_1", significant(s.goal->gain), "1/s²", "goal gain"});
      d.parameters.push_back({"c_2", significant(s.goal->damping < 0 ? 2 * std::sqrt(s.goal->gain) : s.goal->damping),
                              "1/s", "goal damping"});
    }
  }
  d.parameters.push_back({"", significant(s.tolerance), "m/s", "aligned when every velocity is within this of the mean"});
  return d;
}

LawDescription go_to_goal(const GoToGoalSpec& s) {
  LawDescription d;
  d.title = "each robot to its own goal";
  d.equations = {"u_i = k (g_i - p_i)"};
  d.parameters = {{"k", significant(s.gain), "1/s", "gain"}, {"k_\\theta", significant(s.turn_gain), "1/(m·s)", "turn gain (unicycles)"}};
  if (std::isfinite(s.speed_limit)) d.parameters.push_back({"v_{\\max}", significant(s.speed_limit), "m/s", "speed limit"});
  d.parameters.push_back({"", significant(s.tolerance), "m", "arrived within"});
  return d;
}

LawDescription go_to_pose(const GoToPoseSpec& s) {
  LawDescription d;
  d.title = "each unicycle to its own pose";
  if (s.law == GoToPoseSpec::Law::clf) {
    d.equations = {"v = \\gamma e \\cos \\alpha, \\quad \\omega = k \\alpha + \\gamma \\frac{\\cos \\alpha \\sin \\alpha}{\\alpha} (\\alpha + h \\vartheta)"};
    d.parameters = {{"\\gamma", significant(s.approach_angle_gain), "1/s", "approach gain"},
                    {"k", significant(s.desired_angle_gain), "1/s", "angle gain"},
                    {"h", significant(s.rotation_error_gain), "", "rotation error gain"}};
    if (std::isfinite(s.wheel_speed_limit))
      d.parameters.push_back({"", significant(s.wheel_speed_limit), "rad/s", "wheel speed limit"});
  } else {
    d.equations = {"v = k_v (\\cos \\theta, \\sin \\theta) \\cdot d, \\quad \\omega = 2\\, \\mathrm{wrap}(\\theta_g - \\theta) \\text{ once there}"};
    d.parameters = {{"k_v", significant(s.linear_velocity_gain), "1/s", "linear velocity gain"},
                    {"\\omega_{\\max}", significant(s.angular_velocity_limit), "rad/s", "angular velocity limit"},
                    {"v_{\\max}", significant(s.velocity_magnitude_limit), "m/s", "speed limit"},
                    {"", significant(s.position_error), "m", "turns to the goal's heading once within"},
                    {"", significant(s.rotation_error), "rad", "done turning within"}};
  }
  d.parameters.push_back({"", significant(s.tolerance), "m", "arrived within"});
  d.parameters.push_back({"", significant(s.heading_tolerance), "rad", "and heading within"});
  return d;
}

LawDescription formation(const FormationSpec& s) {
  LawDescription d;
  d.title = "distance-based formation";
  d.equations = {"u_i = k \\sum_{j} a_{ij} (\\|p_j - p_i\\|^2 - d_{ij}^2) (p_j - p_i)"};
  d.parameters = {{"k", significant(s.gain), "1/(m²·s)", "gain"}};
  // the target distances: one number when every listed pair shares it, else their range
  double lo = INFINITY, hi = 0.0;
  for (double v : s.distances)
    if (v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
  if (std::isfinite(lo))
    d.parameters.push_back({"d_{ij}", lo == hi ? significant(lo) : significant(lo) + " to " + significant(hi), "m",
                            lo == hi ? "target distance of every listed pair" : "target distances of the listed pairs"});
  if (std::isfinite(s.speed_limit)) d.parameters.push_back({"v_{\\max}", significant(s.speed_limit), "m/s", "speed limit"});
  d.parameters.push_back({"", significant(s.tolerance), "m", "formed within"});
  return d;
}

// a key named for a Greek letter is that letter ("delta" → δ), a short one is its own symbol (k, k_v)
std::string symbol_of(const std::string& key) {
  static const std::vector<std::string> greek = {
      "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
      "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega", "Gamma", "Delta",
      "Theta", "Lambda", "Xi", "Pi", "Sigma", "Phi", "Psi", "Omega"};
  const std::string stem = key.substr(0, key.find('_'));
  const std::string tail = key.size() > stem.size() ? key.substr(stem.size()) : "";
  const bool simple_tail = tail.empty() || (tail.size() <= 3 && tail.find('_', 1) == std::string::npos);
  if (std::find(greek.begin(), greek.end(), stem) != greek.end() && simple_tail) return "\\" + stem + tail;
  if (stem.size() == 1 && std::isalpha(static_cast<unsigned char>(stem[0])) && simple_tail) return key;
  return "";
}

// a key's value as the table prints it: numbers at 4 figures, lists and maps compactly
std::string value_text(const Json& v) {
  if (v.is_number()) return significant(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [](const Json& x) { return x.is_number(); })) {
    std::string out = "[";
    for (std::size_t k = 0; k < v.size() && k < 6; ++k) out += (k ? ", " : "") + significant(v[k].get<double>());
    return out + (v.size() > 6 ? ", … (" + std::to_string(v.size()) + " values)]" : "]");
  }
  std::string text = v.dump();
  return text.size() > 40 ? text.substr(0, 37) + "…" : text;
}

LawDescription custom(const CustomControllerSpec& s) {
  LawDescription d;
  d.title = "the user's law '" + s.type + "'";
  if (!s.equation.empty()) d.equations.push_back(s.equation);
  // its own keys, as the world gives them, under the symbols and units the user named
  const Json keys = params_json(s.params);
  for (auto it = keys.begin(); keys.is_object() && it != keys.end(); ++it) {
    const std::string& key = it.key();
    if (key == "type" || key == "equation" || key == "mapping" || key == "symbols" || key == "units") continue;
    const auto symbol = s.symbols.find(key);
    const auto unit = s.units.find(key);
    d.parameters.push_back({symbol != s.symbols.end() ? symbol->second : symbol_of(key), value_text(it.value()),
                            unit != s.units.end() ? unit->second : "", key});
  }
  return d;
}

void add_setting(LawDescription& d, const World& w) {
  std::vector<ParameterRow>& rows = d.parameters;
  std::string models;
  for (const Robot& r : w.robots) {
    const std::string m = model_name(r.model);
    if (models.find(m) == std::string::npos) models += (models.empty() ? "" : ", ") + m;
  }
  rows.push_back({"N", std::to_string(w.robots.size()), "", models.empty() ? "robots" : models});
  if (w.network) {
    const NetworkSpec& n = *w.network;
    std::string kind = n.type == NetworkSpec::Type::complete ? "all-to-all network"
                       : n.type == NetworkSpec::Type::graph  ? (n.directed ? "fixed directed graph" : "fixed graph")
                                                             : "radius network";
    if (n.type == NetworkSpec::Type::radius) rows.push_back({"\\rho", significant(n.rho), "m", kind + ": i hears j within"});
    else rows.push_back({"", "", "", kind});
    if (n.dropout > 0.0) rows.push_back({"", significant(n.dropout), "", "probability a message is lost"});
    if (n.delay > 0) rows.push_back({"\\tau", significant(static_cast<double>(n.delay) * w.time.dt), "s", "network delay"});
  }
  rows.push_back({"\\Delta t", significant(w.time.dt), "s", "time step"});
  rows.push_back({"T", significant(w.time.duration), "s", "duration"});
  rows.push_back({"", w.physics == Physics::box2d ? "Box2D" : "Euler", "", "physics"});
}

std::string digits_of(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  std::string s = text;
  std::string mantissa = s, exponent;
  if (const auto e = s.find('e'); e != std::string::npos) {
    mantissa = s.substr(0, e);
    exponent = s.substr(e + 1);
  }
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  if (exponent.empty()) return mantissa;
  const int power = std::stoi(exponent);
  return (mantissa == "1" ? "" : mantissa + "×") + "10" + superscript(power);
}

}  // namespace

std::string significant(double value, int digits) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "∞" : "−∞";
  if (value == 0.0) return "0";
  std::string s = digits_of(value, digits);
  if (s[0] == '-') s = "−" + s.substr(1);
  return s;
}

std::string tidy_numbers(const std::string& sentence) {
  // a decimal with a point or an exponent, not part of a word (robot names like "r2" stay)
  static const std::regex number(R"((^|[^\w.])(-?\d+\.\d+(?:[eE][-+]?\d+)?|-?\d+[eE][-+]?\d+)(?![\w.]))");
  std::string out;
  auto begin = sentence.cbegin();
  std::smatch m;
  while (std::regex_search(begin, sentence.cend(), m, number)) {
    out.append(begin, m[2].first);
    out += significant(std::strtod(m[2].str().c_str(), nullptr));  // ±HUGE_VAL or 0 past double's range, never a throw
    begin = m[2].second;
  }
  out.append(begin, sentence.cend());
  // the terminal's arrows as the page's
  for (std::size_t at = out.find(" -> "); at != std::string::npos; at = out.find(" -> ", at)) out.replace(at, 4, " → ");
  return out;
}

LawDescription describe_law(const World& world) {
  // a tolerance is the analysis's criterion: the table gives the one the run was judged by
  World judged = world;
  const AnalysisPlan plan = plan_analyses(world);
  if (auto* c = std::get_if<ConsensusSpec>(&judged.controller); c && plan.consensus) c->tolerance = plan.consensus->tolerance;
  if (auto* f = std::get_if<FlockingSpec>(&judged.controller); f && plan.flocking) f->tolerance = plan.flocking->tolerance;
  if (auto* f = std::get_if<FormationSpec>(&judged.controller); f && plan.formation) f->tolerance = plan.formation->tolerance;
  LawDescription d = std::visit(
      [&](const auto& spec) -> LawDescription {
        using T = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<T, PotentialFieldSpec>) return potential_field(world, spec);
        else if constexpr (std::is_same_v<T, ConsensusSpec>) return consensus(spec);
        else if constexpr (std::is_same_v<T, FlockingSpec>) return flocking(world, spec);
        else if constexpr (std::is_same_v<T, CustomControllerSpec>) return custom(spec);
        else if constexpr (std::is_same_v<T, GoToGoalSpec>) return go_to_goal(spec);
        else if constexpr (std::is_same_v<T, GoToPoseSpec>) return go_to_pose(spec);
        else if constexpr (std::is_same_v<T, FormationSpec>) return formation(spec);
        else return LawDescription{"no controller: the caller gave every step's controls", {}, {}};
      },
      judged.controller);
  add_setting(d, world);
  return d;
}

}  // namespace swarmbox

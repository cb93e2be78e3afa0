// `controller: {type: flocking, ...}`: Reynolds' three rules (the default law) or Olfati-Saber's
// algorithm (`law: olfati_saber`), each with the keys of its own; a key of the other law is refused
// with the reason.
#include <cmath>

#include "controller_readers.hpp"

namespace swarmbox {
namespace {

const std::vector<std::string> kReynoldsKeys = {"alpha", "beta", "gamma", "separation", "avoid"};
const std::vector<std::string> kOlfatiSaberKeys = {"d",        "r",       "epsilon",    "a",          "b",
                                                   "h_alpha",  "h_beta",  "d_obstacle", "r_obstacle", "c1_alpha",
                                                   "c2_alpha", "c1_beta", "c2_beta",    "c1_gamma",   "c2_gamma"};

double read_positive(MapReader& m, const std::string& key, double fallback) {
  return read_gain(m, key, fallback, false);
}

// a bump's h, in (0, 1)
double read_bump(MapReader& m, const std::string& key, double fallback) {
  const double h = read_positive(m, key, fallback);
  if (h >= 1.0) m.source().fail(m.optional(key), m.path_of(key), "must be in (0, 1)");
  return h;
}

// a gain c₁ and its c₂, which defaults to 2√c₁
void read_gain_pair(MapReader& m, const std::string& name, double fallback, double& c1, double& c2) {
  c1 = read_gain(m, "c1_" + name, fallback);
  c2 = read_gain(m, "c2_" + name, 2.0 * std::sqrt(c1));
}

OlfatiSaberSpec read_olfati_saber(MapReader& m) {
  OlfatiSaberSpec o;
  o.d = read_positive(m, "d", 7.0);
  o.r = read_positive(m, "r", 1.2 * o.d);
  o.epsilon = read_positive(m, "epsilon", 0.1);
  o.a = read_positive(m, "a", 5.0);
  o.b = read_positive(m, "b", 5.0);
  if (o.a > o.b) m.source().fail(m.optional("a"), m.path_of("a"), "must be ≤ b (φ needs 0 < a ≤ b)");
  o.h_alpha = read_bump(m, "h_alpha", 0.2);
  o.h_beta = read_bump(m, "h_beta", 0.9);
  o.d_obstacle = read_positive(m, "d_obstacle", 0.6 * o.d);
  o.r_obstacle = read_positive(m, "r_obstacle", 1.2 * o.d_obstacle);
  read_gain_pair(m, "alpha", 3.0, o.c1_alpha, o.c2_alpha);
  read_gain_pair(m, "beta", 20.0, o.c1_beta, o.c2_beta);
  read_gain_pair(m, "gamma", 0.05, o.c1_gamma, o.c2_gamma);
  return o;
}

std::optional<CircleReference> read_reference(MapReader& m, bool with_gain) {
  const YamlSource& src = m.source();
  const YAML::Node reference = m.optional("reference");
  if (!reference.IsDefined()) return std::nullopt;
  MapReader r(src, reference, m.path_of("reference"));
  read_choice(src, r.required("type"), r.path_of("type"), {"circle"});
  CircleReference c;
  const YAML::Node radius = r.required("radius");
  c.radius = read_finite(src, radius, r.path_of("radius"));
  if (c.radius <= 0.0) src.fail(radius, r.path_of("radius"), "must be > 0, got " + radius.Scalar());
  c.omega = read_finite(src, r.required("omega"), r.path_of("omega"));
  if (with_gain)
    c.gain = read_gain(r, "gain", 1.0);
  else
    r.forbid("gain", "Olfati-Saber's γ-term tracks the reference with c1_gamma and c2_gamma");
  r.finish();
  return c;
}

std::optional<GoalFeedback> read_goal(MapReader& m, bool with_gains) {
  const YAML::Node goal = m.optional("goal");
  if (!goal.IsDefined() || goal.IsNull()) return std::nullopt;
  const YamlSource& src = m.source();
  MapReader g(src, goal, m.path_of("goal"));
  GoalFeedback feedback;
  feedback.position = read_vec2(src, g.required("position"), g.path_of("position"));
  if (with_gains) {
    feedback.gain = read_gain(g, "gain", 1.0, false);
    feedback.damping = read_gain(g, "damping", 2.0 * std::sqrt(feedback.gain));
  } else {
    for (const char* key : {"gain", "damping"})
      g.forbid(key, "Olfati-Saber's γ-term steers to the goal with c1_gamma and c2_gamma");
  }
  feedback.tolerance = read_gain(g, "tolerance", 2.0, false);
  g.finish();
  return feedback;
}

}  // namespace

FlockingSpec read_flocking(MapReader& m) {
  const YamlSource& src = m.source();
  FlockingSpec spec;
  const YAML::Node law = m.optional("law");
  if (law.IsDefined() && read_choice(src, law, m.path_of("law"), {"reynolds", "olfati_saber"}) == "olfati_saber")
    spec.law = FlockingSpec::Law::olfati_saber;
  const bool olfati = spec.law == FlockingSpec::Law::olfati_saber;
  if (olfati) {
    spec.olfati = read_olfati_saber(m);
    for (const std::string& key : kReynoldsKeys)
      m.forbid(key, "a key of Reynolds' law; law: olfati_saber uses d, r, a, b and the c1_/c2_ gains");
    if (m.has("reference") && m.has("goal"))
      src.fail(m.optional("goal"), m.path_of("goal"), "the γ-term follows a goal or a reference, not both");
  } else {
    spec.alpha = read_gain(m, "alpha", 1.0);
    spec.beta = read_gain(m, "beta", 0.0);
    spec.gamma = read_gain(m, "gamma", 0.0);
    spec.separation = read_repulsive(src, m.optional("separation"), m.path_of("separation"));
    for (const std::string& key : kOlfatiSaberKeys)
      m.forbid(key, "a key of Olfati-Saber's law: say law: olfati_saber to use it");
    const YAML::Node avoid = m.optional("avoid");
    if (avoid.IsDefined() && !avoid.IsNull()) {  // null: no avoidance, for --set controller.avoid=null
      // {beta, kind, n, influence}: the navigation's repulsive family, from the obstacles' perimeters
      MapReader a(src, avoid, m.path_of("avoid"));
      ObstacleAvoidanceSpec spec_avoid;
      spec_avoid.beta = read_gain(a, "beta", 1.0, false);
      spec_avoid.potential = read_repulsive_fields(a);
      a.finish();
      spec.avoid = spec_avoid;
    }
  }
  spec.reference = read_reference(m, !olfati);
  spec.goal = read_goal(m, !olfati);
  spec.tolerance = read_gain(m, "tolerance", spec.tolerance, false);
  return spec;
}

}  // namespace swarmbox

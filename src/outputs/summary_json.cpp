#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/outputs/verdicts.hpp"

#include <cmath>
#include <sstream>

#include "swarmbox/outputs/summary_detail.hpp"
#include "swarmbox/version.hpp"
#include "swarmbox/outputs/world_json.hpp"

namespace swarmbox {
namespace {

Json point(Vec2 p) {
  return Json::array({p.x, p.y});
}

Json robot_state(const State& s, std::size_t i) {
  return Json{{"x", s.x[i]},     {"y", s.y[i]},   {"theta", s.heading[i]},
              {"v", s.speed[i]}, {"vx", s.vx[i]}, {"vy", s.vy[i]}};
}

const char* kind_name(PairKind k) {
  return k == PairKind::robot_obstacle ? "robot_obstacle" : k == PairKind::robot_robot ? "robot_robot" : "robot_wall";
}

Json pair_json(const BodyPair& p) {
  Json j{{"kind", kind_name(p.kind)}};
  if (p.kind == PairKind::robot_obstacle) {
    j["robot"] = p.a;
    j["obstacle"] = p.b;
  } else if (p.kind == PairKind::robot_wall) {
    j["robot"] = p.a;
    j["wall"] = p.b;
  } else {
    j["robots"] = Json::array({p.a, p.b});
  }
  return j;
}

std::string pair_text(const World& world, const BodyPair& p) {
  std::ostringstream out;
  if (p.kind == PairKind::robot_obstacle)
    out << "robot " << p.a << " and obstacle " << p.b;
  else if (p.kind == PairKind::robot_wall)
    out << "robot " << p.a << " and " << wall_name(world, p.b);
  else
    out << "robots " << p.a << " and " << p.b;
  return out.str();
}

Json optional_time(const std::optional<std::int64_t>& step, double dt) {
  return step ? Json(static_cast<double>(*step) * dt) : Json(nullptr);
}

Json closest_json(const ClosestApproach& c, double dt) {
  if (!c.measured()) return nullptr;
  Json j = pair_json(c.pair);
  j.erase("kind");
  j["min"] = c.clearance;
  j["step"] = c.step;
  j["time"] = static_cast<double>(c.step) * dt;
  return j;
}

// Each robot and its own target: reached, when, how far off at the end.
Json arrival_json(const ArrivalOutcome& a) {
  Json robots = Json::array();
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const RobotArrival& r = a.robots[i];
    Json j{{"robot", i},
           {"goal", point(a.spec.goals[i])},
           {"reached", r.reached},
           {"time_reached", r.time_reached ? Json(*r.time_reached) : Json(nullptr)},
           {"final_error", r.final_error}};
    if (!a.spec.headings.empty()) {
      j["goal_heading"] = a.spec.headings[i];
      j["final_heading_error"] = *r.final_heading_error;
    }
    robots.push_back(j);
  }
  const auto all = a.time_all_reached();
  Json j{{"tolerance", a.spec.tolerance},
         {"reached", a.reached()},
         {"of", a.robots.size()},
         {"time_all_reached", all ? Json(*all) : Json(nullptr)},
         {"max_final_error", a.max_final_error()},
         {"robots", robots}};
  if (!a.spec.headings.empty()) j["heading_tolerance"] = a.spec.heading_tolerance;
  return j;
}

// How often and how much the barrier certificate changed the inputs, and any step it could not solve.
Json safety_json(const SafetyReport& s, double dt) {
  const BarrierSpec& b = s.spec;
  Json j{{"filter", "barrier_certificate"},
         {"form", "decentralized: each robot's own QP over its neighbours' half-planes, solved exactly"},
         {"gain", b.gain},
         {"safety_radius", b.safety_radius},
         {"magnitude_limit", std::isfinite(b.magnitude_limit) ? Json(b.magnitude_limit) : Json("none")},
         {"boundary", b.boundary},
         {"pair_cutoff", std::isfinite(s.cutoff) ? Json(s.cutoff) : Json("all pairs")},
         {"steps", s.steps},
         {"steps_changed", s.steps_changed},
         {"inputs_changed", s.robot_steps_changed},
         {"fraction_changed", s.steps > 0 ? static_cast<double>(s.steps_changed) / static_cast<double>(s.steps) : 0.0},
         {"mean_change", s.robot_steps_changed > 0 ? s.total_change / static_cast<double>(s.robot_steps_changed) : 0.0},
         {"max_change", s.max_change},
         {"infeasible", s.infeasible}};
  if (s.max_change_step >= 0)
    j["max_change_at"] = Json{{"step", s.max_change_step}, {"time", static_cast<double>(s.max_change_step) * dt},
                              {"robot", s.max_change_robot}};
  if (s.first_infeasible_step)
    j["first_infeasible"] =
        Json{{"step", *s.first_infeasible_step}, {"time", static_cast<double>(*s.first_infeasible_step) * dt},
             {"robot", s.first_infeasible_robot},
             {"then", "every bound relaxed to no approach (b ≥ 0), the input the closest to the nominal that allows"}};
  return j;
}

Json collisions_json(const World& world, const RunResult& r) {
  const CollisionReport& c = r.collisions;
  const double dt = world.time.dt;
  Json pairs = Json::array();
  for (std::size_t k : listed_pairs(c)) {
    const PairContacts& p = c.pairs[k];
    Json j = pair_json(p.pair);
    j["episodes"] = p.episodes;
    j["first_time"] = static_cast<double>(p.first_step) * dt;
    j["steps_in_contact"] = p.steps_in_contact;
    j["min_clearance"] = p.min_clearance;
    pairs.push_back(j);
  }
  Json j{{"count", c.episodes},          {"robot_obstacle", c.robot_obstacle},
         {"robot_robot", c.robot_robot}, {"first_time", optional_time(c.first_step, dt)},
         {"pair_count", c.pairs.size()}, {"pairs", pairs}};
  if (has_walls(world)) j["robot_wall"] = c.robot_wall;
  if (pairs_in_own_file(c))
    j["pairs_listed"] = "the " + std::to_string(kSummaryListed) + " closest of " + std::to_string(c.pairs.size()) +
                        " pairs; every pair in " + kContactsFile;
  if (r.box2d) {
    Json only_box2d = Json::array(), only_geometry = Json::array();
    for (const BodyPair& p : r.box2d->only_box2d) only_box2d.push_back(pair_json(p));
    for (const BodyPair& p : r.box2d->only_geometry) only_geometry.push_back(pair_json(p));
    j["box2d"] = Json{{"begin_events", r.box2d->begin_events},
                      {"agrees_with_geometry", r.box2d->agrees()},
                      {"only_box2d", only_box2d},
                      {"only_geometry", only_geometry}};
  }
  return j;
}

// Per-robot entries in one shape at any N: their count and robots.csv always, the list itself only
// up to kSummaryDetailLimit robots (docs/outputs.md)
Json robot_listing(std::size_t count, Json list) {
  Json j{{"count", count}, {"file", kRobotsFile}};
  if (!list.is_null()) j["list"] = std::move(list);
  return j;
}

Json goal_json(const World& world, const PotentialFieldSpec& spec, const NavigationOutcome& nav) {
  const bool own_file = robots_in_own_file(world);
  Json robots = own_file ? Json(nullptr) : Json::array();
  for (std::size_t i = 0; i < nav.robots.size() && !own_file; ++i) {
    const RobotNavigation& r = nav.robots[i];
    Json j{{"robot", i},
           {"final_distance", r.final_distance},
           {"reached", r.reached},
           {"time_reached", r.time_reached ? Json(*r.time_reached) : Json(nullptr)},
           {"at_equilibrium", r.at_equilibrium},
           {"blocked", r.blocked},
           {"final_gradient_norm", r.final_gradient_norm},
           {"final_speed", r.final_speed}};
    if (r.rest_point) {
      const StationaryPoint& p = *r.rest_point;
      j["rest_point"] =
          Json{{"position", point(p.position)},
               {"distance_to_goal", p.distance_to_goal},
               {"kind", p.kind},
               {"potential", p.potential},
               {"hessian_eigenvalues", Json::array({p.hessian_eigenvalues[0], p.hessian_eigenvalues[1]})}};
    }
    robots.push_back(j);
  }
  // robots resting at a stationary point of U that is not the goal: the classic failure
  Json stalled = Json::array();
  std::size_t stalled_count = 0;
  for (std::size_t i = 0; i < nav.robots.size(); ++i) {
    const RobotNavigation& r = nav.robots[i];
    if (!r.rest_point || r.reached) continue;
    if (++stalled_count > kSummaryListed && own_file) continue;  // the first ones tell the story
    stalled.push_back(Json{{"robot", i},
                           {"position", point(r.rest_point->position)},
                           {"distance_to_goal", r.rest_point->distance_to_goal},
                           {"kind", r.rest_point->kind}});
  }
  const auto all_time = nav.time_all_reached();
  return Json{{"position", point(spec.goal)},
              {"tolerance", spec.goal_tolerance},
              {"final_distance", nav.max_final_distance()},
              {"reached", nav.all_reached()},
              {"time_reached", all_time ? Json(*all_time) : Json(nullptr)},
              {"at_equilibrium", nav.all_at_equilibrium()},
              {"stalled_away_from_goal", stalled},
              {"stalled_count", stalled_count},
              {"verdicts", navigation_verdicts(world, nav)},
              {"robots", robot_listing(nav.robots.size(), std::move(robots))}};
}

}  // namespace

namespace {

// One sentence for a whole swarm: how many reached, rest elsewhere, are stuck, still move.
std::string swarm_verdict(const NavigationOutcome& nav) {
  std::size_t reached = 0, stalled = 0, blocked = 0, moving = 0;
  for (const RobotNavigation& r : nav.robots) {
    if (r.reached)
      ++reached;
    else if (r.rest_point)
      ++stalled;
    else if (r.blocked)
      ++blocked;
    else
      ++moving;
  }
  std::ostringstream out;
  out << reached << " of " << nav.robots.size() << " robots reached the goal; " << stalled
      << " came to rest at a stationary point of U away from it; " << blocked << " are stuck against a contact; "
      << moving << " are still moving (largest final distance " << nav.max_final_distance() << " m)";
  return out.str();
}

// Beyond this many robots the verdict is one sentence for all.
constexpr std::size_t kVerdictPerRobot = 10;

Json matrix_json(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

Json optional_number(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

// matrices are listed in full up to this size
constexpr std::size_t kMatrixLimit = 50;

// Past kSummaryDetailLimit robots, lists that grow with N keep their first kSummaryListed
// entries (beside their full count) and member lists become sizes.
bool big(std::size_t n) {
  return n > kSummaryDetailLimit;
}

std::size_t listed(std::size_t count, std::size_t n) {
  return big(n) ? std::min(count, kSummaryListed) : count;
}

Json groups_json(const std::vector<std::vector<int>>& groups, std::size_t n) {
  if (!big(n)) return groups;
  Json sizes = Json::array();
  for (std::size_t k = 0; k < listed(groups.size(), n); ++k) sizes.push_back(groups[k].size());
  return Json{{"count", groups.size()}, {"sizes", sizes}};
}

}  // namespace

Json graph_json(const GraphAnalysis& g) {
  Json eigenvalues = Json::array();
  const std::size_t n = g.n;
  for (std::size_t k = 0; k < listed(g.eigenvalues.size(), n); ++k)
    eigenvalues.push_back(Json::array({g.eigenvalues[k].real(), g.eigenvalues[k].imag()}));
  Json j{{"N", g.n},
         {"directed", g.directed},
         {"convention", "a_ij > 0: robot i hears robot j; D_ii = sum_j a_ij; L = D - A"}};
  if (g.n <= kMatrixLimit) {
    j["adjacency"] = matrix_json(g.adjacency);
    j["degree"] = matrix_json(g.degree);
    j["laplacian"] = matrix_json(g.laplacian);
  } else {
    j["matrices"] = "omitted above " + std::to_string(kMatrixLimit) + " robots";
  }
  j["eigenvalues"] = eigenvalues;  // [real, imaginary]
  if (!g.spectrum_complete)
    j["eigenvalues_listed"] = "from a sparse solver (N > " + std::to_string(kDenseSpectrumLimit) + "): the " +
                              std::to_string(kSparseSmallest) + " smallest and the largest of each component of over " +
                              std::to_string(kDenseComponent) + " robots, all of the smaller ones'" +
                              (eigenvalues.size() < g.eigenvalues.size() ? "; the first " + std::to_string(kSummaryListed) : "");
  else if (big(n))
    j["eigenvalues_listed"] = "the " + std::to_string(kSummaryListed) + " smallest of " + std::to_string(n);
  j["largest_eigenvalue"] = g.largest_eigenvalue;
  j["algebraic_connectivity"] = g.algebraic_connectivity;
  j[g.directed ? "strongly_connected_components" : "components"] = groups_json(g.components, n);
  j["spanning_tree"] = g.spanning_tree;
  if (g.directed) j["roots"] = g.roots;
  return j;
}

namespace {

// The label of predictions that belong to a law that did not drive the run.
std::string for_comparison(const std::string& prediction_of) {
  return "predicted by " + prediction_of + ", for comparison: another law drove the run";
}

// Why a measured rate cannot be set beside the predicted one.
// "0–4, 7, 9–11": a group's robots as ranges, at most six of them before "… (N robots)"
std::string members_text(const std::vector<int>& members) {
  std::ostringstream out;
  std::size_t ranges = 0, k = 0;
  for (; k < members.size() && ranges < 6; ++ranges) {
    std::size_t end = k;
    while (end + 1 < members.size() && members[end + 1] == members[end] + 1) ++end;
    out << (ranges ? ", " : "") << members[k];
    if (end > k) out << "–" << members[end];
    k = end + 1;
  }
  if (k < members.size()) out << ", … (" << members.size() << " robots)";
  return out.str();
}

// "robots 0–4 meet at (0.269, 0.05) within 2e-07 m, robots 5–8 at (1.9, 0.05) within 1e-07 m"
std::string split_groups_text(const NetworkSplit& split) {
  std::ostringstream out;
  constexpr std::size_t kShown = 5;
  for (std::size_t g = 0; g < split.groups.size() && g < kShown; ++g) {
    const bool alone = split.groups[g].size() == 1;
    out << (g ? ", " : "") << (alone ? "robot " : "robots ") << members_text(split.groups[g])
        << (alone ? " ends at (" : " meet at (") << split.points[g].x << ", " << split.points[g].y << ")";
    if (!alone) out << " within " << split.spreads[g] << " m";
  }
  if (split.groups.size() > kShown) out << ", and " << split.groups.size() - kShown << " more groups";
  return out.str();
}

std::string rate_caveat(const ConsensusOutcome& o) {
  if (o.split) {
    std::ostringstream out;
    out << "the network split at t = " << o.split->at << " s (into " << o.split->most_components
        << " components at most): the rate of the graph at t = 0 no longer applies";
    return out.str();
  }
  if (o.blocked) return "contact, not the graph, set the decay: the bodies stopped the robots before they met";
  if (o.network_changed) {
    const NetworkChange& c = *o.network_changed;
    std::ostringstream out;
    out << "the network changed as the robots moved (" << c.links_at_start << " links at t = 0, " << c.links_at_end
        << " at the end: " << c.gained << " gained, " << c.lost << " lost): the rate of the graph at t = 0 no longer applies";
    return out.str();
  }
  if (o.predicted.kind == ConsensusPrediction::Kind::none) return "no consensus is predicted, so no rate";
  if (o.repulsion) return "with repulsion the robots settle apart: there is no decay to fit";
  std::ostringstream out;
  if (o.initial_disagreement > 0.0 && o.final_disagreement > 1e-2 * o.initial_disagreement) {
    // measured: how far the run got, not a statement about samples it never reached
    out << "the run ended before the decay could be fitted: the disagreement fell only to "
        << 100.0 * o.final_disagreement / o.initial_disagreement << "% of its start (" << o.final_disagreement
        << " of " << o.initial_disagreement << " m); run longer";
    return out.str();
  }
  out << "too few samples between 1% of the initial disagreement and the arithmetic's floor to fit a rate ("
      << o.times.size() << " samples in all)";
  return out.str();
}

// "predicted 4.08/s (k·λ = 4/s continuous)"; an infinite discrete rate is a factor of 0: with
// dt·k·λ = 1 for every non-zero λ (all-to-all, dt·k·N = 1) the protocol lands on the point in one step
std::string predicted_rate(const ConsensusPrediction& p) {
  std::ostringstream out;
  if (std::isinf(p.rate_discrete))
    out << "predicted exact after one step, as dt·k·λ = 1";
  else
    out << "predicted " << p.rate_discrete << "/s";
  out << " (k·λ = " << p.rate_continuous << "/s continuous)";
  return out.str();
}

// "blocked by contact at 0.1 m: ...": what stopped the robots and what to change.
std::string blocked_text(const ContactBlock& b) {
  std::ostringstream out;
  out << "BLOCKED by contact at " << b.distance << " m (the bodies' radii sum " << b.radii
      << " m): the bodies' radii stop consensus (the closest robots touch from t = " << b.since
      << " s on while the disagreement stalls); use radius: 0 or physics: euler for the lab's point robots";
  return out.str();
}

}  // namespace

Json consensus_json(const ConsensusOutcome& o) {
  const ConsensusPrediction& p = o.predicted;
  const char* kind = p.kind == ConsensusPrediction::Kind::point           ? "point"
                     : p.kind == ConsensusPrediction::Kind::per_component ? "per_component"
                                                                          : "none";
  std::size_t n = 0;
  for (const auto& group : p.groups) n += group.size();
  Json points = Json::array(), finals = Json::array();
  for (std::size_t k = 0; k < listed(p.points.size(), n); ++k) points.push_back(point(p.points[k]));
  for (std::size_t k = 0; k < listed(o.final_points.size(), n); ++k) finals.push_back(point(o.final_points[k]));
  Json predicted{{"kind", kind},
                 {"explanation", p.explanation},
                 {"points", points},
                 {"groups", groups_json(p.groups, n)},
                 {"rate_continuous", p.rate_continuous},
                 {"step_factor", p.step_factor},
                 {"rate_discrete", p.rate_discrete},
                 {"stable", p.stable},
                 {"dt_bound", p.dt_bound}};
  if (!o.prediction_of.empty()) predicted["for_comparison"] = for_comparison(o.prediction_of);
  Json measured{{"final_centroid", point(o.final_centroid)},
                {"final_points", finals},
                {"point_error", o.point_error},
                {"initial_disagreement", o.initial_disagreement},
                {"final_disagreement", o.final_disagreement},
                {"time_to_consensus", optional_number(o.time_to_consensus)},
                {"rate", optional_number(o.measured_rate)},
                {"fit_window", Json::array({o.fit_from, o.fit_to})},
                {"blocked", o.blocked.has_value()},
                {"blocked_at", o.blocked ? Json(o.blocked->distance) : Json(nullptr)},
                {"blocked_since", o.blocked ? Json(o.blocked->since) : Json(nullptr)},
                {"rate_comparable", o.rate_comparable()},
                {"rate_not_comparable_because", o.rate_comparable() ? Json(nullptr) : Json(rate_caveat(o))},
                {"measured_ahead", o.measured_ahead}};
  if (o.split) {
    Json points_at_end = Json::array(), spreads = Json::array();
    for (std::size_t k = 0; k < listed(o.split->points.size(), n); ++k) {
      points_at_end.push_back(point(o.split->points[k]));
      spreads.push_back(o.split->spreads[k]);
    }
    measured["split"] = Json{{"at", o.split->at},
                             {"most_components", o.split->most_components},
                             {"groups", groups_json(o.split->groups, n)},
                             {"points", points_at_end},
                             {"spreads", spreads}};
  } else {
    measured["split"] = nullptr;
  }
  measured["network_changed"] =
      o.network_changed ? Json{{"links_at_start", o.network_changed->links_at_start},
                               {"links_at_end", o.network_changed->links_at_end},
                               {"gained", o.network_changed->gained},
                               {"lost", o.network_changed->lost}}
                        : Json(nullptr);
  return Json{{"initial_centroid", point(o.initial_centroid)}, {"predicted", predicted}, {"measured", measured}};
}

namespace {
// where the positions of a consensus verdict are: the law's points, when they are not the axles
std::string measured_where(const ConsensusOutcome& o) {
  if (o.measured_ahead == 0.0) return "";
  std::ostringstream out;
  out << ". Measured at the points " << o.measured_ahead
      << " m ahead of the axles, the ones the law drives through controller.mapping";
  return out.str();
}
std::string consensus_verdict_text(const ConsensusOutcome& o);
}  // namespace

std::string consensus_verdict(const ConsensusOutcome& o) {
  return consensus_verdict_text(o) + measured_where(o);
}

std::string rate_not_comparable_because(const ConsensusOutcome& o) {
  return rate_caveat(o);
}

namespace {
std::string consensus_verdict_text(const ConsensusOutcome& o) {
  std::ostringstream out;
  const ConsensusPrediction& p = o.predicted;
  if (!o.prediction_of.empty()) out << "(" << for_comparison(o.prediction_of) << ") ";
  if (o.blocked) {
    // every claim below is what happened, not what the graph promised
    out << "consensus: predicted " << p.explanation << "; " << blocked_text(*o.blocked) << ". The centroid"
        << (p.points.size() > 1 ? "s are" : " is") << " within " << o.point_error << " m of the predicted point"
        << (p.points.size() > 1 ? "s" : "");
    for (Vec2 q : p.points) out << " (" << q.x << ", " << q.y << ")";
    out << ", but the robots did not meet: disagreement " << o.final_disagreement << " m at the end. Rate: "
        << predicted_rate(p) << ", measured ";
    if (o.measured_rate)
      out << *o.measured_rate << "/s";
    else
      out << "n/a";
    out << ", not comparable: " << rate_caveat(o);
    if (!p.stable) out << ". WARNING: dt exceeds the stability bound " << p.dt_bound << " s";
    return out.str();
  }
  if (o.split) {
    // what happened first; the prediction after it, as the graph at t = 0's
    out << "consensus: SPLIT: the network broke apart at t = " << o.split->at << " s; at the end "
        << o.split->groups.size() << " groups: " << split_groups_text(*o.split) << ". Predicted for the network at t = 0 ("
        << p.explanation << ")";
    if (p.kind != ConsensusPrediction::Kind::none) {
      out << ": point" << (p.points.size() > 1 ? "s" : "");
      for (Vec2 q : p.points) out << " (" << q.x << ", " << q.y << ")";
      out << ", not reached: a robot ends " << o.point_error << " m from it";
    }
    out << ". Rate: " << predicted_rate(p) << ", not comparable: " << rate_caveat(o);
    if (!p.stable) out << ". WARNING: dt exceeds the stability bound " << p.dt_bound << " s";
    return out.str();
  }
  out << "consensus: " << p.explanation << ". ";
  if (p.kind != ConsensusPrediction::Kind::none) {
    out << "Predicted point" << (p.points.size() > 1 ? "s" : "");
    for (Vec2 q : p.points) out << " (" << q.x << ", " << q.y << ")";
    out << ", reached within " << o.point_error << " m; disagreement " << o.final_disagreement << " m at the end";
    if (o.time_to_consensus) out << ", below tolerance from t = " << *o.time_to_consensus << " s";
    out << ". Rate: " << predicted_rate(p) << ", measured ";
    if (o.measured_rate)
      out << *o.measured_rate << "/s";
    else
      out << "n/a";
    if (o.measured_rate && !o.rate_comparable()) out << ", not comparable: " << rate_caveat(o);
  } else {
    out << "Final disagreement " << o.final_disagreement << " m";
  }
  if (!p.stable) out << ". WARNING: dt exceeds the stability bound " << p.dt_bound << " s";
  return out.str();
}
}  // namespace

namespace {

Json finite_or_null(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

// What contact did to the flock, said instead of what the law alone would have done.
std::string packing_text(const FlockingOutcome& o) {
  std::ostringstream out;
  out << "contact, not the law, set the final packing: the closest robots sit at " << o.min_separation_final
      << " m, the bodies' radii sum " << o.contact_distance << " m, from t = " << *o.packed_since << " s on";
  if (!o.law_separates)
    out << " (R2 cohesion without separation draws point robots to one point; use radius: 0 or physics: euler for "
           "the lab's point robots)";
  else
    out << " (the law's separation did not hold the bodies apart)";
  out << ", so the cohesion radius " << o.cohesion_radius << " m is the bodies' packing";
  if (!o.time_aligned) out << "; the velocities never aligned within tolerance while the bodies touched";
  return out.str();
}

}  // namespace

Json flocking_json(const FlockingOutcome& o) {
  auto optional_point = [](const std::optional<Vec2>& p) { return p ? point(*p) : Json(nullptr); };
  Json j{{"initial_mean_velocity", point(o.initial_mean_velocity)},
         {"final_mean_velocity", point(o.final_mean_velocity)},
         {"predicted_velocity", optional_point(o.predicted_velocity)},
         {"velocity_error", o.predicted_velocity ? Json(o.velocity_error) : Json(nullptr)},
         {"initial_velocity_disagreement", o.initial_velocity_disagreement},
         {"final_velocity_disagreement", o.final_velocity_disagreement},
         {"time_aligned", optional_number(o.time_aligned)},
         {"cohesion_radius", o.cohesion_radius},
         {"min_separation", std::isfinite(o.min_separation) ? Json(o.min_separation) : Json(nullptr)},
         {"min_separation_final", finite_or_null(o.min_separation_final)},
         {"min_separation_last_quarter", finite_or_null(o.min_separation_last_quarter)},
         {"packed_by_contact", o.packed_since.has_value()},
         {"packed_since", optional_number(o.packed_since)},
         {"contact_distance", o.contact_distance},
         {"final_components", o.final_components},
         {"max_components", o.max_components},
         {"tracking_error", optional_number(o.tracking_error)},
         {"steady_state_error", optional_number(o.steady_state_error)},
         {"centroid_path_radius", optional_number(o.centroid_path_radius)},
         {"predicted_path_radius", optional_number(o.predicted_path_radius)}};
  if (!o.prediction_of.empty()) j["predictions_for_comparison"] = for_comparison(o.prediction_of);
  j["fragmented"] = nullptr;
  if (o.final_components > 1) {
    std::size_t n = 0;
    std::vector<std::vector<int>> groups;
    for (const FlockFragment& f : o.fragments) n += f.robots.size(), groups.push_back(f.robots);
    Json centroids = Json::array(), velocities = Json::array(), spreads = Json::array();
    for (std::size_t k = 0; k < listed(o.fragments.size(), n); ++k) {
      centroids.push_back(point(o.fragments[k].centroid));
      velocities.push_back(point(o.fragments[k].mean_velocity));
      spreads.push_back(o.fragments[k].velocity_spread);
    }
    j["fragmented"] = Json{{"at", optional_number(o.fragmented_at)},
                           {"initial_components", o.initial_components},
                           {"groups", groups_json(groups, n)},
                           {"centroids", centroids},
                           {"mean_velocities", velocities},
                           {"velocity_spreads", spreads}};
  }
  if (o.lattice) {
    const LatticeOutcome& l = *o.lattice;
    auto measures = [](const LatticeMeasures& m) {
      return Json{{"edges", m.edges},
                  {"deviation_energy", m.deviation_energy},
                  {"relative_connectivity", m.relative_connectivity},
                  {"velocity_mismatch", m.velocity_mismatch},
                  {"mean_neighbor_distance",
                   std::isfinite(m.mean_neighbor_distance) ? Json(m.mean_neighbor_distance) : Json(nullptr)}};
    };
    const double spacing = l.final.mean_neighbor_distance;
    j["lattice"] = Json{{"d", l.d},
                        {"r", l.r},
                        {"initial", measures(l.initial)},
                        {"final", measures(l.final)},
                        {"min_relative_connectivity", l.min_connectivity},
                        {"spacing_error", std::isfinite(spacing) ? Json((spacing - l.d) / l.d) : Json(nullptr)}};
  }
  if (o.goal_distance)
    j["goal"] = Json{{"final_centroid_distance", *o.goal_distance},
                     {"tolerance", o.goal_tolerance},
                     {"reached", *o.goal_distance <= o.goal_tolerance},
                     {"time_reached", optional_number(o.time_at_goal)}};
  return j;
}

namespace {
// "the network broke apart at t = 2.1 s; at the end 2 groups: robots 0–4 at (1, 2) moving (0.5, 0)
// within 1e-3 m/s, robots 5–8 at ..."
std::string fragments_text(const FlockingOutcome& o) {
  std::ostringstream out;
  if (o.initial_components == 1)
    out << "the network broke apart at t = " << (o.fragmented_at ? *o.fragmented_at : NAN) << " s";
  else
  {
    out << "the network started in " << o.initial_components << " pieces";
    if (o.fragmented_at) out << ", and broke further apart at t = " << *o.fragmented_at << " s";
  }
  out << "; at the end " << o.final_components << " groups";
  constexpr std::size_t kShown = 5;
  for (std::size_t g = 0; g < o.fragments.size() && g < kShown; ++g) {
    const FlockFragment& f = o.fragments[g];
    const bool alone = f.robots.size() == 1;
    out << (g ? ", " : ": ") << (alone ? "robot " : "robots ") << members_text(f.robots) << " at (" << f.centroid.x
        << ", " << f.centroid.y << ") moving (" << f.mean_velocity.x << ", " << f.mean_velocity.y << ")";
    if (!alone) out << " within " << f.velocity_spread << " m/s";
  }
  if (o.fragments.size() > kShown) out << ", and " << o.fragments.size() - kShown << " more groups";
  return out.str();
}
}  // namespace

std::string flocking_verdict(const FlockingOutcome& o) {
  std::ostringstream out;
  if (!o.prediction_of.empty()) out << "(" << for_comparison(o.prediction_of) << ") ";
  // what happened first: a flock in pieces is no flock, however its mean moves
  const bool fragmented = o.final_components > 1;
  out << "flocking: ";
  if (fragmented) out << "FRAGMENTED: " << fragments_text(o) << ". Over all the robots: ";
  out << "velocity disagreement " << o.initial_velocity_disagreement << " -> " << o.final_velocity_disagreement
      << " m/s";
  if (o.time_aligned) out << " (aligned from t = " << *o.time_aligned << " s)";
  out << "; mean velocity (" << o.final_mean_velocity.x << ", " << o.final_mean_velocity.y << ")";
  if (o.predicted_velocity)
    out << ", predicted (" << o.predicted_velocity->x << ", " << o.predicted_velocity->y << "), off by "
        << o.velocity_error << (fragmented ? " (the mean of the groups' velocities, not one they share)" : "");
  if (o.packed_since)
    out << "; " << packing_text(o);
  else
    out << "; cohesion radius " << o.cohesion_radius << " m";
  if (std::isfinite(o.min_separation))
    out << "; closest robots " << o.min_separation << " m apart over the run, " << o.min_separation_final
        << " m at the end, " << o.min_separation_last_quarter << " m at the closest over the last quarter";
  if (!fragmented) {
    out << "; " << o.final_components << " component at the end";
    if (o.max_components > o.final_components) out << " (up to " << o.max_components << ", joined again)";
  } else if (o.max_components > o.final_components) {
    out << "; up to " << o.max_components << " components during the run";
  }
  if (o.tracking_error)
    out << "; tracking error " << *o.tracking_error << " m/s (" << *o.steady_state_error
        << " m/s beyond the first-order lag), centroid circle radius "
        << (o.centroid_path_radius ? *o.centroid_path_radius : NAN) << " m (predicted " << *o.predicted_path_radius
        << ")";
  if (o.lattice) {
    const LatticeOutcome& l = *o.lattice;
    out << "; α-lattice: deviation energy " << l.initial.deviation_energy << " -> " << l.final.deviation_energy
        << " m², neighbours " << l.final.mean_neighbor_distance << " m apart on average (d = " << l.d
        << "), relative connectivity " << l.final.relative_connectivity;
  }
  if (o.goal_distance) {
    out << "; centroid " << *o.goal_distance << " m from the goal";
    if (o.time_at_goal) out << " (within " << o.goal_tolerance << " m from t = " << *o.time_at_goal << " s)";
  }
  return out.str();
}

std::vector<std::string> navigation_verdicts(const World& world, const NavigationOutcome& nav) {
  (void)world;
  std::vector<std::string> lines;
  if (nav.robots.size() > kVerdictPerRobot) return {swarm_verdict(nav)};
  for (std::size_t i = 0; i < nav.robots.size(); ++i) {
    const RobotNavigation& r = nav.robots[i];
    std::ostringstream out;
    out << "robot " << i << ": ";
    if (r.reached) {
      out << "reached the goal (final distance " << r.final_distance << " m";
      if (r.time_reached) out << ", first within tolerance at t = " << *r.time_reached << " s";
      out << ")";
      if (r.rest_point && r.final_distance > 1e-3)
        out << "; it rests at a " << r.rest_point->kind << " of U " << r.final_distance
            << " m from the goal, where the obstacles' repulsion balances the attraction";
    } else if (r.rest_point) {
      const StationaryPoint& p = *r.rest_point;
      out << "did NOT reach the goal: it came to rest at a "
          << (std::string(p.kind) == "minimum" ? "local minimum" : p.kind) << " of U at (" << p.position.x << ", "
          << p.position.y << "), " << p.distance_to_goal
          << " m from the goal, where the repulsion cancels the attraction";
    } else if (r.blocked) {
      out << "did not reach the goal: it is stuck, at rest where the field still pushes it (|grad U| "
          << r.final_gradient_norm << "), held by a contact; final distance " << r.final_distance << " m";
    } else {
      out << "did not reach the goal and is still moving at the end (final distance " << r.final_distance
          << " m, speed " << r.final_speed << " m/s, |grad U| " << r.final_gradient_norm << "): run longer";
    }
    lines.push_back(out.str());
  }
  return lines;
}

std::string collision_verdict(const World& world, const RunResult& r) {
  std::ostringstream out;
  const CollisionReport& c = r.collisions;
  if (c.episodes == 0) {
    out << "no collisions";
  } else {
    out << c.episodes << " collision episode" << (c.episodes == 1 ? "" : "s") << " (" << c.robot_obstacle
        << " robot-obstacle, " << c.robot_robot << " robot-robot"
        << (has_walls(world) ? ", " + std::to_string(c.robot_wall) + " robot-wall" : std::string())
        << "); first at t = " << static_cast<double>(*c.first_step) * world.time.dt << " s between "
        << pair_text(world, c.pairs.front().pair);
  }
  if (const auto m = c.min_clearance()) out << "; minimum clearance " << *m << " m";
  return out.str();
}

Json metrics_json(const std::vector<MetricSeries>& metrics) {
  Json j = Json::object();
  for (const MetricSeries& m : metrics) {
    const bool any = m.steps > 0;  // a run that failed before its first step measured nothing
    j[m.name] = Json{{"source", m.source},
                     {"final", any ? Json(m.final) : Json(nullptr)},
                     {"min", any ? Json(m.min) : Json(nullptr)},
                     {"max", any ? Json(m.max) : Json(nullptr)},
                     {"mean", any ? Json(m.mean) : Json(nullptr)},
                     {"time_of_min", any ? Json(m.time_of_min) : Json(nullptr)},
                     {"time_of_max", any ? Json(m.time_of_max) : Json(nullptr)},
                     {"steps", m.steps}};
  }
  return j;
}

Json summary_json(const World& world, const RunResult& r) {
  const bool own_file = robots_in_own_file(world);
  Json robots = own_file ? Json(nullptr) : Json::array();
  for (std::size_t i = 0; i < world.robots.size() && !own_file; ++i) {
    robots.push_back(Json{{"robot", i},
                          {"model", to_string(world.robots[i].model)},
                          {"radius", world.robots[i].radius},
                          {"initial", robot_state(r.initial, i)},
                          {"final", robot_state(r.final, i)}});
  }
  const double dt = world.time.dt;
  const auto min_clearance = r.collisions.min_clearance();
  Json j{{"swarmbox_version", SWARMBOX_VERSION_STRING},
         {"schema_version", kSummarySchemaVersion},
         {"world", Json{{"name", world.name}, {"file", world.source}, {"seed", world.seed}}},
         {"physics", to_string(world.physics)},
         {"dt", dt},
         {"duration", world.time.duration},
         {"steps", world.time.steps},
         {"robots", robot_listing(world.robots.size(), std::move(robots))},
         {"collisions", collisions_json(world, r)},
         {"min_clearance", min_clearance ? Json(*min_clearance) : Json(nullptr)},
         {"clearance", Json{{"robot_obstacle", closest_json(r.collisions.closest_robot_obstacle, dt)},
                            {"robot_robot", closest_json(r.collisions.closest_robot_robot, dt)}}}};
  if (has_walls(world)) j["clearance"]["robot_wall"] = closest_json(r.collisions.closest_robot_wall, dt);
  if (r.safety) j["safety"] = safety_json(*r.safety, dt);
  j["controller"] = driver_of(world);
  j["controller_params"] = world.driven_by.empty() ? controller_json(world.controller) : Json(nullptr);
  if (!world.driven_by.empty() && !std::holds_alternative<NoController>(world.controller))
    // the world's own law did not run: its analyses measure this run; its predictions are its own,
    // for comparison
    j["world_controller"] = Json{{"type", controller_type(world.controller)},
                                 {"params", controller_json(world.controller)},
                                 {"used", false},
                                 {"note", unused_law_note(world) +
                                              ": its analyses measure this run, its predictions are for comparison"}};
  // the analyses that followed the run, whoever drove it (analysis_plan.hpp)
  if (r.navigation && r.navigation_spec) j["goal"] = goal_json(world, *r.navigation_spec, *r.navigation);
  if (r.arrival) j["arrival"] = arrival_json(*r.arrival);
  if (r.flocking) j["flocking"] = flocking_json(*r.flocking);
  if (r.consensus) {
    j["graph"] = graph_json(r.consensus->graph);
    j["consensus"] = consensus_json(*r.consensus);
  }
  // a lossy or late network, noisy sensing: the analyses measured the run, their predictions are
  // the ideal network's
  if (const std::string imperfect = imperfections_of(world); !imperfect.empty()) {
    j["imperfections"] = imperfect;
    const Json note = imperfect + "; the predictions are the ideal network's, for comparison";
    if (r.consensus) j["consensus"]["network_conditions"] = note;
    if (r.flocking) j["flocking"]["network_conditions"] = note;
  }
  if (!r.metrics.empty()) j["metrics"] = metrics_json(r.metrics);
  if (!r.analyses.empty()) {
    Json analyses = Json::object();
    for (const auto& [name, block] : r.analyses) analyses[name] = block;
    j["analyses"] = analyses;
  }
  if (world.expect && r.expectations.size() == world.expect->checks.size()) {
    Json checks = Json::array();
    bool all = true;
    for (const CheckResult& c : check_expectations(world, r)) {
      checks.push_back(Json{{"check", c.name}, {"passed", c.passed}, {"message", c.message}});
      all = all && c.passed;
    }
    j["expectations"] = Json{{"passed", all}, {"checks", checks}};
  }
  j["verdicts"] = run_verdicts(world, r);  // the sentences `swarmbox run` prints: reports read them back
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace swarmbox

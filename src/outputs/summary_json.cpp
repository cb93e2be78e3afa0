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
                {"rate_not_comparable_because", o.rate_comparable() ? Json(nullptr) : Json(rate_not_comparable_because(o))},
                {"rate_not_comparable_label", o.rate_comparable() ? Json(nullptr) : Json(rate_not_comparable_label(o))},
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

Json finite_or_null(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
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
  Json findings = Json::array();  // the same, each analysis's as data
  for (const Finding& f : r.findings)
    findings.push_back(Json{{"analysis", f.analysis},
                            {"outcome", f.outcome},
                            {"achieved", f.achieved},
                            {"statements", f.statements},
                            {"shortfall", f.achieved ? Json(nullptr) : Json(f.shortfall)},
                            {"assumptions", f.assumptions}});
  j["findings"] = findings;
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace swarmbox

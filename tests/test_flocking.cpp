// Flocking against theory: the common velocity, the offsets alignment alone leaves, separation and
// contacts, circle tracking, and fragmentation of radius networks.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>

#include "support.hpp"
#include "swarmbox/analysis/lattice_metrics.hpp"
#include "swarmbox/control/flocking.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/study/sweep.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

Override euler() {
  return parse_override("physics=euler");
}

Vec2 mean_initial(const World& w, bool velocity) {
  Vec2 m;
  for (const Robot& r : w.robots) m += velocity ? r.init.velocity : r.init.position;
  return (1.0 / static_cast<double>(w.robots.size())) * m;
}

}  // namespace

TEST_CASE("alignment on a connected undirected network ends at the mean initial velocity") {
  for (const char* file :
       {"flocking_r1_5.yaml", "flocking_r1_10.yaml", "flocking_r1r2r3_10.yaml", "flocking_radius.yaml"}) {
    CAPTURE(file);
    const World world = lab_world(file, {euler()});
    const RunResult r = simulate(world);
    REQUIRE(r.flocking.has_value());
    const Vec2 v0 = mean_initial(world, true);
    REQUIRE(r.flocking->predicted_velocity.has_value());
    CHECK(norm(*r.flocking->predicted_velocity - v0) < 1e-15);
    CHECK(norm(r.flocking->final_mean_velocity - v0) < 1e-9);
    // and every robot moves with it
    for (std::size_t i = 0; i < r.final.size(); ++i) CHECK(norm(r.final.velocity(i) - v0) < 0.05);
  }
}

TEST_CASE("alignment alone leaves the relative positions at the offsets theory predicts") {
  // complete graph, Euler: v_i − v̄ = (1 − dt α N)^k (v_i(0) − v̄), so Σ_k dt (v_i − v̄) = (v_i(0) − v̄)/(α N)
  for (const char* file : {"flocking_r1_5.yaml", "flocking_r1_10.yaml"}) {
    CAPTURE(file);
    const World world = lab_world(file, {euler()});
    const RunResult r = simulate(world);
    const double alpha = std::get<FlockingSpec>(world.controller).alpha, n = static_cast<double>(world.robots.size());
    const Vec2 p0 = mean_initial(world, false), v0 = mean_initial(world, true);
    Vec2 pT;
    for (std::size_t i = 0; i < r.final.size(); ++i) pT += (1.0 / n) * r.final.position(i);
    for (std::size_t i = 0; i < r.final.size(); ++i) {
      const Robot& robot = world.robots[i];
      const Vec2 predicted = robot.init.position - p0 + (1.0 / (alpha * n)) * (robot.init.velocity - v0);
      CHECK(norm((r.final.position(i) - pT) - predicted) < 1e-9);
    }
    // they drifted: the formation is not the initial one
    CHECK(norm((r.final.position(0) - pT) - (world.robots[0].init.position - p0)) > 0.05);
  }
}

TEST_CASE("separation keeps robots apart and without it Box2D reports contacts") {
  for (const char* file : {"flocking_r1r2r3_5.yaml", "flocking_r1r2r3_10.yaml"}) {
    CAPTURE(file);
    const RunResult r = simulate(lab_world(file));
    CHECK(r.collisions.episodes == 0);
    CHECK(r.flocking->min_clearance > 0.0);
    CHECK(r.flocking->cohesion_radius < 2.0);  // and the flock holds together
  }
  for (const char* file : {"flocking_r1r2_5.yaml", "flocking_r1r2_10.yaml"}) {
    CAPTURE(file);
    const RunResult r = simulate(lab_world(file));
    CHECK(r.collisions.robot_robot > 0);
    REQUIRE(r.box2d.has_value());
    CHECK(r.box2d->begin_events > 0);
    CHECK(r.box2d->agrees());
    // the bodies stop each other: no overlap deeper than Box2D's slop
    CHECK(r.collisions.closest_robot_robot.clearance > -0.01);
  }
}

TEST_CASE("a flock tracking a circle runs round a circle of radius close to R") {
  for (const char* file : {"flocking_circle_complete.yaml", "flocking_circle_radius.yaml"}) {
    CAPTURE(file);
    const World world = lab_world(file);
    const RunResult r = simulate(world);
    const FlockingOutcome& f = *r.flocking;
    REQUIRE(f.steady_state_error.has_value());
    REQUIRE(f.centroid_path_radius.has_value());
    // past the transient only the first-order lag is left, and nothing beyond it
    CHECK(*f.steady_state_error < 1e-6);
    const double R = std::get<FlockingSpec>(world.controller).reference->radius;
    CHECK(std::abs(*f.centroid_path_radius - R) < 0.05 * R);
    CHECK(*f.centroid_path_radius == doctest::Approx(*f.predicted_path_radius).epsilon(1e-3));
    CHECK(r.collisions.episodes == 0);
  }
}

TEST_CASE("a smaller radius breaks the flock into more pieces") {
  const World base = lab_world("flocking_radius.yaml");
  const Sweep sweep = run_sweep(world_path("flocking_radius.yaml"), {}, *base.sweep);
  REQUIRE(sweep.rows.size() == 3);
  CHECK(sweep.rows.front().result.flocking->final_components > 1);
  CHECK(sweep.rows.back().result.flocking->final_components == 1);
  for (std::size_t k = 1; k < sweep.rows.size(); ++k)
    CHECK(sweep.rows[k].result.flocking->final_components <= sweep.rows[k - 1].result.flocking->final_components);
}

TEST_CASE("a flock whose network breaks apart is called fragmented: its groups, how they move, and when") {
  // before: the verdict led with the flock's alignment and predicted velocity as if it were one,
  // and said "2 components at the end" last; summary.json named no group
  // two trios flying apart: one network at t = 0, two soon after
  const RunResult r = simulate(world_from_yaml(
      "time: {dt: 0.01, duration: 5}\nphysics: euler\nrobots:\n"
      "  - {model: double_integrator, radius: 0, position: [[0, 0], [0.5, 0.3], [0.5, -0.3]], velocity: [-1, 0]}\n"
      "  - {model: double_integrator, radius: 0, position: [[1.5, 0], [2, 0.3], [2, -0.3]], velocity: [1, 0]}\n"
      "network: {type: radius, rho: 1.2}\ncontroller: {type: flocking, alpha: 0.2, beta: 0.1, gamma: 0}\n",
      "apart.yaml"));
  const FlockingOutcome& f = *r.flocking;
  REQUIRE(f.final_components > 1);
  REQUIRE(f.fragments.size() == static_cast<std::size_t>(f.final_components));
  REQUIRE(f.fragmented_at);
  CHECK(f.initial_components == 1);
  // the groups partition the robots, and no robot hears one of another group at the end
  std::vector<int> group_of(r.final.size(), -1);
  for (std::size_t g = 0; g < f.fragments.size(); ++g) {
    Vec2 v;
    for (int i : f.fragments[g].robots) {
      CHECK(group_of[static_cast<std::size_t>(i)] == -1);
      group_of[static_cast<std::size_t>(i)] = static_cast<int>(g);
      v += r.final.velocity(static_cast<std::size_t>(i));
    }
    v = (1.0 / static_cast<double>(f.fragments[g].robots.size())) * v;
    CHECK(norm(v - f.fragments[g].mean_velocity) < 1e-12);
  }
  for (std::size_t i = 0; i < r.final.size(); ++i) {
    CHECK(group_of[i] >= 0);
    for (std::size_t j = i + 1; j < r.final.size(); ++j)
      if (group_of[i] != group_of[j]) CHECK(norm(r.final.position(i) - r.final.position(j)) > 1.2);
  }
  const std::string verdict = flocking_verdict(f);
  INFO(verdict);
  CHECK(verdict.rfind("flocking: FRAGMENTED: the network broke apart at t = ", 0) == 0);
  CHECK(has(verdict, "groups: robots "));
  CHECK(has(verdict, "not one they share"));
  const Json j = flocking_json(f);
  REQUIRE(j["fragmented"].is_object());
  CHECK(j["fragmented"]["groups"].size() == f.fragments.size());
  CHECK(j["fragmented"]["at"] == *f.fragmented_at);

  CHECK(f.fragments.size() == 2);
  // a lattice too sparse for ρ = 2 starts in pieces: said so, not "broke apart"
  const RunResult sparse = simulate(lab_world("flocking_radius.yaml", {{"network.rho", "2"}}));
  REQUIRE(sparse.flocking->initial_components > 1);
  CHECK(has(flocking_verdict(*sparse.flocking), "FRAGMENTED: the network started in " +
                                                    std::to_string(sparse.flocking->initial_components) + " pieces"));
  const RunResult whole = simulate(lab_world("flocking_radius.yaml"));
  CHECK(whole.flocking->final_components == 1);
  CHECK(flocking_json(*whole.flocking)["fragmented"].is_null());
  CHECK_FALSE(has(flocking_verdict(*whole.flocking), "FRAGMENTED"));
}

TEST_CASE("the separation gain study spaces the flock wider as gamma grows") {
  const World base = lab_world("flocking_separation_gains.yaml");
  const Sweep sweep = run_sweep(world_path("flocking_separation_gains.yaml"), {}, *base.sweep);
  for (std::size_t k = 1; k < sweep.rows.size(); ++k) {
    CHECK(sweep.rows[k].result.flocking->min_separation > sweep.rows[k - 1].result.flocking->min_separation);
    CHECK(sweep.rows[k].result.flocking->cohesion_radius > sweep.rows[k - 1].result.flocking->cohesion_radius);
  }
}

TEST_CASE("the swarm worlds start without overlaps and run on the radius grid") {
  for (auto [file, duration] : {std::pair{"flocking_swarm_1000.yaml", "1"}, {"flocking_swarm_10000.yaml", "0.1"}}) {
    CAPTURE(file);
    const World world = lab_world(file, {parse_override(std::string("time.duration=") + duration)});
    const RunResult r = simulate(world);
    CHECK(r.collisions.episodes == 0);
    CHECK(norm(r.flocking->final_mean_velocity - mean_initial(world, true)) < 1e-4);  // Box2D's float
  }
}

TEST_CASE("flocking worlds are refused for the wrong model or a bad reference") {
  const std::string base = R"(name: f
time: {dt: 0.01, duration: 1}
robots:
  - {model: double_integrator, radius: 0.1, count: 2, position: [[0, 0], [1, 0]]}
network: {type: complete}
)";
  auto error = [&](const std::string& text) -> std::string {
    try {
      world_from_yaml(text, "f.yaml");
    } catch (const WorldError& e) {
      return e.what();
    }
    return "loaded";
  };
  CHECK(error(base + "controller: {type: flocking, reference: {type: circle, radius: 0, omega: 1}}\n")
            .find("controller.reference.radius: must be > 0") != std::string::npos);
  std::string single = base;
  single.replace(single.find("double_integrator"), 17, "single_integrator");
  CHECK(error(single + "controller: {type: flocking}\n").find("drives double_integrator robots") != std::string::npos);
  CHECK(error(base + "controller: {type: flocking, gama: 1}\n").find("did you mean 'gamma'?") != std::string::npos);
}

TEST_CASE("a radius network's components, counted on the workers, are those a breadth-first search finds") {
  // 20,000 points in a box where ρ = 0.7 leaves many pieces: big enough for the workers' split
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(0.0, 200.0);
  State s(20'000);
  for (std::size_t i = 0; i < s.size(); ++i) s.x[i] = coordinate(random), s.y[i] = coordinate(random);
  NetworkSpec spec;
  spec.type = NetworkSpec::Type::radius;
  spec.rho = 0.7;
  Network net(spec, s.size());
  net.update(s);
  std::vector<std::uint32_t> parent;
  const int counted = connected_components(net.neighbors(), s.size(), parent);

  const Neighbors& rows = net.neighbors();  // by robot id
  std::vector<char> seen(s.size(), 0);
  std::vector<std::uint32_t> queue;
  int searched = 0;
  for (std::uint32_t start = 0; start < s.size(); ++start) {
    if (seen[start]) continue;
    ++searched;
    seen[start] = 1;
    queue.assign(1, start);
    while (!queue.empty()) {
      const std::uint32_t i = queue.back();
      queue.pop_back();
      for (std::uint32_t e = rows.begin[i]; e < rows.begin[i + 1]; ++e)
        if (!seen[rows.index[e]]) seen[rows.index[e]] = 1, queue.push_back(rows.index[e]);
    }
  }
  CHECK(searched > 1000);
  CHECK(searched < 19'000);
  CHECK(counted == searched);

  // counted again in a walk over the grid, as the flocking law walks it (rows never laid out)
  Network walked(spec, s.size());
  walked.update(s);
  CHECK_FALSE(walked.walked_components().has_value());
  SlotCopy slots;
  slots.gather(s, walked.walk_order());
  const SlotState p = slots.state(spec.rho);
  std::atomic<std::size_t> rows_seen = 0, edges = 0;  // the rows come from parallel workers
  REQUIRE(walked.walk_rows([&](const StencilRow& row, std::uint32_t* forward) {
    ++rows_seen;
    std::uint32_t found = 0;
    for (int r = 0; r < row.count; ++r)
      for (std::uint32_t c = row.ranges[r].first; c < row.ranges[r].second; ++c) {
        const double dx = p.x[c] - p.x[row.slot], dy = p.y[c] - p.y[row.slot];
        if (c > row.slot && dx * dx + dy * dy < p.rho2) forward[found++] = c;
      }
    edges += found;
    return found;
  }));
  CHECK(rows_seen == s.size());
  CHECK(2 * edges == rows.index.size());  // the candidates hold every neighbour
  REQUIRE(walked.walked_components().has_value());
  CHECK(*walked.walked_components() == searched);
  walked.update(s);  // a new step: the count is the walk's of that step only
  CHECK_FALSE(walked.walked_components().has_value());
}

TEST_CASE("the flocking law walking the grid's candidates gives the same bits in vector lanes or not and the rows' sums to 1e-14") {
  // uniform starts at 1 robot per m² (overlaps and all), enough robots for the workers' split
  const std::size_t n = 3000;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(0.0, std::sqrt(static_cast<double>(n)));
  std::normal_distribution<double> speed(0.5, 0.7);
  State s(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = coordinate(random), s.y[i] = coordinate(random);
    s.vx[i] = speed(random), s.vy[i] = speed(random);
  }
  NetworkSpec net_spec;
  net_spec.type = NetworkSpec::Type::radius;
  net_spec.rho = 1.7;
  // and with a few robots flung far off (as a crowd's overlaps fling them), two of them close: the
  // grid keeps its dense core with those at its border, and the law still walks it
  State flung = s;
  const std::pair<double, double> far[] = {{1e4, 20.0}, {1e4 + 0.3, 20.2}, {-5e3, 30.0}, {40.0, 2e4}};
  for (std::size_t k = 0; k < std::size(far); ++k) flung.x[k] = far[k].first, flung.y[k] = far[k].second;
  const std::pair<double, const State*> runs[] = {{1.0, &s}, {2.0, &s}, {0.5, &s}, {1.0, &flung}};
  for (const auto& run : runs) {  // (0.5: not a whole power, no vector lanes for it)
    const double power = run.first;
    const State& at = *run.second;
    CAPTURE(power);
    const bool far_flung = &at == &flung;
    CAPTURE(far_flung);
    FlockingSpec spec;
    spec.alpha = 0.5, spec.beta = 0.05, spec.gamma = 0.1;
    spec.separation.n = power;

    // the rows as stored, by robot id, each summed in its own order; and each sum's scale, Σ|term|
    Network stored(net_spec, n);
    stored.update(at);
    const Neighbors& rows = stored.neighbors();
    Controls expected(n), scale(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = rows.begin[i]; k < rows.begin[i + 1]; ++k) {
        const std::uint32_t j = rows.index[k];
        const double dx = at.x[j] - at.x[i], dy = at.y[j] - at.y[i];
        const Vec2 sep = -repulsive_gradient(spec.separation, 1.0, Vec2{-dx, -dy});
        const Vec2 term{spec.alpha * (at.vx[j] - at.vx[i]) + spec.beta * dx + spec.gamma * sep.x,
                        spec.alpha * (at.vy[j] - at.vy[i]) + spec.beta * dy + spec.gamma * sep.y};
        expected.ux[i] += term.x, expected.uy[i] += term.y;
        scale.ux[i] += std::abs(term.x), scale.uy[i] += std::abs(term.y);
      }
    }
    std::vector<Controls> walked;
    for (const char* lanes : {"", "avx2", "off"}) {
      CAPTURE(lanes);
      if (*lanes) setenv("SWARMBOX_LANES", lanes, 1);
      const FlockingLaw law(spec, {});
      unsetenv("SWARMBOX_LANES");
      Network net(net_spec, n);
      net.update(at);
      Controls& u = walked.emplace_back(n);
      law.compute(at, net, u);
      CHECK(net.walked_components().has_value());  // the law walked the grid
      double worst = 0.0;  // |u − expected| / Σ|term|: the sums' order differs, nothing else
      for (std::size_t i = 0; i < n; ++i)
        worst = std::max({worst, std::abs(u.ux[i] - expected.ux[i]) / std::max(scale.ux[i], 1e-300),
                          std::abs(u.uy[i] - expected.uy[i]) / std::max(scale.uy[i], 1e-300)});
      CHECK(worst < 1e-14);
      CHECK(worst > 0.0);  // (the orders do differ: this is not the same sum)
      CHECK(u.ux == walked.front().ux);  // the same bits on every path
      CHECK(u.uy == walked.front().uy);
    }
  }
}

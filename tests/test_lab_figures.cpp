// The lab's small hurts in figures: headings wrapped and held at rest, the parameters and --sets in
// every subtitle, group labels in legends, the reference circle drawn, and legends that match.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "render/figure_layout.hpp"
#include "render/headings.hpp"
#include "render/reference_path.hpp"
#include "support.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/glyphs.hpp"
#include "swarmbox/sim/record.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

constexpr double kPi = std::numbers::pi;

Record recorded_run(const World& world, RunResult* result = nullptr) {
  Record record(world);
  RunOptions options;
  options.observers.push_back(&record);
  const RunResult r = simulate(world, options);
  if (result) *result = r;
  return record;
}

// every text the figure draws
std::vector<std::string> texts(const Figure& f) {
  std::vector<std::string> out;
  for (const VectorItem& item : f.list.vector_items())
    if (const auto* t = std::get_if<TextItem>(&item)) out.push_back(t->text);
  return out;
}

// in one text, or across texts drawn one after the other (a title on two lines)
bool has_text(const Figure& f, const std::string& words) {
  std::string all;
  for (const std::string& t : texts(f)) {
    if (t.find(words) != std::string::npos) return true;
    all += t + " ";
  }
  return all.find(words) != std::string::npos;
}

}  // namespace

TEST_CASE("angles wrap to the half-open interval from -pi to pi") {
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK(wrap_angle(kPi) == kPi);
  CHECK(wrap_angle(-kPi) == kPi);
  CHECK(wrap_angle(3 * kPi / 2) == doctest::Approx(-kPi / 2));
  CHECK(wrap_angle(-200.0) == doctest::Approx(-200.0 + 64 * kPi));
  // a series crossing π is cut there, each piece reaching the edge
  const auto pieces = angle_pieces({0, 1, 2}, {3.0, -3.0, -2.9});
  REQUIRE(pieces.size() == 2);
  CHECK(pieces[0].back().y == kPi);
  CHECK(pieces[1].front().y == -kPi);
  CHECK(pieces[0].back().x == doctest::Approx(pieces[1].front().x));
}

TEST_CASE("a unicycle at rest at its goal: the heading figures show stays within pi of zero and does not spin") {
  const World world = lab_world("unicycle_point_obstacle.yaml");
  const Record r = recorded_run(world);
  // the integrated θ does spin at rest (what the lab saw): it wanders far from its start
  double raw_span = 0.0;
  const double speed_end = std::fabs(double{r.speed[r.at(r.samples() - 1, 0)]});
  for (std::size_t k = 0; k < r.samples(); ++k) raw_span = std::max(raw_span, std::fabs(double{r.heading[r.at(k, 0)]}));
  INFO("max |θ| integrated " << raw_span << ", final speed " << speed_end);
  REQUIRE(speed_end < kRestSpeed);
  const std::vector<double> shown = shown_headings(r, 0);
  std::size_t at_rest = 0;
  for (std::size_t k = 0; k < r.samples(); ++k) {
    CHECK(shown[k] > -kPi);
    CHECK(shown[k] <= kPi);
    if (k > 0 && std::fabs(r.speed[r.at(k, 0)]) < kRestSpeed) {
      CHECK(shown[k] == shown[k - 1]);  // held
      ++at_rest;
    }
  }
  CHECK(at_rest > 10);
  // unwrapped on request: the same held angle, not wrapped
  const std::vector<double> unwrapped = shown_headings(r, 0, true);
  CHECK(wrap_angle(unwrapped.back()) == doctest::Approx(shown.back()));
  // the figure says which it draws
  CHECK(has_text(velocities_figure(world, r, 960, 540), "heading θ(t) in (−π, π]"));
  CHECK(has_text(velocities_figure(world, r, 960, 540, true), "unwrapped"));
}

TEST_CASE("every figure's subtitle lists the controller's parameters, the network and every --set") {
  const World world = lab_world("flocking_circle_complete.yaml",
                                {parse_override("controller.gamma=2"), parse_override("time.duration=2")});
  const std::string p = describe_parameters(world);
  INFO(p);
  CHECK(p.find("flocking: α 1 · β 1 · γ 2") != std::string::npos);
  CHECK(p.find("reference: circle, R 20, ω 1, k 5") != std::string::npos);
  CHECK(p.find("network complete") != std::string::npos);
  CHECK(p.find("--set controller.gamma=2 · --set time.duration=2") != std::string::npos);
  RunResult result;
  const Record r = recorded_run(world, &result);
  for (const Figure& f : all_figures(world, r, result, 1280, 720)) {
    CAPTURE(f.file);
    CHECK(has_text(f, "γ 2"));
    CHECK(has_text(f, "--set controller.gamma=2"));
  }
  const World field = lab_world("unicycle_point_obstacle.yaml");
  CHECK(describe_parameters(field).find("potential_field: goal (") != std::string::npos);
  CHECK(describe_parameters(field).find("k₂ ") != std::string::npos);
  // a line too wide for the figure breaks at a " · ", never inside an item; at most two lines, the
  // run's (one line when a note follows), the figure's own note (the last paragraph) before the parameters between
  const std::vector<std::string> lines = subtitle_lines(font(), 150, "first · second item · third\nnext");
  REQUIRE(lines.size() == 2);
  CHECK(lines[0].rfind("first", 0) == 0);
  CHECK(lines[0].substr(lines[0].size() - 3) == "…");
  CHECK(lines[1] == "next");
  for (const std::string& l : lines) CHECK(l.find("·") != 0);
  CHECK(subtitle_lines(font(), 1280, "the run\nits parameters\nthe figure's note") ==
        std::vector<std::string>{"the run", "the figure's note"});
  CHECK(subtitle_lines(font(), 1280, "the run\nits parameters") == std::vector<std::string>{"the run", "its parameters"});
}

TEST_CASE("a robot group's label names its robots in legends, and unknown keys are still refused") {
  const std::string yaml = R"(name: labelled
time: {dt: 0.01, duration: 0.5}
physics: euler
robots:
  - {model: double_integrator, label: leader, position: [0, 0]}
  - {model: double_integrator, label: followers, position: [[1, 0], [2, 0]]}
  - {model: double_integrator, position: [3, 0]}
network: {type: complete}
controller: {type: flocking, alpha: 1}
)";
  const World world = world_from_yaml(yaml, "t.yaml");
  CHECK(robot_label(world, 0) == "leader");
  CHECK(robot_label(world, 1) == "followers 1");
  CHECK(robot_label(world, 2) == "followers 2");
  CHECK(robot_label(world, 3) == "robot 3");
  const Record r = recorded_run(world);
  for (const Figure& f : {trajectories_figure(world, r, 960, 540), positions_figure(world, r, 960, 540)}) {
    CHECK(has_text(f, "leader"));
    CHECK(has_text(f, "followers 2"));
    CHECK(has_text(f, "robot 3"));
    CHECK_FALSE(has_text(f, "robot 0"));
  }
  try {
    std::string misspelt = yaml;
    misspelt.insert(misspelt.find("network:"), "  - {model: double_integrator, lable: x, position: [5, 0]}\n");
    world_from_yaml(misspelt, "t.yaml");
    FAIL("a misspelt key loaded");
  } catch (const WorldError& e) {
    INFO(std::string(e.what()));
    CHECK(std::string(e.what()).find("did you mean 'label'?") != std::string::npos);
  }
}

TEST_CASE("circle tracking draws the reference circle with a legend entry, legend glyphs match the plot's") {
  const World world = lab_world("flocking_circle_complete.yaml");
  const Record r = recorded_run(world);
  const auto circle = reference_circle(world, r);
  REQUIRE(circle);
  CHECK(circle->radius == 20.0);
  // the centroid's last turn runs round the circle's centre, at the lagged radius 19.6 m
  Vec2 c;
  const std::size_t last = r.samples() - 1;
  for (std::size_t i = 0; i < r.robots(); ++i) c += Vec2{r.x[r.at(last, i)], r.y[r.at(last, i)]};
  c = (1.0 / static_cast<double>(r.robots())) * c;
  CHECK(norm(c - circle->centre) == doctest::Approx(20.0 * 5 / std::sqrt(26.0)).epsilon(0.02));

  const Figure f = trajectories_figure(world, r, 1280, 720);
  CHECK(has_text(f, "reference circle, R = 20 m"));
  // no reference: no circle
  CHECK_FALSE(reference_circle(lab_world("flocking_radius.yaml"), r));

  // the goal's legend glyph is its plotted ring with a cross: a ring and two lines, no star's five
  DrawList legend;
  draw_legend_glyph(legend, {"goal", colors::goal, LegendEntry::target}, {50, 50});
  DrawList plotted;
  draw_goal(plotted, {50, 50});
  CHECK(legend.vertices().size() == plotted.vertices().size());
}

TEST_CASE("without a heading series the record holds each robot's first heading and where it last moved, as a series would") {
  // a series-keeping record of the same run (every step) says what the figures drew before
  const auto same_ends = [](const World& world) {
    CAPTURE(world.name);
    const Record held = recorded_run(world);
    REQUIRE_FALSE(held.heading_series());
    CHECK(held.heading.empty());
    CHECK(held.speed.empty());
    Record series(world.robots.size());
    RunOptions options;
    options.observers.push_back(&series);
    simulate(world, options);
    REQUIRE(series.heading_series());
    REQUIRE(series.samples() == held.samples());  // every step sampled: the same samples
    std::size_t rested = 0;
    for (std::size_t i = 0; i < world.robots.size(); ++i) {
      CAPTURE(i);
      CHECK(held.start_heading(i) == series.start_heading(i));
      CHECK(held.end_heading(i) == series.end_heading(i));
      CHECK(series.end_heading(i) == shown_headings(series, i, true).back());
      rested += std::fabs(series.speed[series.at(series.samples() - 1, i)]) < kRestSpeed;
    }
    return rested;
  };
  // single integrators that come to rest at the consensus point
  CHECK(same_ends(lab_world("consensus_all_to_all_5.yaml", {parse_override("time.duration=8")})) > 0);
  // double integrators on box2d, whose contacts change velocities
  same_ends(lab_world("flocking_radius.yaml", {parse_override("time.duration=3")}));
  // unicycles (their heading is their state) beside single integrators, all at rest at their goals
  const World mixed = world_from_yaml(R"(name: mixed
time: {dt: 0.033, duration: 20}
physics: euler
robots:
  - {model: single_integrator, radius: 0.05, count: 3, position: [[-1.2, 0.6], [-0.5, -0.5], [0.1, 0.6]]}
  - model: unicycle_kinematic
    radius: 0.05
    count: 3
    position: [[0.6, -0.6], [1.2, 0.4], [1.1, -0.3]]
    heading: [3.0, -0.7, 2.2]
controller:
  type: go_to_goal
  goals: [[0.9, -0.5], [1.0, 0.5], [-0.6, -0.6], [-1.1, 0.4], [-0.2, -0.1], [0.3, 0.1]]
  gain: 0.8
  speed_limit: 0.15
)", "mixed.yaml");
  CHECK(same_ends(mixed) > 0);
  // a world of unicycles keeps its headings as a series
  CHECK(Record(lab_world("unicycle_point_obstacle.yaml")).heading_series());
}

TEST_CASE("disagreement.png draws the prediction from the initial disagreement and says when it is not comparable") {
  // before: the dashed prediction started at the fit window (0.04 m), not at d₀; a radius network
  // that gained links was drawn and captioned as if the rate of t = 0's graph applied
  const World path = lab_world("consensus_graph_path.yaml");
  const RunResult p = simulate(path);
  const Figure f = disagreement_figure(path, *p.consensus, 1280, 720);
  CHECK(has_text(f, "predicted d₀·e^(−"));
  CHECK_FALSE(has_text(f, "not comparable"));
  // five robots on a radius network that draw closer: a link gained, the rate no longer the graph's
  const World moving = world_from_yaml(
      "time: {dt: 0.05, duration: 2}\nseed: 2\nphysics: euler\nrobots:\n"
      "  - {model: single_integrator, radius: 0, count: 5, position: {uniform: {min: [0, 0], max: [3, 3]}}}\n"
      "controller: {type: consensus}\nnetwork: {type: radius, rho: 0.9}\n",
      "moving.yaml");
  const RunResult m = simulate(moving);
  REQUIRE(m.consensus->network_changed);
  CHECK_FALSE(m.consensus->rate_comparable());
  CHECK(has_text(disagreement_figure(moving, *m.consensus, 1280, 720), "not comparable: the network changed"));
}

// Before (issue 43): go_to_pose's heading panel and end glyphs held each robot's heading from when it
// stopped moving, so the figures showed headings 0.5–2.3 rad from the ones the robots end with (they
// turn in place to their goal's heading); a held heading elsewhere was not said to be held.
TEST_CASE("a pose law's headings are shown as they are, and a heading held at rest is said to be held") {
  const World pose = lab_world("robotarium/go_to_pose_hybrid.yaml");
  const Record r = recorded_run(pose);
  REQUIRE(r.heading_series());
  CHECK_FALSE(holds_heading_at_rest(pose));
  for (std::size_t i = 0; i < pose.robots.size(); ++i) {
    const double last = r.heading[r.at(r.samples() - 1, i)];
    CHECK(shown_headings(r, i, false, holds_heading_at_rest(pose)).back() == doctest::Approx(wrap_angle(last)));
    CHECK(shown_end_heading(r, i, false) == doctest::Approx(last));
  }
  CHECK(has_text(velocities_figure(pose, r, 960, 540), "heading θ(t) in (−π, π] [rad]"));
  CHECK(has_text(velocities_figure(pose, r, 960, 540), "forward velocity v(t) [m/s]"));
  const World lab = lab_world("unicycle_point_obstacle.yaml");
  CHECK(holds_heading_at_rest(lab));
  CHECK(has_text(velocities_figure(lab, recorded_run(lab), 960, 540), "heading θ(t) in (−π, π], held at rest [rad]"));
  // robots that repel gather round the predicted point without meeting there: the legend says so
  const World apart = lab_world("consensus_all_to_all_5_repulsion.yaml");
  RunResult result;
  const Record rec = recorded_run(apart, &result);
  CHECK(has_text(trajectories_figure(apart, rec, 960, 540, &result), "predicted centre (they gather round it, apart)"));
}

// Before (issue 43): each robot's goal was drawn under its end glyph (an arrival hid it) and had no
// legend entry; the legend sat on a flock's end positions.
TEST_CASE("each robot's goal is drawn over its end and named in the legend") {
  const World w = lab_world("robotarium/go_to_point_si.yaml");
  const Figure f = trajectories_figure(w, recorded_run(w), 960, 540);
  CHECK(has_text(f, "each robot's goal"));
}

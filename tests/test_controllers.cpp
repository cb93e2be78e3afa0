// Controllers of the user's own: registered by name, named in world files, their keys read with
// located errors like every other world key, and driven by Simulation and swarmbox run alike.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "support.hpp"
#include "render/figure_layout.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/study/study.hpp"
#include "swarmbox/all.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

// u_i = k Σ_j (p_j − p_i) over every other robot: the lab's all-to-all consensus, as a student writes it
struct Rendezvous : Controller {
  explicit Rendezvous(const ControllerParams& p) : gain(p.number("gain", 1.0)) {
    if (gain <= 0.0) p.fail("gain", "must be > 0");
    mode = p.choice("mode", {"sum", "mean"}, "sum");
  }
  void compute(const World&, const State& s, Controls& u) override {
    for (std::size_t i = 0; i < s.size(); ++i) {
      Vec2 sum;
      for (std::size_t j = 0; j < s.size(); ++j) sum += s.position(j) - s.position(i);
      u.set(i, gain * sum);
    }
  }
  double gain;
  std::string mode;
};

// keeps state of its own: the number of calls so far, as every robot's x velocity
struct Counter : Controller {
  explicit Counter(const ControllerParams&) {}
  void compute(const World&, const State& s, Controls& u) override {
    ++calls;
    for (std::size_t i = 0; i < s.size(); ++i) u.set(i, {static_cast<double>(calls), 0.0});
  }
  int calls = 0;
};

// reads one key of every kind
struct Everything : Controller {
  explicit Everything(const ControllerParams& p)
      : goal(p.point("goal")),
        gains(p.numbers("gains")),
        steps(p.integer("steps", 4)),
        label(p.text("label", "none")),
        verbose(p.flag("verbose", false)) {}
  void compute(const World&, const State&, Controls&) override {}
  Vec2 goal;
  std::vector<double> gains;
  std::int64_t steps;
  std::string label;
  bool verbose;
};

// reports the spread of its robots, declared up front
struct SpreadReporter : Rendezvous {
  using Rendezvous::Rendezvous;
  std::vector<std::string> metric_names() const override { return {"spread"}; }
  MetricValues metrics(const World&, const State& s) override {
    double lo = s.x[0], hi = s.x[0];
    for (std::size_t i = 0; i < s.size(); ++i) lo = std::min(lo, s.x[i]), hi = std::max(hi, s.x[i]);
    return {{"spread", hi - lo}};
  }
};

struct Registered {
  Registered() {
    register_controller<SpreadReporter>("test_spread_reporter");
    register_controller<Rendezvous>("test_rendezvous");
    register_controller<Counter>("test_counter");
    register_controller<Everything>("test_everything");
  }
};
const Registered registered;

const std::string kEverything = R"(name: every kind of key
time: {dt: 0.1, duration: 1}
robots:
  - {model: unicycle, position: [0, 0]}
controller:
  type: test_everything
  goal: [3, 4]
  gains: [1, 2.5]
)";

WorldError load_error(const std::string& yaml) {
  try {
    world_from_yaml(yaml, "user.yaml");
  } catch (const WorldError& e) {
    return e;
  }
  FAIL("the world loaded");
  return WorldError("", "", "");
}

}  // namespace

TEST_CASE("a registered controller drives a world file like the built-in law it rewrites") {
  const World builtin = lab_world("consensus_all_to_all_5.yaml", {{"controller.gain", "2"}});
  const World mine =
      lab_world("consensus_all_to_all_5.yaml", {{"controller.type", "test_rendezvous"}, {"controller.gain", "2"}});
  REQUIRE(std::holds_alternative<CustomControllerSpec>(mine.controller));
  CHECK(controller_type(mine.controller) == "test_rendezvous");
  const RunResult a = simulate(builtin), b = simulate(mine);
  for (std::size_t i = 0; i < a.final.size(); ++i) {
    CHECK(b.final.x[i] == doctest::Approx(a.final.x[i]).epsilon(1e-12));
    CHECK(b.final.y[i] == doctest::Approx(a.final.y[i]).epsilon(1e-12));
  }
  CHECK(std::abs(b.final.x[0] - b.final.x[4]) < 1e-9);  // they met
  const Json summary = summary_json(mine, b);
  CHECK(summary["controller"] == "test_rendezvous");
}

TEST_CASE("a law's declared metrics are a study's columns, and its equation is no figure caption") {
  // before: a law's metrics() were in metrics.csv but never sweep columns (nothing named them
  // before the first run); a figure's subtitle printed the law's raw TeX equation
  const std::string yaml = read_text(world_path("consensus_all_to_all_5.yaml"));
  const std::vector<Override> sets{{"controller.type", "test_spread_reporter"}};
  const Study study(world_path("consensus_all_to_all_5.yaml"), sets, {{{"controller.gain", {"0.5", "2"}, {}}}, {}});
  const std::vector<std::string> columns{"spread_final", "spread_mean", "spread_min", "spread_max"};
  for (const std::string& c : columns) {
    const auto& m = study.metrics();
    CHECK(std::find_if(m.begin(), m.end(), [&](const Metric& x) { return x.name == c; }) != m.end());
  }
  RunResult result;
  RunStudyOptions options;
  options.result = &result;
  const StudyRow row = run_study_run(study, 1, options);
  REQUIRE(row.error.empty());
  const auto at = static_cast<std::size_t>(
      std::find_if(study.metrics().begin(), study.metrics().end(), [](const Metric& x) { return x.name == "spread_final"; }) -
      study.metrics().begin());
  const auto spread = std::find_if(result.metrics.begin(), result.metrics.end(),
                                   [](const MetricSeries& s) { return s.name == "spread"; });
  REQUIRE(spread != result.metrics.end());
  CHECK(std::stod(row.metrics[at]) == spread->final);
  CHECK(spread->final < 1e-6);  // they met

  std::string with_equation = yaml;
  with_equation.replace(with_equation.find("{type: consensus, gain: 1}"), 26,
                        "{type: test_spread_reporter, gain: 1, equation: 'u_i = \\sum_j (p_j - p_i)'}");
  const World w = world_from_yaml(with_equation, "w.yaml");
  const std::string caption = describe_parameters(w);
  INFO(caption);
  CHECK(has(caption, "test_spread_reporter"));
  CHECK_FALSE(has(caption, "\\sum"));
  CHECK_FALSE(has(caption, "equation"));
}

TEST_CASE("every getter reads its kind of key, with defaults for the optional ones") {
  const World w = world_from_yaml(kEverything, "user.yaml");
  const auto& spec = std::get<CustomControllerSpec>(w.controller);
  const std::unique_ptr<Controller> c = spec.factory(spec.params);
  const auto& e = dynamic_cast<const Everything&>(*c);
  CHECK(e.goal.x == 3.0);
  CHECK(e.goal.y == 4.0);
  CHECK(e.gains == std::vector<double>{1.0, 2.5});
  CHECK(e.steps == 4);
  CHECK(e.label == "none");
  CHECK_FALSE(e.verbose);
  CHECK(spec.params.type() == "test_everything");
}

TEST_CASE("a bad controller key names the file line column and key") {
  std::string yaml = kEverything;
  yaml.replace(yaml.find("[3, 4]"), 6, "[3, x]");
  const WorldError e = load_error(yaml);
  CHECK(e.file() == "user.yaml");
  CHECK(e.line() == 7);
  CHECK(e.column() == 13);
  CHECK(e.key_path() == "controller.goal[1]");
  CHECK(std::string(e.what()) == "user.yaml:7:13: controller.goal[1]: must be a number, got x");

  const WorldError missing = load_error(
      "name: m\ntime: {dt: 0.1, duration: 1}\nrobots:\n"
      "  - {model: unicycle, position: [0, 0]}\ncontroller: {type: test_everything}\n");
  CHECK(missing.line() == 5);
  CHECK(missing.key_path() == "controller.goal");
  CHECK(missing.problem().find("missing required key 'goal'") != std::string::npos);
}

TEST_CASE("keys the controller never asked for are refused with the nearest suggestion") {
  const WorldError e = load_error(kEverything + "  lable: fast\n");
  CHECK(e.line() == 9);
  CHECK(e.key_path() == "controller.lable");
  CHECK(e.problem().find("did you mean 'label'?") != std::string::npos);
}

TEST_CASE("a controller's own checks are located at the key they concern") {
  const WorldError e = load_error(
      "name: r\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: single_integrator, position: [0, 0]}\n"
      "controller: {type: test_rendezvous, gain: -1}\n");
  CHECK(std::string(e.what()) == "user.yaml:5:43: controller.gain: must be > 0");
  const WorldError choice = load_error(
      "name: r\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: single_integrator, position: [0, 0]}\n"
      "controller: {type: test_rendezvous, mode: maen}\n");
  CHECK(choice.problem().find("did you mean 'mean'?") != std::string::npos);
}

TEST_CASE("an unknown controller type is refused, suggesting the registered names too") {
  const WorldError e = load_error(
      "name: r\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: single_integrator, position: [0, 0]}\n"
      "controller: {type: test_rendevous}\n");
  CHECK(e.key_path() == "controller.type");
  CHECK(e.problem().find("did you mean 'test_rendezvous'?") != std::string::npos);
  CHECK(e.problem().find("potential_field") != std::string::npos);
}

TEST_CASE("built-in names and non-identifiers cannot be registered") {
  CHECK_THROWS_AS(register_controller<Counter>("flocking"), std::invalid_argument);
  CHECK_THROWS_AS(register_controller<Counter>("my law"), std::invalid_argument);
  CHECK_THROWS_AS(register_controller("empty", ControllerFactory{}), std::invalid_argument);
  // before: a name of 100,000 characters was taken, and headed summaries and legends
  CHECK_THROWS_WITH_AS(register_controller<Counter>(std::string(100'000, 'a')),
                       doctest::Contains("is 100000 characters long: at most 64"), std::invalid_argument);
  CHECK_THROWS_AS(register_metric(std::string(65, 'm'), [](const World&, const State&) { return 0.0; }),
                  std::invalid_argument);
  register_controller<Counter>(std::string(64, 'a'));
  CHECK(unregister_controller(std::string(64, 'a')));
  register_controller<Counter>("test_temporary");
  const std::vector<std::string> names = registered_controllers();
  CHECK(std::find(names.begin(), names.end(), "test_temporary") != names.end());
  CHECK(unregister_controller("test_temporary"));
  CHECK_FALSE(unregister_controller("test_temporary"));
  CHECK_FALSE(find_controller("test_temporary"));
}

TEST_CASE("a controller that keeps state gets a fresh instance for every Simulation") {
  const World w = world_from_yaml(
      "name: c\ntime: {dt: 0.5, duration: 1}\nphysics: euler\nrobots:\n  - {model: single_integrator, position: "
      "[0, 0]}\ncontroller: {type: test_counter}\n");
  for (int run = 0; run < 2; ++run) {
    Simulation sim(w);
    sim.run();
    // u(0) = 1 and u(1) = 2 move it; u(2) = 3 is evaluated at the final state: x = 0.5 (1 + 2)
    CHECK(sim.state().x[0] == doctest::Approx(1.5));
    CHECK(sim.result().final_controls.ux[0] == 3.0);
  }
}

TEST_CASE("swarmbox run drives a registered controller, and --fail-on-collision judges it") {
  ScratchFolder dir("user-cli");
  // rendezvous with bodies of radius 0.05 m: they pile up at the meeting point and touch
  const std::string world = world_path("consensus_all_to_all_5.yaml");
  const Outcome ok = swarmbox_cli({"run", world, "--out", dir / "ok", "-q", "--no-plots", "--set",
                                   "controller.type=test_rendezvous", "--fail-on-collision"});
  CHECK(ok.status == cli::kOk);  // point robots (radius 0) meet without colliding
  const Outcome hit =
      swarmbox_cli({"run", world, "--out", dir / "hit", "-q", "--no-plots", "--set", "controller.type=test_rendezvous",
                    "--set", "robots[0].radius=0.05", "--set", "physics=box2d", "--fail-on-collision"});
  CHECK(hit.status == cli::kCollided);
  CHECK(fs::exists(dir.path() / "hit" / "summary.json"));
}

TEST_CASE("a plugin that cannot be loaded is bad input, named with the loader's reason") {
  const Outcome o = swarmbox_cli({"check", world_path("consensus_all_to_all_5.yaml"), "--plugin", "/no/such/lib.so"});
  CHECK(o.status == cli::kBadInput);
  CHECK(o.err.find("--plugin /no/such/lib.so: cannot load it") != std::string::npos);
  // an unregistered type says how to register one
  const Outcome unknown =
      swarmbox_cli({"check", world_path("consensus_all_to_all_5.yaml"), "--set", "controller.type=mine"});
  CHECK(unknown.status == cli::kBadInput);
  CHECK(unknown.err.find("--plugin") != std::string::npos);
}

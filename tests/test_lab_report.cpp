// The report's pieces that need no browser: equations as MathML, numbers at 4 significant figures,
// laws described with their world's parameters, a user law's `equation:` checked at load.
#include <doctest/doctest.h>

#include <map>

#include "support.hpp"
#include "swarmbox/all.hpp"
#include "swarmbox/report/law_description.hpp"
#include "swarmbox/report/tex_mathml.hpp"

using namespace swarmbox;
using swarmbox::testing::world_path;

namespace {

struct StandStill : Controller {
  explicit StandStill(const ControllerParams&) {}
  void compute(const World&, const State& s, Controls& u) override {
    for (std::size_t i = 0; i < s.size(); ++i) u.set(i, {0.0, 0.0});
  }
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("equations in the LaTeX subset become MathML Chromium renders without a script") {
  const std::string m = tex_to_mathml("\\dot{p}_i = k \\sum_{j \\in \\mathcal{N}_i} a_{ij} (p_j - p_i)");
  CHECK(m.rfind("<math display=\"block\">", 0) == 0);
  CHECK(has(m, "<msub><mover accent=\"true\"><mrow><mi>p</mi></mrow><mo>˙</mo></mover><mi>i</mi></msub>"));
  CHECK(has(m, "<munder><mo largeop=\"true\" movablelimits=\"false\">∑</mo>"));  // limits under a displayed sum
  CHECK(has(m, "<mo>−</mo>"));
  CHECK(has(tex_to_mathml("\\frac{\\alpha}{2} \\|p - g\\|^2"), "<mfrac><mrow><mi>α</mi></mrow><mrow><mn>2</mn></mrow></mfrac>"));
  CHECK(has(tex_to_mathml("x_i^2", false), "<msubsup><mi>x</mi><mi>i</mi><mn>2</mn></msubsup>"));
  CHECK(has(tex_to_mathml("\\left( \\frac{1}{d} \\right)"), "<mo stretchy=\"true\">(</mo>"));
  CHECK(has(tex_to_mathml("v_{\\mathrm{ref}}"), "<mi mathvariant=\"normal\">ref</mi>"));
  // MathML given as it is passes; with a script it does not
  CHECK(tex_to_mathml("<math><mi>x</mi></math>") == "<math><mi>x</mi></math>");
  CHECK_THROWS_AS(tex_to_mathml("<math><mi onclick=\"x()\">x</mi></math>"), EquationError);
  CHECK_THROWS_AS(tex_to_mathml("<math><script>x</script></math>"), EquationError);
  // an <mtext> holds HTML in a browser: only MathML elements and presentation attributes pass
  CHECK_THROWS_AS(tex_to_mathml("<math><mtext><img src=x/onerror=alert(1)></mtext></math>"), EquationError);
  CHECK_THROWS_AS(tex_to_mathml("<math><mtext><a href=\"javascript&colon;x\">x</a></mtext></math>"), EquationError);
  CHECK_THROWS_AS(tex_to_mathml("<math><!-- x --><mi>x</mi></math>"), EquationError);
  CHECK(has(tex_to_mathml("<math display=\"block\"><mi mathvariant=\"normal\">x</mi></math>"), "mathvariant"));
}

TEST_CASE("an equation outside the subset is refused at the character it goes wrong") {
  try {
    tex_to_mathml("u = \\foo{x}");
    FAIL("accepted");
  } catch (const EquationError& e) {
    CHECK(e.offset() == 4);
    CHECK(has(e.what(), "\\foo"));
  }
  CHECK_THROWS_AS(tex_to_mathml("\\frac{1}{2"), EquationError);
  CHECK_THROWS_AS(tex_to_mathml("x_1_2"), EquationError);
  CHECK_THROWS_AS(tex_to_mathml("   "), EquationError);
  CHECK_THROWS_AS(tex_to_mathml("\\left( x"), EquationError);
  CHECK_THROWS_AS(tex_to_mathml(std::string(1000, '{') + std::string(1000, '}')), EquationError);  // not a stack overflow
}

TEST_CASE("a minus is a sign only where no operand precedes it") {
  CHECK(has(tex_to_mathml("-x"), "<mo form=\"prefix\">−</mo>"));
  CHECK(has(tex_to_mathml("a = -x"), "<mo form=\"prefix\">−</mo>"));
  for (const char* binary : {"\\dot{x} - y", "|x| - 1", "x' - y", "(a) - b", "\\|e\\| - r", "x_i - y"})
    CHECK_FALSE(has(tex_to_mathml(binary), "prefix"));
}

TEST_CASE("numbers print at four significant figures, powers of ten as superscripts") {
  CHECK(significant(0.585786437626905) == "0.5858");
  CHECK(significant(1.55431e-15) == "1.554×10⁻¹⁵");
  CHECK(significant(4.0) == "4");
  CHECK(significant(-2.5) == "−2.5");
  CHECK(significant(1e-3) == "0.001");
  CHECK(significant(1e20) == "10²⁰");
  CHECK(tidy_numbers("reached within 8.88178e-16 m; rate 4.08220/s at t = 1.98 s, robot 12, step 600") ==
        "reached within 8.882×10⁻¹⁶ m; rate 4.082/s at t = 1.98 s, robot 12, step 600");
  CHECK(tidy_numbers("swarmbox 0.2.0, r2.5x") == "swarmbox 0.2.0, r2.5x");  // versions and names stay
  CHECK_NOTHROW(tidy_numbers("subnormal 4.94066e-324 and past the range 1e400"));
  CHECK(tidy_numbers("1.903 -> 4.452e-05 m/s") == "1.903 → 4.452×10⁻⁵ m/s");
}

TEST_CASE("a law is described with its world's own parameters, symbols and units") {
  const World w = load_world(world_path("unicycle_point_obstacle.yaml"));
  const LawDescription law = describe_law(w);
  CHECK(has(law.title, "potential field"));
  REQUIRE(law.equations.size() >= 3);
  for (const std::string& eq : law.equations) CHECK_NOTHROW(tex_to_mathml(eq));
  bool k1 = false, dt = false;
  for (const ParameterRow& p : law.parameters) {
    CHECK_NOTHROW(tex_to_mathml(p.symbol.empty() ? "x" : p.symbol));
    k1 = k1 || (p.symbol == "K_1" && p.unit == "1/s");
    dt = dt || (p.symbol == "\\Delta t" && p.value == significant(w.time.dt) && p.unit == "s");
  }
  CHECK(k1);
  CHECK(dt);
  for (const char* world : {"consensus_graph_path.yaml", "flocking_circle_radius.yaml", "flocking_olfati_saber_goal.yaml",
                            "consensus_all_to_all_5_repulsion.yaml"}) {
    const LawDescription d = describe_law(load_world(world_path(world)));
    CHECK_FALSE(d.equations.empty());
    for (const std::string& eq : d.equations) CHECK_NOTHROW(tex_to_mathml(eq));
  }
}

// Before (issue 43): robotarium/consensus's table and subtitle gave the law's 0.001 m while the run
// was judged within analysis:'s 0.01 m; the formation's d_ij and go_to_pose's own gains were in no table.
TEST_CASE("the parameter table gives the tolerance the run was judged by and every law's own parameters") {
  const auto rows_of = [](const std::string& file) {
    std::map<std::string, ParameterRow> rows;
    for (const ParameterRow& p : describe_law(load_world(world_path(file))).parameters) rows[p.meaning] = p;
    return rows;
  };
  auto rows = rows_of("robotarium/consensus.yaml");
  CHECK(rows["consensus when every robot is within this of the centroid"].value == "0.01");
  rows = rows_of("robotarium/formation_control.yaml");
  CHECK(rows["target distances of the listed pairs"].value == "0.5 to 1");
  CHECK(rows["target distances of the listed pairs"].symbol == "d_{ij}");
  rows = rows_of("robotarium/leader_follower.yaml");
  CHECK(rows["target distance of every listed pair"].value == "0.2");
  rows = rows_of("robotarium/go_to_pose_hybrid.yaml");
  CHECK(rows.count("linear velocity gain"));
  CHECK(rows.count("arrived within"));
  CHECK(rows.count("and heading within"));
}

// Before (issue 43): Olfati-Saber's free flock showed "+ u_i^β + u_i^γ" and their gains, terms that
// never acted; the Reynolds obstacle term was written with the separation's potential.
TEST_CASE("a law's equation and table show only the terms that act, each with its own potential") {
  const LawDescription free = describe_law(load_world(world_path("flocking_olfati_saber_free.yaml")));
  CHECK_FALSE(has(free.equations.at(0), "u_i^\\beta"));
  CHECK_FALSE(has(free.equations.at(0), "u_i^\\gamma"));
  for (const ParameterRow& p : free.parameters) CHECK_FALSE(has(p.meaning, "β-term"));
  const LawDescription goal = describe_law(load_world(world_path("flocking_olfati_saber_goal.yaml")));
  CHECK(has(goal.equations.at(0), "u_i^\\gamma"));
  const LawDescription avoid = describe_law(load_world(world_path("flocking_obstacles_reynolds.yaml")));
  bool own = false;
  for (const std::string& eq : avoid.equations) own = own || has(eq, "s_o = -\\nabla U_{o}");
  CHECK(own);
  for (const std::string& eq : avoid.equations) CHECK_NOTHROW(tex_to_mathml(eq));
}

TEST_CASE("a user law's equation: is the report's, checked when the world loads") {
  register_controller<StandStill>("report_stand_still");
  const std::string head = "name: u\ntime: {dt: 0.1, duration: 1}\nphysics: euler\nrobots:\n  - {model: single_integrator, position: [0, 0]}\n";
  const World w = world_from_yaml(head + "controller: {type: report_stand_still, equation: 'u_i = 0'}\n", "u.yaml");
  const LawDescription d = describe_law(w);
  REQUIRE(d.equations.size() == 1);
  CHECK(d.equations[0] == "u_i = 0");
  try {
    world_from_yaml(head + "controller: {type: report_stand_still, equation: '\\frac{1}{2'}\n", "u.yaml");
    FAIL("accepted");
  } catch (const WorldError& e) {
    CHECK(has(e.what(), "u.yaml:6"));
    CHECK(has(e.what(), "controller.equation"));
  }
  unregister_controller("report_stand_still");
}

// a user's law with keys of its own
struct TwoGains : Controller {
  explicit TwoGains(const ControllerParams& p) {
    (void)p.number("delta");
    (void)p.number("epsilon");
    (void)p.number("k_v", 1.0);
    (void)p.numbers("weights");
  }
  void compute(const World&, const State&, Controls& u) override { u = Controls(u.size()); }
};

// Before (issue 43): the table of a user law listed N, Δt, T and physics, not its own delta and epsilon.
TEST_CASE("a user law's parameter table lists its own keys, under the symbols and units the world names") {
  register_controller<TwoGains>("report_two_gains");
  const std::string head = "name: u\ntime: {dt: 0.1, duration: 1}\nphysics: euler\nrobots:\n  - {model: single_integrator, position: [0, 0]}\n";
  const World w = world_from_yaml(head + "controller: {type: report_two_gains, delta: 0.25, epsilon: 2e-3, k_v: 3, "
                                         "weights: [1, 2, 3], symbols: {delta: '\\Delta'}, units: {delta: m, k_v: 1/s}}\n",
                                  "u.yaml");
  const LawDescription d = describe_law(w);
  std::map<std::string, ParameterRow> rows;
  for (const ParameterRow& p : d.parameters) rows[p.meaning] = p;
  REQUIRE(rows.count("delta"));
  CHECK(rows["delta"].symbol == "\\Delta");  // the world's own symbol
  CHECK(rows["delta"].value == "0.25");
  CHECK(rows["delta"].unit == "m");
  REQUIRE(rows.count("epsilon"));
  CHECK(rows["epsilon"].symbol == "\\epsilon");  // a Greek name is its letter
  CHECK(rows["epsilon"].value == "0.002");
  CHECK(rows["k_v"].symbol == "k_v");
  CHECK(rows["k_v"].unit == "1/s");
  CHECK(rows["weights"].value == "[1, 2, 3]");
  CHECK_FALSE(rows.count("symbols"));
  CHECK_FALSE(rows.count("units"));
  for (const ParameterRow& p : d.parameters) CHECK_NOTHROW(tex_to_mathml(p.symbol.empty() ? "x" : p.symbol));
  // a unit for a key the law has not, or a symbol outside the subset, is refused at its line
  for (const std::string& bad : {std::string("units: {gamma: m}"), std::string("symbols: {delta: '\\frac{'}")}) {
    CAPTURE(bad);
    try {
      world_from_yaml(head + "controller: {type: report_two_gains, delta: 1, epsilon: 1, weights: [1], " + bad + "}\n", "u.yaml");
      FAIL("accepted");
    } catch (const WorldError& e) {
      CHECK(has(e.what(), "u.yaml:6"));
    }
  }
  unregister_controller("report_two_gains");
}

TEST_CASE("a world's report: block is read and located") {
  const std::string head = "name: u\ntime: {dt: 0.1, duration: 1}\nphysics: euler\nrobots:\n  - {model: single_integrator, position: [0, 0]}\n";
  const World w = world_from_yaml(head + "report: {title: T, authors: [A B, C D], course: K, notes: n.md}\n", "u.yaml");
  REQUIRE(w.report);
  CHECK(w.report->authors == std::vector<std::string>{"A B", "C D"});
  CHECK(w.report->notes == "n.md");
  CHECK_THROWS_WITH_AS(world_from_yaml(head + "report: {titel: T}\n", "u.yaml"), doctest::Contains("title"), WorldError);
  CHECK_THROWS_AS(world_from_yaml(head + "report: {lab: 'a b'}\n", "u.yaml"), WorldError);
}

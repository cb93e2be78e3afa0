#pragma once
// World: the constant description of a scenario, parsed once from YAML (see docs/worlds.md).
// Everything that changes during a run lives in State (state.hpp).
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "swarmbox/controller_params.hpp"
#include "swarmbox/expectation.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {

/// Robot motion models; each is discretized with explicit Euler, x(k+1) = x(k) + dt·f(x(k), u(k)).
enum class Model {
  single_integrator,    ///< state p; ṗ = u
  unicycle,             ///< state (x, y, v, θ); ẋ = v cos θ, ẏ = v sin θ, v̇ = u₁, θ̇ = u₂
  double_integrator,    ///< state (p, v); ṗ = v, v̇ = u
  unicycle_kinematic,   ///< state (x, y, θ); ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω; inputs (v, ω)
  differential_drive,   ///< a kinematic unicycle driven by its wheels' speeds (DriveSpec)
};

/// A model whose inputs are velocities along and about its heading (directly or through wheels).
inline bool is_kinematic_unicycle(Model m) {
  return m == Model::unicycle_kinematic || m == Model::differential_drive;
}

/// A model whose heading is its own state (drawn as a triangle; speed and heading plotted).
inline bool has_heading(Model m) {
  return m == Model::unicycle || is_kinematic_unicycle(m);
}

/// What a kinematic unicycle or a differential drive can do, for one `robots:` entry (docs/worlds.md).
/// Every input is first read as (v, ω): a differential drive's wheel speeds (ω_L, ω_R) [rad/s] give
/// v = r (ω_L + ω_R)/2 and ω = r (ω_R − ω_L)/L. Then v and ω are clipped to their limits, and a
/// differential drive's wheel speeds to theirs.
struct DriveSpec {
  double wheel_radius = 0.0;  ///< r [m], > 0 (differential drive)
  double axle_length = 0.0;   ///< L, the distance between the wheels [m], > 0 (differential drive)
  bool wheel_inputs = true;   ///< differential drive: inputs are (ω_L, ω_R); false: (v, ω)
  double speed_limit = std::numeric_limits<double>::infinity();       ///< |v| ≤ [m/s]
  double turn_rate_limit = std::numeric_limits<double>::infinity();   ///< |ω| ≤ [rad/s]
  double wheel_speed_limit = std::numeric_limits<double>::infinity(); ///< |ω_L|, |ω_R| ≤ [rad/s]
  /// scale: both wheels by one factor, keeping the path's curvature; clip: each on its own (Robotarium)
  enum class WheelSaturation { scale, clip } wheel_saturation = WheelSaturation::scale;
  /// The collision circle's centre is this far ahead of the axle [m], ≥ 0: the body Box2D moves
  /// and collision validation measures sits at p + offset (cos θ, sin θ).
  double footprint_offset = 0.0;
  std::string preset;  ///< "gritsbot" when the numbers came from the preset
};


/// How the state is advanced.
enum class Physics {
  box2d,  ///< robots are Box2D circle bodies; contacts are resolved by Box2D (float precision)
  euler,  ///< the lab's explicit Euler discretization in double precision, no bodies
};

/// A static circular obstacle; radius 0 is a point obstacle.
struct Obstacle {
  Vec2 center;          ///< [m]
  double radius = 0.0;  ///< [m], ≥ 0
};

/// A wall: a segment from `from` to `to`. The arena's sides are one-sided (inside on their left,
/// as they run counter-clockwise); a `walls:` segment is two-sided.
struct WallSegment {
  Vec2 from, to;  ///< [m]
  bool one_sided = false;
  /// The point of the segment closest to p.
  Vec2 closest_point(Vec2 p) const;
  /// How far p is from the wall [m]: for an arena side the signed distance from its line, positive
  /// inside; for a segment the distance to its closest point.
  double clearance_from(Vec2 p) const;
};

/// Initial state of one robot. Fields a model does not use are zero.
struct RobotInit {
  Vec2 position;         ///< [m]
  double speed = 0.0;    ///< unicycle v(0) [m/s]
  double heading = 0.0;  ///< unicycle θ(0) [rad]
  Vec2 velocity;         ///< double integrator v(0) [m/s]
};

/// One robot, after the world's groups have been expanded.
struct Robot {
  Model model = Model::single_integrator;
  double radius = 0.0;  ///< body radius for collisions [m], ≥ 0
  int group = 0;        ///< index of the `robots:` entry it came from
  RobotInit init;
};

struct TimeSpec {
  double dt = 0.01;        ///< step [s], > 0
  double duration = 10.0;  ///< [s], > 0
  std::int64_t steps = 0;  ///< round(duration / dt), ≥ 1
};

enum class AttractiveKind {
  quadratic,  ///< U = α/2 ‖p − g‖²
  conic,      ///< U = α ‖p − g‖
};

enum class RepulsiveKind {
  power,   ///< U = β / (n ‖d‖ⁿ)
  khatib,  ///< U = β/2 (1/‖d‖ − 1/ρ₀)² for ‖d‖ < ρ₀, else 0
};

struct RepulsiveSpec {
  RepulsiveKind kind = RepulsiveKind::power;
  double n = 1.0;                                              ///< power exponent, > 0
  double influence = std::numeric_limits<double>::infinity();  ///< khatib ρ₀ [m], > 0
};

/// Artificial potential field navigation to a goal around the world's obstacles.
struct PotentialFieldSpec {
  Vec2 goal;           ///< [m]
  double alpha = 1.0;  ///< attractive gain, ≥ 0
  double beta = 1.0;   ///< repulsive gain, ≥ 0
  AttractiveKind attractive = AttractiveKind::quadratic;
  RepulsiveSpec repulsive;
  double k1 = 1.0;                                        ///< unicycle speed gain [1/s]
  double k2 = 10.0;                                       ///< unicycle heading gain [1/s]
  double vmax = std::numeric_limits<double>::infinity();  ///< speed saturation [m/s], > 0
  double goal_tolerance = 0.2;                            ///< the goal counts as reached within this distance [m]
  /// the world's `walls:` segments: each repels like a point obstacle at its point closest to p
  std::vector<WallSegment> walls;
};

/// Repulsion between robots that sense each other: each robot adds −∇ of the repulsive potential of
/// the vector from the other robot to itself (centre to centre).
struct RobotRepulsionSpec {
  double beta = 0.0;  ///< gain, ≥ 0; 0: none
  RepulsiveSpec potential;
};

/// Consensus of single integrators: u_i = k Σ_j a_ij (p_j − p_i), the network's a_ij.
struct ConsensusSpec {
  enum class Form {
    sum,        ///< the sum over neighbours, robot by robot
    laplacian,  ///< U = −k L P in matrix form (Eigen)
  };
  Form form = Form::sum;
  double gain = 1.0;  ///< k
  RobotRepulsionSpec repulsion;
  /// "Consensus reached" when every robot is within this distance of the centroid [m].
  double tolerance = 1e-3;
};

/// A moving reference for flocks: the velocity of a point going round a circle,
/// v_ref(k) = [−Rω sin(ω k dt), Rω cos(ω k dt)].
struct CircleReference {
  double radius = 0.0;  ///< R [m]
  double omega = 0.0;   ///< ω [rad/s]
  double gain = 0.0;    ///< k [1/s]
};

/// Repulsion from the world's obstacles: −β ∇U_rep(d), d = (p − c)(1 − R/‖p − c‖) from the
/// perimeter, as in navigation.
struct ObstacleAvoidanceSpec {
  double beta = 1.0;  ///< gain, > 0
  RepulsiveSpec potential;
};

/// A navigational feedback to a fixed point: −c₁ (p_i − g) − c₂ v_i.
struct GoalFeedback {
  Vec2 position;           ///< g [m]
  double gain = 0.0;       ///< c₁ [1/s²], > 0
  double damping = -1.0;   ///< c₂ [1/s], ≥ 0; negative: 2√c₁ (critically damped)
  double tolerance = 2.0;  ///< the flock "arrived" once its centroid is this close to g [m]
};

/// Olfati-Saber's flocking (IEEE TAC 51(3), 2006), in the paper's notation: α-agents (the robots)
/// form an α-lattice at distance d within range r, β-agents on the obstacles keep them off, and a
/// γ-term steers the group (docs/worlds.md has the equations). Defaults: the paper's simulations.
struct OlfatiSaberSpec {
  double d = 7.0;                                         ///< lattice distance [m]
  double r = 8.4;                                         ///< interaction range [m], 1.2 d
  double epsilon = 0.1;                                   ///< σ-norm parameter ε
  double a = 5.0, b = 5.0;                                ///< φ's shape, 0 < a ≤ b
  double h_alpha = 0.2;                                   ///< bump ρ_h of the α-net
  double h_beta = 0.9;                                    ///< bump ρ_h of the β-net
  double d_obstacle = 4.2;                                ///< d′, distance kept from obstacles [m], 0.6 d
  double r_obstacle = 5.04;                               ///< r′, range of the β-agents [m], 1.2 d′
  double c1_alpha = 3.0, c2_alpha = 3.4641016151377544;   ///< 2√c₁
  double c1_beta = 20.0, c2_beta = 8.94427190999916;      ///< 2√c₁
  double c1_gamma = 0.05, c2_gamma = 0.4472135954999579;  ///< 2√c₁
};

/// Reynolds flocking of double integrators over the world's network:
/// u_i = α Σ_j a_ij (v_j − v_i) + β Σ_j a_ij (p_j − p_i) + γ Σ_j a_ij s(p_i − p_j) + k (v_ref − v_i),
/// with s = −∇U_rep, the repulsive family of navigation. A gain of 0 switches its term off.
/// Optionally each robot also avoids the obstacles and is drawn to a goal.
struct FlockingSpec {
  enum class Law {
    reynolds,      ///< the three rules with the gains below
    olfati_saber,  ///< Olfati-Saber's α-, β- and γ-terms (`olfati`); the Reynolds gains are unused
  };
  Law law = Law::reynolds;
  OlfatiSaberSpec olfati;
  double alpha = 1.0;        ///< R1 alignment gain [1/s]
  double beta = 0.0;         ///< R2 cohesion gain [1/s²]
  double gamma = 0.0;        ///< R3 separation gain
  RepulsiveSpec separation;  ///< s's potential (power n, or khatib with an influence distance)
  std::optional<CircleReference> reference;
  std::optional<ObstacleAvoidanceSpec> avoid;  ///< −β ∇U_rep(d_obs) over the obstacles
  std::optional<GoalFeedback> goal;            ///< −c₁ (p_i − g) − c₂ v_i
  /// the world's `walls:` segments: `avoid` repels from, and Olfati-Saber's β-agents sit on, each
  /// one's point closest to the robot
  std::vector<WallSegment> walls;
  /// "aligned" when every velocity is within this of the mean velocity [m/s]
  double tolerance = 1e-3;
};

/// Each robot to its own goal (`type: go_to_goal`, Robotarium's position controllers):
/// single integrators u = k (g_i − p_i), its norm clipped to `speed_limit`; kinematic unicycles
/// (without a mapping) v = k d cos(α − θ), ω = k_θ d sin(α − θ), with d = ‖g_i − p_i‖ and α the
/// bearing of g_i.
struct GoToGoalSpec {
  std::vector<Vec2> goals;  ///< one per robot [m]
  /// instead of goals: every robot goes round these in turn, to the next once within `tolerance`
  std::vector<Vec2> waypoints;
  double gain = 1.0;        ///< k [1/s], > 0
  double turn_gain = 3.0;   ///< k_θ [1/(m·s)], > 0 (kinematic unicycles)
  double speed_limit = std::numeric_limits<double>::infinity();  ///< [m/s], > 0
  double tolerance = 0.05;  ///< a robot "arrived" within this distance of its goal [m]
};

/// Each kinematic unicycle to its own pose [x, y, θ] (`type: go_to_pose`): Robotarium's
/// control-Lyapunov pose law or its hybrid approach-then-rotate law (docs/worlds.md has both).
struct GoToPoseSpec {
  enum class Law { clf, hybrid };
  Law law = Law::clf;
  std::vector<Vec2> positions;  ///< one per robot [m]
  std::vector<double> headings; ///< one per robot [rad]
  // clf: v = γ e cos α, ω = k α + γ (cos α sin α / α)(α + h ϑ)
  double approach_angle_gain = 1.0;  ///< γ
  double desired_angle_gain = 2.7;   ///< k
  double rotation_error_gain = 1.0;  ///< h
  /// clf: (v, ω) scaled down together so that a differential drive's wheels stay within this [rad/s]
  double wheel_speed_limit = std::numeric_limits<double>::infinity();
  // hybrid
  double linear_velocity_gain = 0.8;        ///< [1/s]
  double angular_velocity_limit = 3.141592653589793;  ///< [rad/s]
  double velocity_magnitude_limit = 0.15;  ///< [m/s]
  double position_error = 0.03;            ///< [m]
  double position_epsilon = 0.01;          ///< [m]
  double rotation_error = 0.05;            ///< [rad]
  // arrival
  double tolerance = 0.05;          ///< a robot "arrived" within this distance [m] ...
  double heading_tolerance = 0.2;   ///< ... and this heading error [rad]
};

/// Distance-based formation control of single integrators over the world's network (`type:
/// formation`, Robotarium's formation_control example): u_i = k Σ_j a_ij (‖p_j − p_i‖² − d_ij²)(p_j − p_i),
/// its norm clipped to `speed_limit`.
struct FormationSpec {
  double gain = 1.0;                  ///< k [1/(m²·s)], > 0
  std::vector<double> distances;      ///< row-major N×N d_ij [m] ≥ 0 (read where a_ij > 0)
  double speed_limit = std::numeric_limits<double>::infinity();  ///< [m/s], > 0
  double tolerance = 0.01;            ///< "formed" when every listed |‖p_j − p_i‖ − d_ij| is below this [m]
};

class Controller;
/// Builds a user controller from its keys (controller.hpp).
using ControllerFactory = std::function<std::unique_ptr<Controller>(const ControllerParams& params)>;

/// A controller of the user's own, registered under `type` (controller.hpp).
struct CustomControllerSpec {
  std::string type;
  ControllerParams params;    ///< the keys of its `controller:` block
  ControllerFactory factory;  ///< the factory registered when the world loaded
  std::vector<std::string> metric_names;  ///< what its controller declared it reports (Controller::metric_names)
  /// `equation:` — the law as the report shows it: LaTeX-subset text or MathML (report/tex_mathml.hpp)
  std::string equation;
  /// its `distances` key, when it reads as a formation's (one distance, or N×N) [m]: the law drives
  /// a formation, so the formation analysis attaches by default, not a meeting point
  std::vector<double> formation_distances;
  /// the report's names for its keys, `symbols: {delta: "\\Delta"}` (TeX subset) and `units: {delta: m}`
  std::map<std::string, std::string> symbols, units;
};

struct World;
struct State;
/// A quantity of the user's own, measured at every sampled step: a formation's error, a coverage
/// cost (register_metric, metric.hpp).
using MetricFunction = std::function<double(const World& world, const State& state)>;
/// A metric a world lists under `metrics:`, resolved through the registry when the world loads.
struct WorldMetric {
  std::string name;
  MetricFunction function;
};

/// An analysis a world asks for under `analysis:`, whatever law drives its robots. Unset fields
/// take the world's own law's values when it is that analysis's law, else the defaults.
struct AnalysisRequest {
  enum class Kind { consensus, flocking, navigation, formation, registered };
  Kind kind = Kind::consensus;
  std::string name;                 ///< registered: the name it was registered under (register_analysis)
  std::optional<Vec2> goal;         ///< navigation: the goal [m]
  std::optional<double> tolerance;  ///< consensus [m], flocking [m/s], navigation [m], formation [m]
  std::optional<double> gain;       ///< consensus: k of the Laplacian protocol whose rate is predicted
  std::vector<double> distances;    ///< formation: row-major N×N d_ij [m]; empty: the law's own
};
const char* to_string(AnalysisRequest::Kind kind);

/// A shape of the user's own that trajectories.png, the frames and the video draw (`draw:`):
/// dashed, in the legend under its label.
struct DrawItem {
  enum class Kind {
    points,    ///< markers at `points`
    polyline,  ///< through `points`, back to the first when `closed`
    circle,    ///< `center`, `radius`
    network,   ///< the network's edges at the final state (trajectories.png)
  };
  Kind kind = Kind::points;
  std::vector<Vec2> points;  ///< [m]
  bool closed = false;
  Vec2 center;          ///< [m]
  double radius = 0.0;  ///< [m]
  std::string label;    ///< empty: not in the legend
};

/// The world names no controller: whoever steps the run gives every step's controls.
struct NoController {};

/// The controller of every robot in the world.
using ControllerSpec = std::variant<PotentialFieldSpec, ConsensusSpec, FlockingSpec, CustomControllerSpec,
                                    NoController, GoToGoalSpec, GoToPoseSpec, FormationSpec>;

/// A `robots:` entry's own law (`robots[g].controller`): it drives that group's robots in place
/// of the world's controller, seeing the whole world and network.
struct GroupController {
  int group = 0;
  ControllerSpec spec;  ///< per-robot targets indexed by the world's robots (the group's filled)
};

/// The controller's type as a world file names it ("none" for NoController).
std::string controller_type(const ControllerSpec& spec);

/// The largest graph whose N×N adjacency NetworkSpec keeps beside its rows (128 MiB).
inline constexpr std::size_t kDenseAdjacencyLimit = 4096;

/// Who senses whom. Convention (docs/worlds.md): a_ij > 0 means robot i listens to robot j,
/// i.e. i's control uses p_j; the degree matrix counts what each robot listens to,
/// D_ii = Σ_j a_ij, and L = D − A, so every row of L sums to zero.
struct NetworkSpec {
  enum class Type {
    complete,  ///< everyone hears everyone, a_ij = 1 for i ≠ j
    graph,     ///< a fixed graph: `adjacency` below
    radius,    ///< i hears j when ‖p_i − p_j‖ < rho, recomputed every step
  };
  Type type = Type::complete;
  bool directed = false;
  /// graph: who each robot hears, at any size: robot i hears heard[k] (ascending) with weight
  /// heard_weight[k] > 0, for k from heard_begin[i] to heard_begin[i + 1] (N + 1 entries)
  std::vector<std::uint32_t> heard_begin, heard;
  std::vector<double> heard_weight;
  /// graph of at most kDenseAdjacencyLimit robots: the same weights as a row-major N×N matrix,
  /// a_ij ≥ 0 with a zero diagonal. Empty above (N² numbers need not fit): read the rows.
  std::vector<double> adjacency;
  double rho = 0.0;  ///< radius [m], > 0
  /// Each message (i hears j) lost with this probability at each step, independently, seeded.
  double dropout = 0.0;
  /// What the world's controller hears is this many steps old (the whole sensed state, as in
  /// Olfati-Saber & Murray's u_i = Σ_j a_ij (x_j(t − τ) − x_i(t − τ))).
  std::int64_t delay = 0;
  bool ideal() const { return dropout == 0.0 && delay == 0; }
};

/// What the world's controller senses: the true state plus seeded Gaussian noise, one draw per
/// robot and coordinate at each step (the true state is what moves and what is validated).
struct SensingSpec {
  double position_noise = 0.0;  ///< σ [m], ≥ 0
  double velocity_noise = 0.0;  ///< σ [m/s], ≥ 0
};

/// The region pictures show, when the world fixes it.
struct ViewSpec {
  Vec2 min, max;  ///< [m], min < max in both coordinates
};

/// A family of runs of one world: the key, and the values it takes in turn (`swarmbox sweep`).
struct SweepSpec {
  std::string key;                  ///< a --set key path, e.g. robots[0].count
  std::vector<std::string> values;  ///< YAML texts (blocks in flow style), validated when each variant loads
  std::vector<std::string> labels;  ///< one per value, for legends and folder names; empty: the values
};

/// A study: the Cartesian product of its keys' values (the first key varies slowest), each grid
/// point run once per seed (`swarmbox sweep`).
struct StudySpec {
  std::vector<SweepSpec> axes;
  /// `--set seed=S` for each; empty: every grid point runs once with the world's own seed
  std::vector<std::uint64_t> seeds;
};

/// The near-identity diffeomorphism that runs a single-integrator law on kinematic unicycles: the
/// law sees each robot at the point l ahead of its axle, p + l (cos θ, sin θ), and its velocity
/// u for that point becomes v = cos θ uₓ + sin θ u_y, ω = (−sin θ uₓ + cos θ u_y)/l.
struct SiToUnicycleMapping {
  /// projection: the diffeomorphism above (si_to_unicycle); heading: Robotarium's
  /// create_si_to_uni_dynamics (si_to_unicycle_heading), which sees each robot at its axle and turns
  /// it towards u: v = k_v (cos θ, sin θ)·u, ω = ω_max atan2((−sin θ, cos θ)·u, (cos θ, sin θ)·u)/(π/2)
  enum class Kind { projection, heading };
  Kind kind = Kind::projection;
  double projection_distance = 0.05;  ///< l [m], > 0 (projection)
  double linear_velocity_gain = 1.0;  ///< k_v (heading)
  double angular_velocity_limit = 3.141592653589793;  ///< ω_max [rad/s] (heading)
  /// the distance ahead of the axle at which the law sees the robot: l, or 0 for heading
  double offset() const { return kind == Kind::projection ? projection_distance : 0.0; }
};

/// The arena: a rectangle of static walls (Box2D edges), validated like obstacles and used by the
/// barrier certificate's boundary constraints.
struct ArenaSpec {
  Vec2 min, max;  ///< [m], min < max in both coordinates
};

/// A barrier-certificate safety filter applied to every step's controls, whoever computed them:
/// each robot i solves min ‖u_i − û_i‖² over its neighbours' half-planes (docs/worlds.md).
struct BarrierSpec {
  double gain = 100.0;           ///< γ
  double safety_radius = 0.15;   ///< r, the distance kept between robots' (projected) centres [m], > 0
  double magnitude_limit = 0.2;  ///< s, the speed octagon's radius [m/s], > 0; ∞: none
  bool boundary = false;         ///< keep robots inside the arena too (needs `arena:`)
  /// pairs farther apart than this get no constraint [m]; 0: as far as a constraint could bind
  double sensing_radius = 0.0;
  double projection_distance = 0.05;  ///< l for kinematic unicycles when the controller has no mapping [m]
  /// With a mapping: filter the law's single-integrator velocities before the map (false), or the
  /// robots' unicycle inputs after it, through the point l ahead of the axle (true: `acts_on: inputs`).
  bool on_inputs = false;
};

/// `report:` in a world, or a report.yaml beside the runs: what heads `swarmbox report`'s document.
struct ReportSpec {
  std::string title;
  std::vector<std::string> authors;  ///< "First Last"; the PDF is named after their last names
  std::string course;
  std::string date;
  /// the students' discussion in Markdown, as written (relative to `source`'s folder)
  std::string notes;
  /// the lab's part in the PDF's name (BE_<lab>_LAST.pdf); empty: from the runs' laws
  std::string lab;
  std::string source;  ///< the file it was read from
};

struct World {
  std::string name;        ///< human-readable title
  std::string source;      ///< the file it was loaded from
  std::uint64_t seed = 0;  ///< seeds every random initial condition
  TimeSpec time;
  Physics physics = Physics::box2d;
  std::vector<Obstacle> obstacles;
  std::vector<WallSegment> walls;  ///< `walls:` segments (two-sided), beside the arena's sides
  std::vector<Robot> robots;
  /// Each `robots:` entry's drive (kinematic unicycles and differential drives; default elsewhere).
  std::vector<DriveSpec> drives;
  /// Each `robots:` entry's `label` (figures' legends name its robots by it); empty where none.
  std::vector<std::string> group_labels;
  ControllerSpec controller;
  /// `controller.mapping`: the single-integrator law drives kinematic unicycles through it
  std::optional<SiToUnicycleMapping> mapping;
  std::vector<GroupController> group_controllers;  ///< groups with a law of their own
  std::optional<ArenaSpec> arena;     ///< `arena:`
  std::optional<BarrierSpec> safety;  ///< `safety: {barrier: ...}`
  std::optional<NetworkSpec> network;  ///< unset: robots sense no one
  std::optional<SensingSpec> sensing;  ///< `sensing:`; unset: the controller sees the true state
  std::optional<ViewSpec> view;        ///< unset: pictures fit everything the run visits
  std::optional<StudySpec> sweep;      ///< only `swarmbox sweep` reads it
  /// `analysis:`; empty: the world's built-in law's own analyses, or for any other law those its
  /// robots and network imply (analysis/analysis_plan.hpp)
  std::optional<std::vector<AnalysisRequest>> analyses;  ///< `analysis: none` is the empty list
  std::vector<WorldMetric> metrics;  ///< `metrics:`, in the file's order
  std::vector<DrawItem> draw;        ///< `draw:`, in the file's order
  std::optional<ExpectSpec> expect;  ///< `expect:`: what the run must show (`swarmbox test`)
  std::optional<ReportSpec> report;  ///< `report:`: the heading of `swarmbox report`'s document
  /// The `--set KEY=VALUE` overrides applied to the file, in order (figures' subtitles name them).
  std::vector<std::string> sets;
  /// The document as run: the file's text when nothing was overridden, else the overridden YAML
  /// (each run folder keeps it as world.yaml, so the run can be read back and compared).
  std::string yaml;
  /// The document as run, normalized: keys sorted, numbers evaluated (`1`, `+1`, `1.0` and `(2-1)`
  /// alike), quoting dropped, and the seed left out. Two worlds with the same identity and seed
  /// are one sample: a study refuses the second.
  std::string sample_identity;
  /// What computed the controls when it was not the world's controller: "python: f" for
  /// run(controller=f), "caller's controls" for a loop of step(u); empty: the world's own. Every
  /// output names it, and says the world's law was not used.
  std::string driven_by;
};

/// The world's walls, in the order contacts name them: the arena's bottom, right, top and left
/// sides (when it has an arena), then its `walls:` segments.
std::vector<WallSegment> wall_segments(const World& world);
/// The world has an arena or `walls:`.
inline bool has_walls(const World& world) {
  return world.arena.has_value() || !world.walls.empty();
}
/// "the arena's bottom wall", ..., "wall 0" (of `walls:`) for wall w of wall_segments().
std::string wall_name(const World& world, std::size_t w);

/// "" for an ideal network and exact sensing; else what is imperfect, for outputs to say
/// ("messages lost with p = 0.1 each step; heard 3 steps late; positions sensed with σ = 0.01 m").
std::string imperfections_of(const World& world);

/// What drove the run, as outputs name it: `driven_by`, else the world's controller type.
std::string driver_of(const World& world);
/// "the world's flocking law was not used" when something else drove the run; "" otherwise.
std::string unused_law_note(const World& world);

/// How legends name robot i: its group's label (with its place in the group when the group has
/// several robots, "followers 2"), else "robot i".
std::string robot_label(const World& world, std::size_t i);

/// The point the world's robots head for: a potential field's goal, a flock's goal; none otherwise.
std::optional<Vec2> goal_of(const World& world);

/// The target distances of the world's formation, row-major N×N [m]: its formation law's, or a
/// user law's `distances` key; nullptr when its law drives no formation.
const std::vector<double>* formation_targets(const World& world);
/// Some robot's collision circle is ahead of its axle (footprint_of, sim/drive.hpp).
bool has_footprint_offsets(const World& world);
/// Every robot's own goal (go_to_goal, go_to_pose), one per robot; empty for other laws.
std::vector<Vec2> robot_goals(const World& world);
/// Robot i's own goal: go_to_goal's and go_to_pose's per robot, else goal_of(world).
std::optional<Vec2> goal_of(const World& world, std::size_t robot);

const char* to_string(Model model);
const char* to_string(Physics physics);

}  // namespace swarmbox

#include "initial_conditions.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "drive_reader.hpp"
#include "random.hpp"
#include "suggest.hpp"
#include "swarmbox/sim/resources.hpp"

namespace swarmbox {
namespace {

// One random stream per group and quantity, so editing one never reshuffles another.
enum Quantity : std::uint64_t { kPosition = 0, kVelocity = 1, kSpeed = 2, kHeading = 3 };
std::uint64_t stream_of(std::size_t group, Quantity q) {
  return group * 16 + q;
}

bool is_point(const YAML::Node& node) {
  return node.IsSequence() && node.size() > 0 && !node[0].IsSequence();
}

// {normal: {...}} or {uniform: {...}}: returns the distribution's name and its parameters
std::pair<std::string, YAML::Node> distribution(const YamlSource& src, const YAML::Node& node, const std::string& path,
                                                bool points) {
  const std::vector<std::string> kinds =
      points ? std::vector<std::string>{"normal", "uniform", "lattice", "circle"}
             : std::vector<std::string>{"normal", "uniform"};
  if (node.size() != 1) src.fail(node, path, "a distribution is a mapping with one key: " + join(kinds, ", "));
  const auto entry = *node.begin();
  const std::string name = read_choice(src, entry.first, child_path(path, entry.first.Scalar()), kinds);
  return {name, entry.second};
}

// A lattice of n points filling [min, max] as evenly as the box's shape allows, each moved by up to
// ±jitter/2 of the spacing: random-looking starts without the overlaps uniform sampling makes.
std::vector<Vec2> lattice(Vec2 lo, Vec2 hi, double jitter, std::size_t n, Random& rng) {
  const double w = hi.x - lo.x, h = hi.y - lo.y;
  // never more columns than points: a box far wider than tall is one row (and the count stays a size)
  const double wanted = std::ceil(std::sqrt(static_cast<double>(n) * (w > 0 && h > 0 ? w / h : 1.0)));
  const auto columns = std::max<std::size_t>(
      1, wanted <= static_cast<double>(n) ? static_cast<std::size_t>(wanted) : n);
  const std::size_t rows = (n + columns - 1) / columns;
  const double dx = columns > 1 ? w / static_cast<double>(columns - 1) : 0.0;
  const double dy = rows > 1 ? h / static_cast<double>(rows - 1) : 0.0;
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < n; ++k) {
    const double cx = lo.x + dx * static_cast<double>(k % columns), cy = lo.y + dy * static_cast<double>(k / columns);
    points.push_back({cx + jitter * dx * rng.uniform(-0.5, 0.5), cy + jitter * dy * rng.uniform(-0.5, 0.5)});
  }
  return points;
}

// A point, a list of points, or a distribution of points.
std::vector<Vec2> read_points(const YamlSource& src, const YAML::Node& node, const std::string& path,
                              std::optional<std::size_t>& count, bool shared_point_allowed, Random rng) {
  if (is_point(node)) {
    const Vec2 p = read_vec2(src, node, path);
    const std::size_t n = count.value_or(1);
    if (n > 1 && !shared_point_allowed)
      src.fail(node, path,
               "one point for " + std::to_string(n) +
                   " robots puts them on top of each other; give a list of points or a distribution");
    count = n;
    return std::vector<Vec2>(n, p);
  }
  if (node.IsSequence()) {
    if (count && *count != node.size())
      src.fail(node, path, "lists " + std::to_string(node.size()) + " points for count " + std::to_string(*count));
    count = node.size();
    std::vector<Vec2> points;
    for (std::size_t i = 0; i < node.size(); ++i) points.push_back(read_vec2(src, node[i], index_path(path, i)));
    return points;
  }
  if (!node.IsMap())
    src.fail(node, path,
             "must be a point [x, y], a list of points, or {normal: ...} / {uniform: ...}, got " + describe(node));
  const auto [name, params] = distribution(src, node, path, true);
  const std::string ppath = child_path(path, name);
  MapReader m(src, params, ppath);
  const std::size_t n = count.value_or(1);
  count = n;
  std::vector<Vec2> points(n);
  if (name == "circle") {
    // evenly round a circle from the angle `phase`: point k at c + R (cos(φ + 2πk/n), sin(φ + 2πk/n))
    const Vec2 c = read_vec2(src, m.required("center"), m.path_of("center"));
    const YAML::Node radius_node = m.required("radius");
    const double radius = read_finite(src, radius_node, m.path_of("radius"));
    if (!(radius > 0.0)) src.fail(radius_node, m.path_of("radius"), "must be > 0, got " + radius_node.Scalar());
    const YAML::Node phase_node = m.optional("phase");
    const double phase = phase_node.IsDefined() ? read_finite(src, phase_node, m.path_of("phase")) : 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = phase + 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
      points[k] = {c.x + radius * std::cos(a), c.y + radius * std::sin(a)};
    }
  } else if (name == "normal") {
    const Vec2 mean = read_vec2(src, m.required("mean"), m.path_of("mean"));
    const YAML::Node std_node = m.required("std");
    Vec2 sd;
    if (std_node.IsSequence())
      sd = read_vec2(src, std_node, m.path_of("std"));
    else
      sd.x = sd.y = read_finite(src, std_node, m.path_of("std"));
    if (sd.x < 0.0 || sd.y < 0.0) src.fail(std_node, m.path_of("std"), "must be ≥ 0");
    for (Vec2& p : points) p = {rng.normal(mean.x, sd.x), rng.normal(mean.y, sd.y)};
  } else {
    const YAML::Node min_node = m.required("min");
    const Vec2 lo = read_vec2(src, min_node, m.path_of("min"));
    const Vec2 hi = read_vec2(src, m.required("max"), m.path_of("max"));
    if (lo.x > hi.x || lo.y > hi.y) src.fail(min_node, m.path_of("min"), "must not exceed max in either coordinate");
    if (name == "uniform") {
      for (Vec2& p : points) p = {rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y)};
    } else {
      double jitter = 0.0;
      const YAML::Node j = m.optional("jitter");
      if (j.IsDefined()) {
        jitter = read_finite(src, j, m.path_of("jitter"));
        if (jitter < 0.0 || jitter > 1.0)
          src.fail(j, m.path_of("jitter"), "must be between 0 and 1 (of the spacing), got " + j.Scalar());
      }
      points = lattice(lo, hi, jitter, n, rng);
    }
  }
  m.finish();
  return points;
}

// A number, a list of numbers (one per robot), or a distribution of numbers.
std::vector<double> read_values(const YamlSource& src, const YAML::Node& node, const std::string& path,
                                std::size_t count, Random rng) {
  if (node.IsScalar()) return std::vector<double>(count, read_finite(src, node, path));
  if (node.IsSequence()) {
    if (node.size() != count)
      src.fail(node, path, "lists " + std::to_string(node.size()) + " values for " + std::to_string(count) + " robots");
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i) values.push_back(read_finite(src, node[i], index_path(path, i)));
    return values;
  }
  if (!node.IsMap())
    src.fail(node, path,
             "must be a number, a list of numbers, or {normal: ...} / {uniform: ...}, got " + describe(node));
  const auto [name, params] = distribution(src, node, path, false);
  MapReader m(src, params, child_path(path, name));
  std::vector<double> values(count);
  if (name == "normal") {
    const double mean = read_finite(src, m.required("mean"), m.path_of("mean"));
    const YAML::Node std_node = m.required("std");
    const double sd = read_finite(src, std_node, m.path_of("std"));
    if (sd < 0.0) src.fail(std_node, m.path_of("std"), "must be ≥ 0");
    for (double& v : values) v = rng.normal(mean, sd);
  } else {
    const YAML::Node min_node = m.required("min");
    const double lo = read_finite(src, min_node, m.path_of("min"));
    const double hi = read_finite(src, m.required("max"), m.path_of("max"));
    if (lo > hi) src.fail(min_node, m.path_of("min"), "must not exceed max");
    for (double& v : values) v = rng.uniform(lo, hi);
  }
  m.finish();
  return values;
}

Model read_model(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  const std::string model = read_choice(
      src, node, path,
      {"single_integrator", "unicycle", "double_integrator", "unicycle_kinematic", "differential_drive"});
  if (model == "unicycle") return Model::unicycle;
  if (model == "double_integrator") return Model::double_integrator;
  if (model == "unicycle_kinematic") return Model::unicycle_kinematic;
  if (model == "differential_drive") return Model::differential_drive;
  return Model::single_integrator;
}

}  // namespace

std::vector<Vec2> read_target_points(const YamlSource& src, const YAML::Node& node, const std::string& path,
                                     std::size_t count, std::uint64_t seed, std::uint64_t stream) {
  std::optional<std::size_t> n = count;
  return read_points(src, node, path, n, true, Random(seed, stream));
}

std::vector<Robot> read_robot_groups(const YamlSource& src, const YAML::Node& node, std::uint64_t seed,
                                     std::vector<std::string>& labels, std::vector<DriveSpec>& drives) {
  if (!node.IsSequence() || node.size() == 0)
    src.fail(node, "robots", "must be a non-empty list of robot groups, got " + describe(node));
  std::vector<Robot> robots;
  for (std::size_t g = 0; g < node.size(); ++g) {
    MapReader m(src, node[g], index_path("robots", g));
    // a preset names its model: `preset: gritsbot` is a differential drive
    const Model model = m.has("preset") && !m.has("model") ? Model::differential_drive
                                                            : read_model(src, m.required("model"), m.path_of("model"));
    drives.push_back(read_drive(m, model));
    m.optional("controller");  // the group's own law: read with the world's controller
    const YAML::Node label = m.optional("label");
    labels.push_back(label.IsDefined() ? read_string(src, label, m.path_of("label")) : "");
    const YAML::Node radius_node = m.optional("radius");
    double radius = drives.back().preset == "gritsbot" ? kGritsbotRadius : 0.05;
    if (radius_node.IsDefined()) {
      radius = read_finite(src, radius_node, m.path_of("radius"));
      if (radius < 0.0) src.fail(radius_node, m.path_of("radius"), "must be ≥ 0, got " + radius_node.Scalar());
    }
    std::optional<std::size_t> count;
    const YAML::Node count_node = m.optional("count");
    if (count_node.IsDefined()) {
      const long long c = read_integer(src, count_node, m.path_of("count"));
      if (c < 1) src.fail(count_node, m.path_of("count"), "must be ≥ 1, got " + count_node.Scalar());
      if (c > 100'000'000) src.fail(count_node, m.path_of("count"), "must be at most 10^8, got " + count_node.Scalar());
      count = static_cast<std::size_t>(c);
      // refuse a swarm that cannot run here before generating it
      const double total = static_cast<double>(robots.size() + *count);
      if (total * kRunBytesPerRobot > memory_limit()) {
        std::ostringstream msg;
        msg << static_cast<std::size_t>(total) << " robots need about " << human_bytes(total * kRunBytesPerRobot)
            << " to run (" << human_bytes(kRunBytesPerRobot) << " each), more than the " << human_bytes(memory_limit())
            << " available; lower the count, or raise the limit with --max-memory";
        src.fail(count_node, m.path_of("count"), msg.str());
      }
    }

    const std::vector<Vec2> positions = read_points(src, m.required("position"), m.path_of("position"), count, false,
                                                    Random(seed, stream_of(g, kPosition)));
    const std::size_t n = *count;
    std::vector<RobotInit> init(n);
    for (std::size_t i = 0; i < n; ++i) init[i].position = positions[i];

    const std::string model_name = to_string(model);
    if (model == Model::unicycle || is_kinematic_unicycle(model)) {
      const YAML::Node heading = m.optional("heading");
      if (model == Model::unicycle) {
        if (const YAML::Node speed = m.optional("speed"); speed.IsDefined()) {
          const auto v = read_values(src, speed, m.path_of("speed"), n, Random(seed, stream_of(g, kSpeed)));
          for (std::size_t i = 0; i < n; ++i) init[i].speed = v[i];
        }
      } else {
        m.forbid("speed", "a " + model_name + " robot's speed is its input's; it has no speed state");
      }
      if (heading.IsDefined()) {
        const auto th = read_values(src, heading, m.path_of("heading"), n, Random(seed, stream_of(g, kHeading)));
        for (std::size_t i = 0; i < n; ++i) init[i].heading = th[i];
      }
    } else {
      m.forbid("speed", "only unicycle robots take 'speed' (this group is " + model_name + ")");
      m.forbid("heading", "only unicycle-type robots take 'heading' (this group is " + model_name + ")");
    }
    if (model == Model::double_integrator) {
      const YAML::Node velocity = m.optional("velocity");
      if (velocity.IsDefined()) {
        std::optional<std::size_t> same = n;
        const auto v =
            read_points(src, velocity, m.path_of("velocity"), same, true, Random(seed, stream_of(g, kVelocity)));
        for (std::size_t i = 0; i < n; ++i) init[i].velocity = v[i];
      }
    } else {
      m.forbid("velocity", "only double_integrator robots take 'velocity' (this group is " + model_name + ")");
    }
    m.finish();

    for (const RobotInit& ri : init) robots.push_back({model, radius, static_cast<int>(g), ri});
  }
  return robots;
}

}  // namespace swarmbox

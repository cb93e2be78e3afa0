#include "swarmbox/control/barrier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {
namespace {

// aᵀu ≤ b up to rounding in its terms
bool satisfies(const HalfPlane& h, Vec2 u) {
  const double lhs = dot(h.a, u);
  return lhs <= h.b + 1e-12 * std::max({1.0, std::abs(h.b), std::abs(lhs)});
}

// The distance d from which (γ/2)(d² − r²)³ ≥ 2 d s: no velocity of speed ≤ s can then violate a
// pair's constraint, so farther pairs change nothing (found by bisection; ∞ when s is).
double binding_reach(double gain, double radius, double speed) {
  if (!std::isfinite(speed)) return std::numeric_limits<double>::infinity();
  const auto slack = [&](double d) { return 0.5 * gain * std::pow(d * d - radius * radius, 3) - 2.0 * d * speed; };
  double lo = radius, hi = radius + 1.0;
  while (slack(hi) < 0.0) hi *= 2.0;
  for (int k = 0; k < 200 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (slack(mid) < 0.0 ? lo : hi) = mid;
  }
  return hi * (1.0 + 1e-9);
}

}  // namespace

std::optional<Vec2> closest_in_half_planes(Vec2 target, std::span<const HalfPlane> planes) {
  Vec2 u = target;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const HalfPlane& h = planes[k];
    if (satisfies(h, u)) continue;
    const double aa = dot(h.a, h.a);
    if (aa == 0.0) return std::nullopt;  // 0 ≤ b fails: no u at all
    // the line aᵀu = b: its point closest to the target, and its direction
    const Vec2 p0 = target - ((dot(h.a, target) - h.b) / aa) * h.a;
    const double len = std::sqrt(aa);
    const Vec2 d{-h.a.y / len, h.a.x / len};
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < k; ++j) {
      const double c = dot(planes[j].a, d);
      const double room = planes[j].b - dot(planes[j].a, p0);
      const double scale = 1e-12 * std::max({1.0, std::abs(planes[j].b), norm(planes[j].a)});
      if (std::abs(c) <= 1e-14 * std::sqrt(dot(planes[j].a, planes[j].a))) {
        if (room < -scale) return std::nullopt;  // parallel and cut off
        continue;
      }
      if (c > 0.0)
        hi = std::min(hi, room / c);
      else
        lo = std::max(lo, room / c);
    }
    if (lo > hi) {
      if (lo - hi > 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)})) return std::nullopt;
      hi = lo;
    }
    const double t = std::clamp(0.0, lo, hi);
    u = p0 + t * d;
  }
  return u;
}

BarrierCertificate::BarrierCertificate(const BarrierSpec& spec, const std::optional<ArenaSpec>& arena,
                                       std::vector<double> offsets)
    : spec_(spec), arena_(arena), offsets_(std::move(offsets)) {
  for (double l : offsets_) max_offset_ = std::max(max_offset_, l);
  const double reach = binding_reach(spec_.gain, spec_.safety_radius + 2.0 * max_offset_, spec_.magnitude_limit);
  cutoff_ = spec_.sensing_radius > 0.0 ? spec_.sensing_radius : reach;
  all_pairs_ = !std::isfinite(cutoff_);
}

void BarrierCertificate::robot_planes(std::size_t i, std::span<const double> qx, std::span<const double> qy,
                                      std::vector<HalfPlane>& planes) const {
  planes.clear();
  const double gain = spec_.gain, r = spec_.safety_radius;
  // the speed octagon a_mᵀu ≤ s cos(π/8), a_m = (cos mπ/4, sin mπ/4)
  if (std::isfinite(spec_.magnitude_limit)) {
    const double bound = spec_.magnitude_limit * std::cos(std::numbers::pi / 8.0);
    for (int m = 0; m < 8; ++m) {
      const double angle = m * std::numbers::pi / 4.0;
      planes.push_back({{std::cos(angle), std::sin(angle)}, bound});
    }
  }
  // the arena: u_y ≤ 0.4 γ (y_max − r/2 − y)³ and so on, with Robotarium's factor 0.4
  if (spec_.boundary && arena_) {
    const double keep = 0.5 * r + offsets_[i];
    const auto cube = [](double v) { return v * v * v; };
    planes.push_back({{0.0, 1.0}, 0.4 * gain * cube(arena_->max.y - keep - qy[i])});
    planes.push_back({{0.0, -1.0}, 0.4 * gain * cube(qy[i] - arena_->min.y - keep)});
    planes.push_back({{1.0, 0.0}, 0.4 * gain * cube(arena_->max.x - keep - qx[i])});
    planes.push_back({{-1.0, 0.0}, 0.4 * gain * cube(qx[i] - arena_->min.x - keep)});
  }
  const auto pair = [&](std::size_t j) {
    const Vec2 e{qx[i] - qx[j], qy[i] - qy[j]};
    const double rij = r + offsets_[i] + offsets_[j];
    const double h = dot(e, e) - rij * rij;
    planes.push_back({{-2.0 * e.x, -2.0 * e.y}, 0.5 * gain * h * h * h});
  };
  if (all_pairs_) {
    for (std::size_t j = 0; j < qx.size(); ++j)
      if (j != i) pair(j);
  } else {
    for (std::uint32_t k = near_.begin[i]; k < near_.begin[i + 1]; ++k) pair(near_.index[k]);
  }
}

void BarrierCertificate::filter(std::span<const double> qx, std::span<const double> qy, std::vector<Vec2>& u,
                                std::vector<BarrierOutcome>& outcomes) {
  const std::size_t n = qx.size();
  outcomes.assign(n, BarrierOutcome{});
  if (!all_pairs_) search_.find(qx, qy, cutoff_, near_, true);
  parallel_for(n, [&](std::size_t first, std::size_t last) {
    std::vector<HalfPlane> planes;
    for (std::size_t i = first; i < last; ++i) {
      robot_planes(i, qx, qy, planes);
      std::optional<Vec2> safe = closest_in_half_planes(u[i], planes);
      if (!safe) {
        // already inside a constraint it cannot leave within the octagon: ask only that nothing
        // gets worse (every bound raised to ≥ 0, which u = 0 meets), as close to û as that allows
        for (HalfPlane& h : planes) h.b = std::max(h.b, 0.0);
        safe = closest_in_half_planes(u[i], planes);
        outcomes[i].infeasible = true;
        if (!safe) safe = Vec2{0.0, 0.0};
      }
      outcomes[i].change = norm(*safe - u[i]);
      u[i] = *safe;
    }
  });
}

}  // namespace swarmbox

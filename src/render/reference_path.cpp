#include "reference_path.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace swarmbox {
namespace {

Vec2 centroid(const Record& r, std::size_t sample) {
  Vec2 c;
  for (std::size_t i = 0; i < r.robots(); ++i) c += Vec2{r.x[r.at(sample, i)], r.y[r.at(sample, i)]};
  return (1.0 / static_cast<double>(r.robots())) * c;
}

Vec2 mean_velocity(const Record& r, std::size_t sample) {
  Vec2 v;
  for (std::size_t i = 0; i < r.robots(); ++i) v += Vec2{r.vx[r.at(sample, i)], r.vy[r.at(sample, i)]};
  return (1.0 / static_cast<double>(r.robots())) * v;
}

// v̄ follows v_ref = iRω e^{iωt} through H = k/(k + iω), so p̄(t) → c + HR e^{iωt} with
// c = p̄(0) − HR + (v̄(0) − iRωH)/k (in complex numbers, continuous time)
Vec2 predicted_centre(const CircleReference& c, Vec2 p0, Vec2 v0) {
  using C = std::complex<double>;
  const C i{0, 1}, h = c.gain / (c.gain + i * c.omega);
  const C centre = C{p0.x, p0.y} - h * c.radius + (C{v0.x, v0.y} - i * c.radius * c.omega * h) / c.gain;
  return {centre.real(), centre.imag()};
}

}  // namespace

std::optional<ReferenceCircle> reference_circle(const World& world, const Record& r) {
  const auto* flock = std::get_if<FlockingSpec>(&world.controller);
  if (!flock || !flock->reference || flock->reference->omega == 0.0 || r.samples() == 0 || r.robots() == 0)
    return std::nullopt;
  const CircleReference& c = *flock->reference;
  if (flock->law == FlockingSpec::Law::olfati_saber) return ReferenceCircle{{0, 0}, c.radius};
  if (c.gain == 0.0) return std::nullopt;
  const double turn = 2 * std::numbers::pi / std::fabs(c.omega);
  const double end = r.time.back();
  if (end - r.time.front() < turn)
    return ReferenceCircle{predicted_centre(c, centroid(r, 0), mean_velocity(r, 0)), c.radius};
  Vec2 sum;
  std::size_t n = 0;
  for (std::size_t k = 0; k < r.samples(); ++k)
    if (r.time[k] > end - turn) sum += centroid(r, k), ++n;
  return ReferenceCircle{(1.0 / static_cast<double>(n)) * sum, c.radius};
}

}  // namespace swarmbox

// The roofline of a flocking step (issue 25): a tight kernel of the same law on the same worlds,
// beside the steps of swarmbox's euler run, in ns per robot-step, at 1,000, 10,000 and 100,000 robots.
//
// The kernel: Reynolds flocking of double integrators (α = 0.5, β = 0.05, γ = 0.1, s(d) = d/‖d‖³)
// over a radius network ρ = 1.7 m, 1 robot per m², uniform random starts — each step a counting
// sort of the robots into ρ-cells, each robot's candidates as three contiguous runs of the sorted
// arrays (its row of cells above, its own, below) in explicit vector lanes (xsimd: 8 doubles with
// AVX-512), the collision check (pairs closer than 2r, the closest clearance) fused into that
// loop, the Euler step, all on swarmbox's own workers; a run of k steps checks its k + 1 states,
// the last one too, as swarmbox's run observes them. It keeps no neighbour lists, no components,
// no metrics, no trajectory: the floor any simulator of this law pays. It is checked against
// swarmbox's trajectory (the largest position difference after the first steps, printed). The two
// are timed alternately, the kernel six times and swarmbox five, and each one's fastest counts.
//
// Run: build/swarmbox_bench_limit [N[:steps] ...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

#include <xsimd/xsimd.hpp>

#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world_files/world_loader.hpp"

using namespace swarmbox;

namespace {

using B = xsimd::batch<double>;  // the widest this machine has (-march=native)

constexpr double kRho = 1.7, kRadius = 0.1, kAlpha = 0.5, kBeta = 0.05, kGamma = 0.1, kDt = 0.01;

World flock(std::size_t n, std::int64_t steps) {
  const double side = std::sqrt(static_cast<double>(n));
  const std::string box = "[" + std::to_string(side) + ", " + std::to_string(side) + "]";
  const std::string yaml = "name: limit\nseed: 1\ntime: {dt: 0.01, duration: " +
                           std::to_string(static_cast<double>(steps) * kDt) +
                           "}\nphysics: euler\nrobots:\n  - model: double_integrator\n    radius: 0.1\n    count: " +
                           std::to_string(n) + "\n    position: {uniform: {min: [0, 0], max: " + box +
                           "}}\n    velocity: {normal: {mean: [1, 0.3], std: 0.5}}\n"
                           "network: {type: radius, rho: 1.7}\ncontroller: {type: flocking, alpha: 0.5, beta: 0.05, "
                           "gamma: 0.1, separation: {kind: power, n: 1}}\n";
  return world_from_yaml(yaml, "limit.yaml");
}

class TightKernel {
 public:
  explicit TightKernel(const State& s)
      : n_(s.size()), x_(s.x.begin(), s.x.end()), y_(s.y.begin(), s.y.end()), vx_(s.vx.begin(), s.vx.end()),
        vy_(s.vy.begin(), s.vy.end()), id_(n_) {
    for (std::size_t i = 0; i < n_; ++i) id_[i] = static_cast<std::uint32_t>(i);
    alignas(64) double lanes[B::size];
    for (std::size_t l = 0; l < B::size; ++l) lanes[l] = static_cast<double>(l);
    iota_ = B::load_aligned(lanes);
  }

  void step() {
    evaluate();
    advance();
  }

  // the law and the collision check at this state, the robots sorted into cells (the last state of
  // a run is checked too, without a step: a run of k steps sees k + 1 states, as swarmbox's does)
  void evaluate() {
    sort_into_cells();
    const std::size_t parts = std::max<std::size_t>(1, worker_threads());
    std::vector<PerWorker<std::pair<std::size_t, double>>> found(parts, {{0, INFINITY}});
    ux_.assign(n_, 0.0);
    uy_.assign(n_, 0.0);
    const std::size_t chunk = (n_ + parts - 1) / parts;
    run_chunks(parts, [&](std::size_t c) {
      const std::size_t first = std::min(n_, c * chunk), last = std::min(n_, first + chunk);
      for (std::size_t k = first; k < last; ++k) robot(k, found[c].value);
    });
    contacts_ = 0;
    clearance_ = INFINITY;
    for (const auto& f : found) contacts_ += f.value.first, clearance_ = std::min(clearance_, f.value.second);
  }

  void advance() {
    for (std::size_t k = 0; k < n_; ++k) {  // p(k+1) = p + dt v(k), v(k+1) = v + dt u
      sx_[k] += kDt * svx_[k];
      sy_[k] += kDt * svy_[k];
      svx_[k] += kDt * ux_[k];
      svy_[k] += kDt * uy_[k];
    }
    std::swap(x_, sx_), std::swap(y_, sy_), std::swap(vx_, svx_), std::swap(vy_, svy_), std::swap(id_, sid_);
  }

  // positions back in the robots' own order
  std::vector<double> x() const { return unsorted(x_); }
  std::vector<double> y() const { return unsorted(y_); }
  std::pair<std::size_t, double> contacts_and_clearance() const { return {contacts_, clearance_}; }

 private:
  std::vector<double> unsorted(const std::vector<double>& v) const {
    std::vector<double> out(n_);
    for (std::size_t k = 0; k < n_; ++k) out[id_[k]] = v[k];
    return out;
  }

  // [lo, hi] of the values but the outermost n/1024 at each end, to within a cell: a histogram of
  // 4096 bins, again while its bins are wider than a cell
  std::pair<double, double> core(const std::vector<double>& v, double lo, double hi) const {
    constexpr std::size_t kBins = 4096;
    const std::size_t spare = n_ / 1024;
    std::vector<std::uint32_t> h(kBins);
    for (int pass = 0; pass < 4 && hi > lo; ++pass) {
      const double width = hi - lo, scale = kBins / width;
      std::fill(h.begin(), h.end(), 0u);
      for (std::size_t i = 0; i < n_; ++i) ++h[static_cast<std::size_t>(std::clamp((v[i] - lo) * scale, 0.0, kBins - 1.0))];
      std::size_t first = 0, last = kBins - 1, below = 0, above = 0;
      while (first < last && below + h[first] <= spare) below += h[first++];
      while (last > first && above + h[last] <= spare) above += h[last--];
      hi = std::min(hi, lo + static_cast<double>(last + 1) * width / kBins);
      lo += static_cast<double>(first) * width / kBins;
      if (width <= kBins * kRho) break;
    }
    return {lo, hi};
  }

  // a counting sort of the robots into ρ-cells, rows of cells contiguous; where a few far-flung
  // robots (a crowd's overlaps fling some off) leave the bounding box mostly empty, the cells cover
  // the box of all but the outermost and those are binned at its border (indices clamped)
  void sort_into_cells() {
    const auto [xmin, xmax] = std::minmax_element(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(n_));
    const auto [ymin, ymax] = std::minmax_element(y_.begin(), y_.begin() + static_cast<std::ptrdiff_t>(n_));
    double x0 = *xmin, x1 = *xmax, y0 = *ymin, y1 = *ymax;
    const auto cells = [](double w, double h) { return (std::floor(w / kRho) + 1) * (std::floor(h / kRho) + 1); };
    if (cells(x1 - x0, y1 - y0) > 2.0 * static_cast<double>(n_)) {
      std::tie(x0, x1) = core(x_, x0, x1);
      std::tie(y0, y1) = core(y_, y0, y1);
    }
    x0_ = x0, y0_ = y0;
    nx_ = static_cast<std::size_t>((x1 - x0) / kRho) + 1;
    const std::size_t ny = static_cast<std::size_t>((y1 - y0) / kRho) + 1;
    start_.assign(nx_ * ny + 1, 0);
    cell_.resize(n_);
    const double last_x = static_cast<double>(nx_ - 1), last_y = static_cast<double>(ny - 1);
    for (std::size_t i = 0; i < n_; ++i) {
      cell_[i] = static_cast<std::uint32_t>(static_cast<std::size_t>(std::clamp((x_[i] - x0_) / kRho, 0.0, last_x)) +
                                            nx_ * static_cast<std::size_t>(std::clamp((y_[i] - y0_) / kRho, 0.0, last_y)));
      ++start_[cell_[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    std::vector<std::uint32_t> at(start_.begin(), start_.end() - 1);
    // padded: a run's last lanes may read past the end (masked out)
    sx_.resize(n_ + B::size), sy_.resize(n_ + B::size), svx_.resize(n_ + B::size), svy_.resize(n_ + B::size);
    sid_.resize(n_), scell_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      const std::uint32_t k = at[cell_[i]]++;
      sx_[k] = x_[i], sy_[k] = y_[i], svx_[k] = vx_[i], svy_[k] = vy_[i], sid_[k] = id_[i], scell_[k] = cell_[i];
    }
  }

  // robot k's law and its collision check over its three runs of candidates, B::size lanes at a
  // time: a lane is in when it lies inside the run, within ρ and is not k itself
  void robot(std::size_t k, std::pair<std::size_t, double>& found) {
    const B xi(sx_[k]), yi(sy_[k]), vxi(svx_[k]), vyi(svy_[k]), kd(static_cast<double>(k));
    const B zero(0.0), one(1.0), inf(INFINITY), rho2(kRho * kRho), contact2(4 * kRadius * kRadius);
    const std::size_t cx = scell_[k] % nx_, cy = scell_[k] / nx_;
    const std::size_t rows = (start_.size() - 1) / nx_;
    B ax(0.0), ay(0.0), close(INFINITY), touch(0.0);
    for (std::size_t row = cy == 0 ? 0 : cy - 1; row <= std::min(rows - 1, cy + 1); ++row) {
      const std::size_t from = start_[row * nx_ + (cx == 0 ? 0 : cx - 1)];
      const std::size_t to = start_[row * nx_ + std::min(nx_ - 1, cx + 1) + 1];
      const B end(static_cast<double>(to));
      for (std::size_t j = from; j < to; j += B::size) {  // the arrays are padded by B::size
        const B dx = B::load_unaligned(&sx_[j]) - xi, dy = B::load_unaligned(&sy_[j]) - yi;
        const B d2 = dx * dx + dy * dy, m = iota_ + B(static_cast<double>(j));
        const auto in = (d2 < rho2) & (m != kd) & (m < end);
        const B r = xsimd::sqrt(xsimd::select(in, d2, one)), inv = one / (r * r * r);
        const B fx = kAlpha * (B::load_unaligned(&svx_[j]) - vxi) + kBeta * dx - kGamma * dx * inv;
        const B fy = kAlpha * (B::load_unaligned(&svy_[j]) - vyi) + kBeta * dy - kGamma * dy * inv;
        ax += xsimd::select(in, fx, zero);
        ay += xsimd::select(in, fy, zero);
        const auto pair = in & (m > kd);  // each pair once
        touch += xsimd::select(pair & (d2 < contact2), one, zero);
        close = xsimd::min(close, xsimd::select(pair, r - 2 * kRadius, inf));
      }
    }
    alignas(64) double lanes[B::size];
    close.store_aligned(lanes);
    for (const double c : lanes) found.second = std::min(found.second, c);
    found.first += static_cast<std::size_t>(xsimd::hadd(touch));
    ux_[k] = xsimd::hadd(ax);
    uy_[k] = xsimd::hadd(ay);
  }

  std::size_t n_, nx_ = 1, contacts_ = 0;
  double x0_ = 0, y0_ = 0, clearance_ = INFINITY;
  B iota_;  // 0, 1, …, B::size − 1
  std::vector<double> x_, y_, vx_, vy_, sx_, sy_, svx_, svy_, ux_, uy_;
  std::vector<std::uint32_t> id_, sid_, cell_, scell_, start_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  // robots and steps: 2,000,000 robot-steps at each size, and a 100,000-robot flock over 2 s, long
  // enough for the flock's own changes (some robots flung far, gathering) to weigh more than a run's
  // first step and its final observation
  std::vector<std::pair<std::size_t, std::int64_t>> runs{{1000, 0}, {10000, 0}, {100000, 0}, {100000, 200}};
  if (argc > 1) {
    runs.clear();
    for (int a = 1; a < argc; ++a) {  // N or N:steps
      char* end = nullptr;
      const auto n = static_cast<std::size_t>(std::strtoull(argv[a], &end, 10));
      runs.emplace_back(n, *end == ':' ? std::strtoll(end + 1, nullptr, 10) : 0);
    }
  }
  std::printf("%9s %7s %16s %16s %7s %14s %9s %9s   %s\n", "robots", "steps", "kernel ns/r-step", "swarmbox ns/r-s",
              "ratio", "max |dp| [m]", "set-up ms", "result ms", "kernel's last state: contacts, clearance [m]");
  for (const auto& [n, asked] : runs) {
    const std::int64_t steps = asked > 0 ? asked : std::max<std::int64_t>(20, static_cast<std::int64_t>(2'000'000 / n));
    // agreement: the first 20 steps of both from the same start
    constexpr std::int64_t kCheck = 20;
    const World check = flock(n, kCheck);
    Simulation reference(check);
    TightKernel kernel(reference.state());
    reference.run();
    for (std::int64_t k = 0; k < kCheck; ++k) kernel.step();
    double worst = 0;
    const std::vector<double> kx = kernel.x(), ky = kernel.y();
    for (std::size_t i = 0; i < n; ++i)
      worst = std::max({worst, std::abs(kx[i] - reference.state().x[i]), std::abs(ky[i] - reference.state().y[i])});

    // swarmbox's steps: network, law, collision monitor, components, metrics, Euler, the trajectory
    // thinned as a run records it
    // (set-up — copying the world, the initial states — and the summary at the end timed apart: the
    // kernel's set-up is not timed either)
    const World world = flock(n, steps);
    const auto time_kernel = [&] {
      TightKernel timed(Simulation(world).state());
      const auto t = std::chrono::steady_clock::now();
      for (std::int64_t k = 0; k < steps; ++k) timed.step();
      timed.evaluate();
      return std::pair{seconds_since(t), timed.contacts_and_clearance()};
    };
    struct Timed {
      double set_up, stepping, summary;
    };
    const auto time_swarmbox = [&] {
      Record record(world);
      RunOptions options;
      options.observers = {&record};
      auto t0 = std::chrono::steady_clock::now();
      Simulation sim(world);
      const double set_up = seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      sim.run(options);
      const double stepping = seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      sim.result();
      return Timed{set_up, stepping, seconds_since(t0)};
    };
    // alternated, kernel first and last, and the fastest of each kept: what ran before the kernel in
    // this process (which memory it freed, already backed) moved it by up to 10%, and a worker
    // preempted once in a 10,000-robot run (6 ms in all) moved swarmbox's by 40%
    constexpr int kRepeats = 5;
    auto last = time_kernel();
    double tight = last.first;
    Timed best{0, 1e300, 0};
    for (int r = 0; r < kRepeats; ++r) {
      const Timed t = time_swarmbox();
      if (t.stepping < best.stepping) best = t;
      last = time_kernel();
      tight = std::min(tight, last.first);
    }
    const double stepping = best.stepping, set_up = best.set_up, summary = best.summary;
    const auto after = last;

    const double robot_steps = static_cast<double>(n) * static_cast<double>(steps);
    std::printf("%9zu %7lld %16.1f %16.1f %7.2f %14.2e %9.1f %9.1f %5zu %6.3f\n", n, static_cast<long long>(steps),
                tight / robot_steps * 1e9, stepping / robot_steps * 1e9, stepping / tight, worst, set_up * 1e3,
                summary * 1e3, after.second.first, after.second.second);
  }
  return 0;
}

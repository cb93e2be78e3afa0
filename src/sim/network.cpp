#include "swarmbox/sim/network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/sim/union_find.hpp"

namespace swarmbox {

std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_within(std::span<const double> x, std::span<const double> y,
                                                                  double rho) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  SpatialGrid grid;
  grid.build(x, y, rho);
  grid.for_each_close_pair(rho, 1, [&](std::size_t, std::uint32_t i, std::uint32_t j, double, double, double) {
    pairs.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

Network::Network(const NetworkSpec& spec, std::size_t robots, std::uint64_t seed)
    : spec_(spec), robots_(robots), losses_(seed ^ 0x6c6f7373u) {
  if (spec_.type == NetworkSpec::Type::graph) set_from_adjacency();
  if (spec_.type == NetworkSpec::Type::complete) {
    if (spec_.dropout > 0.0)
      set_complete_rows();  // a lossy complete network is a graph whose links come and go
    else
      neighbors_.begin.assign(robots + 1, 0);
  }
  if (spec_.dropout > 0.0 && spec_.type != NetworkSpec::Type::radius) full_ = neighbors_;
}

void Network::set_complete_rows() {
  neighbors_ = {};
  neighbors_.begin.push_back(0);
  for (std::size_t i = 0; i < robots_; ++i) {
    for (std::size_t j = 0; j < robots_; ++j)
      if (j != i) neighbors_.index.push_back(static_cast<std::uint32_t>(j)), neighbors_.weight.push_back(1.0);
    neighbors_.begin.push_back(static_cast<std::uint32_t>(neighbors_.index.size()));
  }
}

void Network::lose_messages() {
  // one draw per link, rows in order: the same losses whatever the number of threads
  neighbors_.begin.assign(1, 0);
  neighbors_.index.clear();
  neighbors_.weight.clear();
  neighbors_.locality_order.clear();
  neighbors_.locality_begin.clear();
  neighbors_.locality_index.clear();
  for (std::size_t i = 0; i + 1 < full_.begin.size(); ++i) {
    for (std::uint32_t k = full_.begin[i]; k < full_.begin[i + 1]; ++k) {
      const double u = static_cast<double>(losses_() >> 11) * 0x1.0p-53;  // [0, 1), portable
      if (u < spec_.dropout) continue;
      neighbors_.index.push_back(full_.index[k]);
      neighbors_.weight.push_back(full_.weight.empty() ? 1.0 : full_.weight[k]);
    }
    neighbors_.begin.push_back(static_cast<std::uint32_t>(neighbors_.index.size()));
  }
}

void Network::set_from_adjacency() {
  // the graph's own rows: who each robot hears, ascending, with the weights
  neighbors_ = {};
  neighbors_.begin = spec_.heard_begin;
  neighbors_.index = spec_.heard;
  neighbors_.weight = spec_.heard_weight;
  if (neighbors_.begin.empty()) neighbors_.begin.assign(robots_ + 1, 0);
}

void Network::update(const State& s) {
  binned_from_ = &s;
  binned_step_ = s.step;
  if (spec_.type == NetworkSpec::Type::radius) {
    if (spec_.dropout > 0.0) {
      search_.find(s.x, s.y, spec_.rho, full_, true);
    } else {
      // the rows wait until someone asks (rows(), neighbors()); a walk needs only the grid
      search_.bin(s.x, s.y, spec_.rho);
      layout_.store(kBinned, std::memory_order_release);
    }
  }
  components_walked_.store(false, std::memory_order_release);
  if (spec_.dropout > 0.0) lose_messages();
}

void Network::lay_out(Layout wanted) const {
  if (layout_.load(std::memory_order_acquire) >= wanted) return;
  std::lock_guard lock(laying_out_);
  int now = layout_.load(std::memory_order_relaxed);
  if (now < kBySlot) search_.lay_out_rows(spec_.rho, neighbors_), now = kBySlot;
  if (now < wanted) rows_by_id(neighbors_), now = kById;
  layout_.store(now, std::memory_order_release);
}

const Neighbors& Network::rows() const {
  lay_out(kBySlot);
  return neighbors_;
}

const Neighbors& Network::neighbors() const {
  lay_out(kById);
  return neighbors_;
}

bool Network::walkable() const {
  return spec_.type == NetworkSpec::Type::radius && spec_.dropout == 0.0 && search_.walkable();
}

void Network::walk_impl(void* context, NeighborSearch::RowCallback row) const {
  // one walk at a time: the search's scratch is shared (a run's laws are called one after another)
  std::lock_guard lock(laying_out_);
  walked_components_ = search_.walk(context, row);
  components_walked_.store(true, std::memory_order_release);
}

void NeighborSearch::find_by_slot(std::span<const double> x, std::span<const double> y, double rho, Neighbors& out) {
  bin(x, y, rho);
  lay_out_rows(rho, out);
}

void NeighborSearch::bin(std::span<const double> x, std::span<const double> y, double rho) {
  if (!(rho > 0.0)) throw std::invalid_argument("neighbour radius must be > 0");
  grid_.build(x, y, rho);
}

void NeighborSearch::lay_out_rows(double rho, Neighbors& out) {
  // ρ-disc neighbours through the grid, in the grid's order (no sorting: the rows are built by
  // counting), then each robot's row filled from the pairs
  const auto id = grid_.order();
  const std::size_t n = id.size();
  // the pairs found on parallel workers, one list per part of the grid, joined in part order
  pairs_.resize(n >= kParallelFrom ? worker_threads() : 1);
  grid_.close_slot_pairs(rho, pairs_);
  // rows in the grid's cell order first (the pairs are slots of it: counting and filling touch
  // nearby memory), then the same rows by robot id
  std::vector<std::uint32_t>& sbegin = out.locality_begin;
  sbegin.assign(n + 1, 0);
  std::size_t count = 0;
  for (const auto& part : pairs_) {
    count += part.value.size();
    for (auto [a, b] : part.value) ++sbegin[a + 1], ++sbegin[b + 1];
  }
  for (std::size_t k = 0; k < n; ++k) sbegin[k + 1] += sbegin[k];
  out.locality_index.resize(2 * count);
  fill_.assign(sbegin.begin(), sbegin.end() - 1);
  for (const auto& part : pairs_)
    for (auto [a, b] : part.value) {
      out.locality_index[fill_[a]++] = b;
      out.locality_index[fill_[b]++] = a;
    }
  out.locality_order.assign(id.begin(), id.end());
  out.begin.clear();  // by id: not yet (rows_by_id)
  out.index.clear();
}

int NeighborSearch::walk(void* context, RowCallback row) {
  const std::size_t n = grid_.order().size();
  const std::size_t parts = grid_.part_count(n >= kParallelFrom ? worker_threads() : 1);
  walk_.resize(parts);
  parent_.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) parent_[k] = k;
  std::vector<std::uint32_t> part_end(parts);
  for (std::size_t p = 0; p < parts; ++p) part_end[p] = grid_.part_slots(p, parts).second;
  for (auto& w : walk_) w.value.between.clear(), w.value.joined = 0, w.value.contacts.clear(), w.value.closest = {};
  grid_.for_each_stencil(
      parts,
      [&](std::size_t part, std::uint32_t a, const std::pair<std::uint32_t, std::uint32_t>* ranges, int count) {
        WalkPart& w = walk_[part].value;
        StencilRow candidates;
        candidates.slot = a, candidates.count = count;
        std::size_t room = 0;
        for (int r = 0; r < count; ++r) candidates.ranges[r] = ranges[r], room += ranges[r].second - ranges[r].first;
        if (w.forward.size() < room + StencilRow::kSpare) w.forward.resize(2 * room + StencilRow::kSpare);
        const std::uint32_t found = row(context, candidates, w.forward.data());
        if (!radius_.empty() && !farther_than_closest(w, candidates.nearest_d2)) check_edges(w, a, w.forward.data(), found);
        // components: an edge inside this part is joined at once (its trees stay in its slots, so
        // parts never touch the same entry), one leaving it afterwards
        std::uint32_t root = found > 0 ? union_find_root(parent_, a) : a;
        // most edges join robots joined already, by an earlier robot's edge: those whose robot
        // hangs right under this tree's root are dropped first, without a branch (an edge leaving
        // the part is kept, and its robot's entry, another worker's, is not read)
        std::uint32_t* todo = w.forward.data();
        const std::uint32_t end = part_end[part];
        std::uint32_t kept = 0;
        for (std::uint32_t e = 0; e < found; ++e) {
          const std::uint32_t c = todo[e];
          todo[kept] = c;
          kept += c >= end || parent_[c < end ? c : a] != root;
        }
        for (std::uint32_t e = 0; e < kept; ++e) {
          const std::uint32_t c = todo[e];
          if (c >= end) {
            w.between.emplace_back(a, c);
            continue;
          }
          const std::uint32_t other = union_find_root(parent_, c);
          if (other == root) continue;
          ++w.joined;
          if (other < root)
            parent_[root] = other, root = other;
          else
            parent_[other] = root;
        }
      });
  int components = static_cast<int>(n);
  for (auto& w : walk_) {
    components -= w.value.joined;
    for (auto [a, b] : w.value.between) components -= union_find_join(parent_, a, b);
  }
  if (!radius_.empty()) {
    contacts_.contacts.clear();
    contacts_.closest = {};
    for (const auto& w : walk_) {
      contacts_.contacts.insert(contacts_.contacts.end(), w.value.contacts.begin(), w.value.contacts.end());
      contacts_.closest.meet(w.value.closest);
    }
    contacts_.exact = 2.0 * max_radius_ <= rho_ && contacts_.closest.clearance <= rho_ - 2.0 * max_radius_;
  }
  return components;
}

void NeighborSearch::check_contacts(std::vector<double> radius, double rho) {
  radius_ = std::move(radius);
  rho_ = rho;
  max_radius_ = radius_.empty() ? 0.0 : *std::max_element(radius_.begin(), radius_.end());
  const bool uniform = std::all_of(radius_.begin(), radius_.end(), [&](double r) { return r == max_radius_; });
  uniform_radius_ = uniform ? max_radius_ : -1.0;
  // a touching pair's d² lies below (2r)² (a hair more, for the rounding of √d² − r − r)
  touching2_ = 4.0 * max_radius_ * max_radius_ * (1.0 + 1e-9);
}

bool NeighborSearch::farther_than_closest(const WalkPart& w, double nearest_d2) const {
  // every edge at least this far is passed over by check_edges: equal radii, farther than the
  // closest pair so far and not touching (with a hair to spare, should the row's d² have been
  // rounded otherwise)
  constexpr double kSpare = 1.0 + 1e-9;
  return uniform_radius_ >= 0.0 && nearest_d2 > w.closest.d2 * kSpare && nearest_d2 >= touching2_ * kSpare;
}

void NeighborSearch::check_edges(WalkPart& w, std::uint32_t a, const std::uint32_t* forward,
                                 std::uint32_t found) const {
  // clearance = √d² − r_a − r_b, the radii in id order, as the collision monitor takes it; with
  // equal radii it grows with d², so a pair farther than the closest so far and not touching is
  // passed over without its square root
  const std::span<const double> x = grid_.sorted_x(), y = grid_.sorted_y();
  const std::span<const std::uint32_t> id = grid_.order();
  const double xa = x[a], ya = y[a];
  for (std::uint32_t e = 0; e < found; ++e) {
    const std::uint32_t c = forward[e];
    const double dx = x[c] - xa, dy = y[c] - ya, d2 = dx * dx + dy * dy;
    if (uniform_radius_ >= 0.0 && d2 > w.closest.d2 && d2 >= touching2_) continue;
    const std::uint32_t i = std::min(id[a], id[c]), j = std::max(id[a], id[c]);
    const double clearance = std::sqrt(d2) - radius_[i] - radius_[j];
    if (clearance < 0.0) w.contacts.push_back({i, j, clearance});
    w.closest.meet(clearance, d2, i, j);
  }
}

void rows_by_id(Neighbors& out) {
  const std::size_t n = out.locality_order.size();
  const std::vector<std::uint32_t>& id = out.locality_order;
  const std::vector<std::uint32_t>& sbegin = out.locality_begin;
  std::vector<std::uint32_t>& begin = out.begin;
  begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) begin[id[k] + 1] = sbegin[k + 1] - sbegin[k];
  for (std::size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
  const std::size_t entries = out.locality_index.size();
  out.index.resize(entries);
  out.weight.resize(entries, 1.0);  // every weight is 1: only new slots need writing
  parallel_for(n, [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) {
      std::uint32_t into = begin[id[k]];
      for (std::uint32_t e = sbegin[k]; e < sbegin[k + 1]; ++e) out.index[into++] = id[out.locality_index[e]];
    }
  }, kParallelLightFrom);
}

void NeighborSearch::find(std::span<const double> x, std::span<const double> y, double rho, Neighbors& out,
                          bool sorted) {
  find_by_slot(x, y, rho, out);
  rows_by_id(out);
  if (sorted) {
    sort_rows(out);
    // the rows by id no longer follow the cell-ordered ones
    out.locality_order.clear();
    out.locality_begin.clear();
    out.locality_index.clear();
  }
}

void SlotCopy::gather(const State& s, std::span<const std::uint32_t> order, bool positions) {
  static_assert(SlotState::kSlotPadding <= SpatialGrid::kCoordinatePadding, "the grid's copy pads a slot state's loads");
  const std::size_t n = order.size();
  stride_ = n + SlotState::kSlotPadding;
  const std::size_t arrays = positions ? 4 : 2;
  values_.resize(arrays * stride_);
  copied_positions_ = positions;
  for (std::size_t a = 0; a < arrays; ++a)  // the padding: read by a group's last loads, always masked out
    std::fill(values_.data() + a * stride_ + n, values_.data() + (a + 1) * stride_, 0.0);
  double* vx = values_.data();
  double* vy = vx + stride_;
  double* x = vy + stride_;  // with the positions only
  double* y = x + stride_;
  parallel_for(n, [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) {
      const std::uint32_t i = order[k];
      vx[k] = s.vx[i], vy[k] = s.vy[i];
    }
    if (positions)
      for (std::size_t k = first; k < last; ++k) {
        const std::uint32_t i = order[k];
        x[k] = s.x[i], y[k] = s.y[i];
      }
  }, kParallelLightFrom);
}

SlotState SlotCopy::state(double rho, const double* x, const double* y) const {
  SlotState p;
  p.vx = values_.data(), p.vy = p.vx + stride_;
  if (copied_positions_)
    p.x = p.vy + stride_, p.y = p.x + stride_;
  else
    p.x = x, p.y = y;
  p.rho2 = rho * rho;
  return p;
}

void LocalityCopy::gather(const State& s, std::span<const std::uint32_t> order) {
  packed_.resize(order.size());
  parallel_for(order.size(), [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) {
      const std::uint32_t id = order[k];
      packed_[k] = {s.x[id], s.y[id], s.vx[id], s.vy[id]};
    }
  }, kParallelLightFrom);
}

void sort_rows(Neighbors& rows) {
  for (std::size_t i = 0; i + 1 < rows.begin.size(); ++i)
    for (std::uint32_t a = rows.begin[i] + 1; a < rows.begin[i + 1]; ++a)
      for (std::uint32_t b = a; b > rows.begin[i] && rows.index[b - 1] > rows.index[b]; --b) {
        std::swap(rows.index[b - 1], rows.index[b]);
        std::swap(rows.weight[b - 1], rows.weight[b]);
      }
}

Neighbors neighbors(const State& state, double rho) {
  Neighbors out;
  NeighborSearch().find(state.x, state.y, rho, out, true);
  return out;
}

}  // namespace swarmbox

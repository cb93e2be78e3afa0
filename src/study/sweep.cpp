#include "swarmbox/study/sweep.hpp"

#include <charconv>
#include <sstream>

#include "swarmbox/io/trajectory_csv.hpp"

namespace swarmbox {

Sweep run_sweep(const std::string& world_file, const std::vector<Override>& overrides, const SweepSpec& spec,
                const std::function<void(std::size_t)>& on_variant) {
  Sweep sweep;
  sweep.spec = spec;
  for (std::size_t i = 0; i < spec.values.size(); ++i) {
    if (on_variant) on_variant(i);
    std::vector<Override> variant = overrides;
    variant.push_back({spec.key, spec.values[i]});
    SweepRow row;
    row.value = spec.values[i];
    const char* first = row.value.data();
    const auto parsed = std::from_chars(first, first + row.value.size(), row.x);
    if (parsed.ec != std::errc() || parsed.ptr != first + row.value.size()) {
      sweep.numeric = false;
      row.x = static_cast<double>(i);
    }
    row.world = load_world(world_file, variant);
    row.result = simulate(row.world);
    sweep.rows.push_back(std::move(row));
  }
  return sweep;
}

namespace {

void cell(std::string& out, double v) {
  out += ',';
  append_number(out, v);
}

void cell(std::string& out, const std::optional<double>& v) {
  out += ',';
  if (v) append_number(out, *v);
}

}  // namespace

std::string sweep_csv(const Sweep& sweep) {
  const bool consensus = !sweep.rows.empty() && sweep.rows[0].result.consensus.has_value();
  const bool navigation = !sweep.rows.empty() && sweep.rows[0].result.navigation.has_value();
  const bool flocking = !sweep.rows.empty() && sweep.rows[0].result.flocking.has_value();
  std::string out = "value,robots,collisions,min_clearance";
  if (consensus) out += ",lambda2,rate_continuous,rate_discrete,measured_rate,time_to_consensus,final_disagreement";
  if (navigation) out += ",final_distance,reached,time_reached";
  if (flocking) out += ",min_separation,cohesion_radius,final_components,max_components,final_velocity_disagreement";
  out += '\n';
  for (const SweepRow& row : sweep.rows) {
    const RunResult& r = row.result;
    out += row.value;
    out += ',' + std::to_string(row.world.robots.size()) + ',' + std::to_string(r.collisions.episodes);
    cell(out, r.collisions.min_clearance());
    if (const auto& c = r.consensus) {
      cell(out, c->graph.algebraic_connectivity);
      cell(out, c->predicted.rate_continuous);
      cell(out, c->predicted.rate_discrete);
      cell(out, c->measured_rate);
      cell(out, c->time_to_consensus);
      cell(out, c->final_disagreement);
    }
    if (const auto& n = r.navigation) {
      cell(out, n->max_final_distance());
      out += n->all_reached() ? ",true" : ",false";
      cell(out, n->time_all_reached());
    }
    if (const auto& f = r.flocking) {
      cell(out, f->min_separation);
      cell(out, f->cohesion_radius);
      out += ',' + std::to_string(f->final_components) + ',' + std::to_string(f->max_components);
      cell(out, f->final_velocity_disagreement);
    }
    out += '\n';
  }
  return out;
}

}  // namespace swarmbox

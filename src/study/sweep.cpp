#include "swarmbox/study/sweep.hpp"

#include <charconv>
#include <cmath>

#include "swarmbox/io/output_folder.hpp"
#include "swarmbox/io/outputs.hpp"
#include "swarmbox/io/summary_json.hpp"
#include "swarmbox/io/trajectory_csv.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

// The pieces of a list at its top-level commas (outside [], {}, () and quotes).
std::vector<std::string> split_top_level(const std::string& list, const std::string& what, const std::string& key) {
  std::vector<std::string> items;
  std::string current, closers;
  char quote = 0;
  for (char c : list) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{' || c == '(') {
      closers.push_back(c == '[' ? ']' : c == '{' ? '}' : ')');
    } else if (c == ']' || c == '}' || c == ')') {
      if (closers.empty() || closers.back() != c)
        throw WorldError(what, key, std::string("unbalanced '") + c + "' in the list of values");
      closers.pop_back();
    } else if (c == ',' && closers.empty()) {
      items.push_back(current);
      current.clear();
      continue;
    }
    current.push_back(c);
  }
  if (quote || !closers.empty()) throw WorldError(what, key, "an unclosed bracket or quote in the list of values");
  items.push_back(current);
  for (std::string& item : items) {
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    if (item.empty()) throw WorldError(what, key, "empty value in the list");
  }
  return items;
}

bool is_number(const std::string& text, double& value) {
  const char* first = text.data();
  const auto parsed = std::from_chars(first, first + text.size(), value);
  return parsed.ec == std::errc() && parsed.ptr == first + text.size() && std::isfinite(value);
}

void cell(std::string& out, double v) {
  out += ',';
  if (std::isfinite(v)) append_number(out, v);
}

void cell(std::string& out, const std::optional<double>& v) {
  out += ',';
  if (v && std::isfinite(*v)) append_number(out, *v);
}

// a CSV field: quoted when it holds a comma, a quote or a newline
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

SweepSpec parse_vary(const std::string& text, const std::string& labels) {
  const Override o = parse_override(text);
  SweepSpec spec{o.key, split_top_level(o.value, "--vary " + text, o.key), {}};
  if (!labels.empty()) {
    spec.labels = split_top_level(labels, "--labels " + labels, o.key);
    if (spec.labels.size() != spec.values.size())
      throw WorldError(
          "--labels " + labels, o.key,
          std::to_string(spec.labels.size()) + " labels for " + std::to_string(spec.values.size()) + " values");
  }
  return spec;
}

std::string variant_folder(std::size_t index, std::size_t count, const std::string& label) {
  const std::size_t digits = std::to_string(count > 0 ? count - 1 : 0).size();
  std::string name = std::to_string(index);
  name.insert(0, digits - std::min(digits, name.size()), '0');
  std::string safe;
  for (char c : label) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
    if (keep)
      safe.push_back(c);
    else if (!safe.empty() && safe.back() != '_')
      safe.push_back('_');
    if (safe.size() >= 48) break;
  }
  while (!safe.empty() && (safe.back() == '_' || safe.back() == '.')) safe.pop_back();
  return name + "_" + (safe.empty() ? std::string("value") : safe);
}

Sweep run_sweep(const std::string& world_file, const std::vector<Override>& overrides, const SweepSpec& spec,
                const fs::path& folder, const SweepOptions& options) {
  const CancelFlag cancel(options.cancel);
  Sweep sweep;
  sweep.spec = spec;
  for (std::size_t i = 0; i < spec.values.size(); ++i) {
    double x = 0.0;
    if (!is_number(spec.values[i], x)) sweep.numeric = false;
  }
  for (std::size_t i = 0; i < spec.values.size(); ++i) {
    cancel.check();
    if (options.on_variant) options.on_variant(i);
    std::vector<Override> variant = overrides;
    variant.push_back({spec.key, spec.values[i]});
    SweepRow row;
    row.value = spec.values[i];
    row.label = spec.labels.empty() ? spec.values[i] : spec.labels[i];
    row.folder = variant_folder(i, spec.values.size(), row.label);
    if (!sweep.numeric || !is_number(row.value, row.x)) row.x = static_cast<double>(i);
    Simulation sim = folder.empty() ? Simulation(load_world(world_file, variant))
                                    : Simulation(load_world(world_file, variant), options.outputs);
    RunOptions run;
    run.cancel = options.cancel;
    sim.run(run);
    if (!folder.empty()) {
      OutputTransaction into(folder / row.folder);
      sim.write_outputs(into, options.outputs, cancel);
    }
    row.world = sim.world();
    row.result = sim.result();
    sweep.rows.push_back(std::move(row));
  }
  return sweep;
}

std::string sweep_csv(const Sweep& sweep) {
  const bool consensus = !sweep.rows.empty() && sweep.rows[0].result.consensus.has_value();
  const bool navigation = !sweep.rows.empty() && sweep.rows[0].result.navigation.has_value();
  const bool flocking = !sweep.rows.empty() && sweep.rows[0].result.flocking.has_value();
  std::string out = "value,label,folder,robots,collisions,min_clearance";
  if (consensus)
    out +=
        ",lambda2,rate_continuous,rate_discrete,measured_rate,rate_comparable,blocked_at,time_to_consensus,"
        "final_disagreement";
  if (navigation) out += ",final_distance,reached,time_reached";
  if (flocking)
    out +=
        ",min_separation,min_separation_last_quarter,min_separation_final,packed_by_contact,cohesion_radius,"
        "final_components,max_components,final_velocity_disagreement";
  out += '\n';
  for (const SweepRow& row : sweep.rows) {
    const RunResult& r = row.result;
    out += csv_field(row.value) + ',' + csv_field(row.label) + ',' + csv_field(row.folder);
    out += ',' + std::to_string(row.world.robots.size()) + ',' + std::to_string(r.collisions.episodes);
    cell(out, r.collisions.min_clearance());
    if (const auto& c = r.consensus) {
      cell(out, c->graph.algebraic_connectivity);
      cell(out, c->predicted.rate_continuous);
      cell(out, c->predicted.rate_discrete);
      cell(out, c->measured_rate);
      out += c->rate_comparable() ? ",true" : ",false";
      cell(out, c->blocked ? std::optional<double>(c->blocked->distance) : std::nullopt);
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
      cell(out, f->min_separation_last_quarter);
      cell(out, f->min_separation_final);
      out += f->packed_since ? ",true" : ",false";
      cell(out, f->cohesion_radius);
      out += ',' + std::to_string(f->final_components) + ',' + std::to_string(f->max_components);
      cell(out, f->final_velocity_disagreement);
    }
    out += '\n';
  }
  return out;
}

Json sweep_json(const Sweep& sweep) {
  Json variants = Json::array();
  for (const SweepRow& row : sweep.rows) {
    Json v{{"value", row.value},
           {"label", row.label},
           {"folder", row.folder},
           {"robots", row.world.robots.size()},
           {"collisions", row.result.collisions.episodes}};
    if (row.result.consensus) v["consensus"] = consensus_json(*row.result.consensus);
    if (row.result.flocking) v["flocking"] = flocking_json(*row.result.flocking);
    variants.push_back(std::move(v));
  }
  return Json{{"sweep",
               {{"world", sweep.rows.empty() ? std::string() : sweep.rows[0].world.name},
                {"key", sweep.spec.key},
                {"axis", sweep.numeric ? "numeric" : "categorical"},
                {"variants", std::move(variants)}}}};
}

}  // namespace swarmbox

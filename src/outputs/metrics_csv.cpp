#include "swarmbox/outputs/metrics_csv.hpp"

#include <algorithm>
#include <cmath>

#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/run_result.hpp"

namespace swarmbox {
namespace {

// One column: its samples at increasing times.
struct SampledColumn {
  std::string name;
  const std::vector<double>* times;
  const std::vector<double>* values;
  std::size_t next = 0;
};

}  // namespace

std::string metrics_csv(const RunResult& result) {
  std::vector<SampledColumn> columns;
  if (const auto& c = result.consensus) columns.push_back({"disagreement", &c->times, &c->disagreement});
  if (const auto& f = result.flocking) {
    columns.push_back({"velocity_disagreement", &f->times, &f->velocity_disagreement});
    columns.push_back({"components", &f->times, &f->components});
    columns.push_back({"min_separation", &f->times, &f->separation});
  }
  for (const MetricSeries& m : result.metrics) columns.push_back({m.name, &m.times, &m.values});
  if (columns.empty()) return "";
  std::string out = "t";
  for (const SampledColumn& c : columns) out += "," + c.name;
  out += '\n';
  // a row per sampled time; every series samples the same steps, and a cell stays empty where one
  // did not (a series with a stride of its own)
  while (true) {
    double t = INFINITY;
    for (const SampledColumn& c : columns)
      if (c.next < c.times->size()) t = std::min(t, (*c.times)[c.next]);
    if (t == INFINITY) break;
    append_number(out, t);
    for (SampledColumn& c : columns) {
      out += ',';
      if (c.next < c.times->size() && (*c.times)[c.next] == t) append_number(out, (*c.values)[c.next++]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace swarmbox

#include "swarmbox/io/metrics_csv.hpp"

#include "swarmbox/io/trajectory_csv.hpp"

namespace swarmbox {

std::string metrics_csv(const RunResult& result) {
  std::string out;
  auto row = [&out](std::initializer_list<double> values) {
    bool first = true;
    for (double v : values) {
      if (!first) out += ',';
      first = false;
      append_number(out, v);
    }
    out += '\n';
  };
  if (const auto& c = result.consensus) {
    out = std::string(kConsensusMetricsHeader) + "\n";
    for (std::size_t k = 0; k < c->times.size(); ++k) row({c->times[k], c->disagreement[k]});
  } else if (const auto& f = result.flocking) {
    out = std::string(kFlockingMetricsHeader) + "\n";
    for (std::size_t k = 0; k < f->times.size(); ++k)
      row({f->times[k], f->velocity_disagreement[k], f->components[k], f->separation[k]});
  }
  return out;
}

}  // namespace swarmbox

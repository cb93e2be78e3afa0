#pragma once
// Quantities of the user's own. Register a function of (world, state) under a name, list the name
// under a world's `metrics:`, and every output carries it: a column of metrics.csv, a block of
// summary.json (final, min, max, mean, when the min and max were reached), outcome columns of a
// sweep, a panel of compare, a row of report.html.
//
//   swarmbox::register_metric("spread", [](const World&, const State& s) { return max_distance(s); });
//
// A Controller may report its own per-step quantities too (Controller::metrics).
#include <string>
#include <utility>
#include <vector>

#include "swarmbox/world.hpp"

namespace swarmbox {

/// Named values at one step, in a stable order.
using MetricValues = std::vector<std::pair<std::string, double>>;

/// Makes `name` a metric for world files. Refused (std::invalid_argument): a name registered
/// already (unregister it first), a name that is not an identifier, an empty function. Thread-safe;
/// inside a PluginLoad the error is collected like a controller's.
void register_metric(const std::string& name, MetricFunction metric);
/// Removes a registered metric; false when it was not registered.
bool unregister_metric(const std::string& name);
/// The registered metric names, sorted.
std::vector<std::string> registered_metrics();
/// The metric registered under `name`, or an empty function.
MetricFunction find_metric(const std::string& name);
/// metrics.csv's own columns (t, disagreement, ...): names no metric may take, registered or a
/// law's own (Controller::metrics).
const std::vector<std::string>& builtin_metric_columns();

}  // namespace swarmbox

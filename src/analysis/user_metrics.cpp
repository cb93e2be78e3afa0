#include "swarmbox/analysis/user_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "swarmbox/controller.hpp"
#include "swarmbox/metric.hpp"

namespace swarmbox {
namespace {

std::string at_step(const std::string& name, const State& s) {
  std::ostringstream out;
  out << "metric '" << name << "' at step " << s.step << " (t = " << s.time << " s)";
  return out.str();
}

MetricSeries series(const std::string& name, const char* source) {
  MetricSeries m;
  m.name = name;
  m.source = source;
  return m;
}

}  // namespace

MetricsTracker::MetricsTracker(const World& world, std::int64_t stride) : world_(world), stride_(stride) {
  for (const WorldMetric& m : world.metrics) series_.push_back(series(m.name, "world"));
  controller_first_ = series_.size();
}

void MetricsTracker::record(MetricSeries& m, double value, const State& s, bool sample) {
  if (!std::isfinite(value)) {
    std::ostringstream what;
    what << at_step(m.name, s) << " is " << value << ": a metric must be a finite number";
    throw std::runtime_error(what.str());
  }
  if (m.steps == 0 || value < m.min) m.min = value, m.time_of_min = s.time;
  if (m.steps == 0 || value > m.max) m.max = value, m.time_of_max = s.time;
  m.mean += (value - m.mean) / static_cast<double>(m.steps + 1);  // running mean: no overflow on long runs
  m.final = value;
  ++m.steps;
  if (sample) {
    m.times.push_back(s.time);
    m.values.push_back(value);
  }
}

void MetricsTracker::observe(const State& s, Controller* controller) {
  const bool sample = s.step % stride_ == 0 || s.step == world_.time.steps;
  for (std::size_t k = 0; k < world_.metrics.size(); ++k) {
    double value = 0.0;
    try {
      value = world_.metrics[k].function(world_, s);
    } catch (const std::exception& e) {
      throw std::runtime_error(at_step(series_[k].name, s) + " failed: " + e.what());
    }
    record(series_[k], value, s, sample);
  }
  if (!controller) return;
  const MetricValues values = controller->metrics(world_, s);
  if (!controller_reported_) {
    // what it declared is what a study made its columns: reported otherwise, they would be blank
    if (const std::vector<std::string> declared = controller->metric_names(); !declared.empty()) {
      bool same = values.size() == declared.size();
      for (std::size_t k = 0; same && k < declared.size(); ++k) same = values[k].first == declared[k];
      if (!same) {
        std::ostringstream what;
        what << "the controller declared the metrics";
        for (const std::string& name : declared) what << " " << name;
        what << " (metric_names) but reported";
        for (const auto& v : values) what << " " << v.first;
        if (values.empty()) what << " none";
        what << " at step " << s.step << ": report what it declares";
        throw std::runtime_error(what.str());
      }
    }
    if (values.empty()) return;
    for (const auto& [name, value] : values) {
      const auto& builtin = builtin_metric_columns();
      if (std::find(builtin.begin(), builtin.end(), name) != builtin.end())
        throw std::runtime_error("the controller reports metric '" + name +
                                 "', a name metrics.csv gives its own column: rename it");
      for (const MetricSeries& other : series_)
        if (other.name == name)
          throw std::runtime_error("the controller reports metric '" + name + "', which " +
                                   (other.source == "world" ? "the world lists too" : "it reports twice") +
                                   ": give each quantity one name");
      series_.push_back(series(name, "controller"));
    }
    controller_reported_ = true;
  }
  const std::size_t expected = series_.size() - controller_first_;
  bool same = values.size() == expected;
  for (std::size_t k = 0; same && k < expected; ++k) same = values[k].first == series_[controller_first_ + k].name;
  if (!same) {
    std::ostringstream what;
    what << "the controller's metrics changed at step " << s.step << ": it reported";
    for (std::size_t k = controller_first_; k < series_.size(); ++k) what << " " << series_[k].name;
    what << " before, and now";
    for (const auto& v : values) what << " " << v.first;
    what << " (report the same names every step)";
    throw std::runtime_error(what.str());
  }
  for (std::size_t k = 0; k < expected; ++k) record(series_[controller_first_ + k], values[k].second, s, sample);
}

}  // namespace swarmbox

// The names world files may give `controller.type` beyond the built-in ones, `metrics:` entries and
// `analysis:` entries.
#include <atomic>

#include "named_registry.hpp"
#include "swarmbox/controller.hpp"
#include "swarmbox/analysis/analysis.hpp"
#include "swarmbox/metric.hpp"

namespace swarmbox {
namespace {

thread_local PluginLoad* t_loading = nullptr;
std::atomic<const char*> g_running{nullptr};

NamedRegistry<ControllerFactory>& controllers() {
  static NamedRegistry<ControllerFactory> r("controller", {"potential_field", "consensus", "flocking", "none"});
  return r;  // constructed on first use, so registration from static initializers works
}

NamedRegistry<MetricFunction>& metrics() {
  static NamedRegistry<MetricFunction> r("metric", builtin_metric_columns());
  return r;
}

NamedRegistry<AnalysisFactory>& analyses() {
  static NamedRegistry<AnalysisFactory> r("analysis", {"consensus", "flocking", "navigation", "arrival", "formation", "metrics", "expectations", "none"});
  return r;
}

}  // namespace

void register_collecting(const std::function<void(const std::string& origin)>& add) {
  if (PluginLoad* loading = t_loading) {
    try {
      add(loading->library());
    } catch (const std::exception& e) {
      loading->add_error(e.what());
    }
    return;
  }
  add("");
}

void register_controller(const std::string& name, ControllerFactory factory) {
  register_collecting([&](const std::string& origin) { controllers().add(name, std::move(factory), origin); });
}

std::string controller_origin(const std::string& name) {
  return controllers().origin(name);
}

PluginLoad::PluginLoad(std::string library) : library_(std::move(library)), previous_(t_loading) {
  t_loading = this;
}

PluginLoad::~PluginLoad() {
  t_loading = previous_;
}

const PluginLoad* loading_plugin() {
  return t_loading;
}

const char* running_controller() {
  const char* running = g_running.load(std::memory_order_relaxed);
  return running ? running : "";
}

RunningController::RunningController(const char* description)
    : previous_(g_running.exchange(description, std::memory_order_relaxed)) {}

RunningController::~RunningController() {
  g_running.store(previous_, std::memory_order_relaxed);
}

bool unregister_controller(const std::string& name) {
  return controllers().remove(name);
}

std::vector<std::string> registered_controllers() {
  return controllers().names();
}

ControllerFactory find_controller(const std::string& name) {
  return controllers().find(name);
}

void register_metric(const std::string& name, MetricFunction metric) {
  register_collecting([&](const std::string& origin) { metrics().add(name, std::move(metric), origin); });
}

bool unregister_metric(const std::string& name) {
  return metrics().remove(name);
}

std::vector<std::string> registered_metrics() {
  return metrics().names();
}

MetricFunction find_metric(const std::string& name) {
  return metrics().find(name);
}

const std::vector<std::string>& builtin_metric_columns() {
  static const std::vector<std::string> columns{"t", "disagreement", "velocity_disagreement", "components",
                                                "min_separation"};
  return columns;
}

void register_analysis(const std::string& name, AnalysisFactory factory) {
  register_collecting([&](const std::string& origin) { analyses().add(name, std::move(factory), origin); });
}

bool unregister_analysis(const std::string& name) {
  return analyses().remove(name);
}

std::vector<std::string> registered_analyses() {
  return analyses().names();
}

AnalysisFactory find_registered_analysis(const std::string& name) {
  return analyses().find(name);
}

}  // namespace swarmbox

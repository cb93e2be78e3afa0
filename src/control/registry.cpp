// The names world files may give `controller.type` beyond the built-in ones.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <map>
#include <mutex>
#include <stdexcept>

#include "swarmbox/controller.hpp"

namespace swarmbox {
namespace {

struct Entry {
  ControllerFactory factory;
  std::string origin;  // the plugin library that registered it; "" for the program itself
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, Entry> factories;
};

thread_local PluginLoad* t_loading = nullptr;
std::atomic<const char*> g_running{nullptr};

std::string who(const std::string& origin) {
  return origin.empty() ? std::string("the program itself") : origin;
}

Registry& registry() {
  static Registry r;  // constructed on first use, so registration from static initializers works
  return r;
}

bool is_identifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace

namespace {

void add_controller(const std::string& name, ControllerFactory factory, const std::string& origin) {
  if (!is_identifier(name))
    throw std::invalid_argument("controller name '" + name + "' must be an identifier (letters, digits, _)");
  for (const char* builtin : {"potential_field", "consensus", "flocking", "none"})
    if (name == builtin) throw std::invalid_argument("controller name '" + name + "' is built in");
  if (!factory) throw std::invalid_argument("register_controller('" + name + "'): the factory is empty");
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto [at, fresh] = r.factories.try_emplace(name, Entry{std::move(factory), origin});
  if (!fresh)
    throw std::invalid_argument("controller '" + name + "' is registered twice: by " + who(at->second.origin) +
                                " and by " + who(origin) + " (rename one)");
}

}  // namespace

void register_controller(const std::string& name, ControllerFactory factory) {
  if (PluginLoad* loading = t_loading) {
    try {
      add_controller(name, std::move(factory), loading->library());
    } catch (const std::exception& e) {
      loading->add_error(e.what());
    }
    return;
  }
  add_controller(name, std::move(factory), "");
}

std::string controller_origin(const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = r.factories.find(name);
  return it == r.factories.end() ? std::string() : it->second.origin;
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
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  return r.factories.erase(name) > 0;
}

std::vector<std::string> registered_controllers() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& entry : r.factories) names.push_back(entry.first);
  return names;
}

ControllerFactory find_controller(const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = r.factories.find(name);
  return it == r.factories.end() ? ControllerFactory{} : it->second.factory;
}

}  // namespace swarmbox

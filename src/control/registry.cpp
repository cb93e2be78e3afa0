// The names world files may give `controller.type` beyond the built-in ones.
#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>
#include <stdexcept>

#include "swarmbox/controller.hpp"

namespace swarmbox {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, ControllerFactory> factories;
};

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

void register_controller(const std::string& name, ControllerFactory factory) {
  if (!is_identifier(name))
    throw std::invalid_argument("controller name '" + name + "' must be an identifier (letters, digits, _)");
  for (const char* builtin : {"potential_field", "consensus", "flocking", "none"})
    if (name == builtin) throw std::invalid_argument("controller name '" + name + "' is built in");
  if (!factory) throw std::invalid_argument("register_controller('" + name + "'): the factory is empty");
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.factories[name] = std::move(factory);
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
  return it == r.factories.end() ? ControllerFactory{} : it->second;
}

}  // namespace swarmbox

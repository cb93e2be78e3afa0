#pragma once
// A name → value table shared by the program and its plugins (controller types, metrics): names
// are identifiers, registered once, remembered with who registered them. Thread-safe, and usable
// from static initializers (construct it in a function-local static).
#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmbox {

template <class Value>
class NamedRegistry {
 public:
  static constexpr std::size_t kLongestName = 64;
  /// `what` names an entry in messages: "controller", "metric".
  NamedRegistry(const char* what, std::vector<std::string> reserved) : what_(what), reserved_(std::move(reserved)) {}

  void add(const std::string& name, Value value, const std::string& origin) {
    const bool identifier = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                            std::all_of(name.begin(), name.end(), [](char c) {
                              return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                            });
    if (!identifier)
      throw std::invalid_argument(what_ + " name '" + name.substr(0, 64) + (name.size() > 64 ? "…" : "") +
                                  "' must be an identifier (letters, digits, _)");
    if (name.size() > kLongestName)  // it heads columns, legends and summaries: a name, not a text
      throw std::invalid_argument(what_ + " name '" + name.substr(0, 20) + "…' is " + std::to_string(name.size()) +
                                  " characters long: at most " + std::to_string(kLongestName));
    if (std::find(reserved_.begin(), reserved_.end(), name) != reserved_.end())
      throw std::invalid_argument(what_ + " name '" + name + "' is built in");
    if (!value) throw std::invalid_argument("register_" + what_ + "('" + name + "'): the function is empty");
    std::lock_guard lock(mutex_);
    const auto [at, fresh] = entries_.try_emplace(name, Entry{std::move(value), origin});
    if (!fresh)
      throw std::invalid_argument(what_ + " '" + name + "' is registered twice: by " + who(at->second.origin) +
                                  " and by " + who(origin) + " (rename one)");
  }
  bool remove(const std::string& name) {
    std::lock_guard lock(mutex_);
    return entries_.erase(name) > 0;
  }
  std::vector<std::string> names() const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (const auto& entry : entries_) out.push_back(entry.first);
    return out;
  }
  Value find(const std::string& name) const {
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(name);
    return it == entries_.end() ? Value{} : it->second.value;
  }
  /// The plugin library that registered `name`; "" for the program itself (or not registered).
  std::string origin(const std::string& name) const {
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(name);
    return it == entries_.end() ? std::string() : it->second.origin;
  }

 private:
  struct Entry {
    Value value;
    std::string origin;
  };
  static std::string who(const std::string& origin) { return origin.empty() ? "the program itself" : origin; }
  std::string what_;
  std::vector<std::string> reserved_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

/// Registers through `add(origin)`: inside a PluginLoad on this thread under the library's name,
/// with a refusal collected there (a throw from a static initializer would end the process);
/// otherwise as the program's, a refusal thrown.
void register_collecting(const std::function<void(const std::string& origin)>& add);

}  // namespace swarmbox

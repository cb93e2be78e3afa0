#pragma once
// The keys of a user controller's `controller:` block, read with typed getters. Every getter's
// error is a WorldError naming the file, line, column and key, like any other world error; keys
// the controller never asks for are refused once its factory returns, with the nearest known key
// suggested.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/vec2.hpp"

namespace swarmbox {

class ControllerParams {
 public:
  /// The controller's type, as the world file names it.
  const std::string& type() const;

  /// Whether the key is present (asking counts as knowing it).
  bool has(const std::string& key) const;
  /// A finite number; the first form requires the key, the second falls back when it is absent.
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  std::int64_t integer(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t fallback) const;
  /// A point [x, y].
  Vec2 point(const std::string& key) const;
  Vec2 point(const std::string& key, Vec2 fallback) const;
  /// A list of finite numbers, e.g. one gain per robot.
  std::vector<double> numbers(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of the given words; a near miss is suggested.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback) const;
  bool flag(const std::string& key, bool fallback) const;

  /// Throws a WorldError located at the key (or at the block when the key is absent): for checks
  /// of the controller's own, e.g. params.fail("gain", "must be > 0").
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  /// Refuses the keys nobody asked for (the loader calls it after the factory).
  void finish() const;

  struct Impl;
  explicit ControllerParams(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace swarmbox

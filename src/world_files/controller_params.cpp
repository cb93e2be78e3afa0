#include "swarmbox/controller_params.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "controller_params_impl.hpp"
#include "number_expression.hpp"

namespace swarmbox {

ControllerParams controller_params(const YamlSource& source, const YAML::Node& node, const std::string& path,
                                   const std::string& type) {
  // the node is a handle that keeps its document alive (a clone would lose the line numbers); the
  // loader has applied every --set before reading, so nothing edits the tree afterwards
  return ControllerParams(std::make_shared<ControllerParams::Impl>(source, node, path, type));
}

namespace {

// a plain scalar as the type it reads as; quoted ones stay text
Json scalar_json(const YAML::Node& node) {
  if (node.Tag() == "!") return node.Scalar();
  long long i = 0;
  double d = 0.0;
  bool b = false;
  if (YAML::convert<long long>::decode(node, i)) return i;
  if (YAML::convert<double>::decode(node, d)) return std::isfinite(d) ? Json(d) : Json(node.Scalar());
  if (YAML::convert<bool>::decode(node, b)) return b;
  // arithmetic such as pi/4 is the number the controller reads
  if (const NumberExpression e = evaluate_number_expression(node.Scalar()); e.ok && std::isfinite(e.value))
    return e.value;
  return node.Scalar();
}

Json node_json(const YAML::Node& node) {
  if (node.IsNull()) return nullptr;
  if (node.IsScalar()) return scalar_json(node);
  Json j = node.IsSequence() ? Json::array() : Json::object();
  for (const auto& entry : node) {
    if (node.IsSequence())
      j.push_back(node_json(entry));
    else
      j[entry.first.Scalar()] = node_json(entry.second);
  }
  return j;
}

}  // namespace

Json params_json(const ControllerParams& params) {
  return node_json(params.impl().reader.node());
}

const std::string& ControllerParams::type() const {
  return impl_->type;
}

bool ControllerParams::has(const std::string& key) const {
  impl_->reader.optional(key);
  return impl_->reader.has(key);
}

namespace {

// the value at key, or an undefined node; either way the key becomes known
YAML::Node lookup(ControllerParams::Impl& impl, const std::string& key) {
  return impl.reader.optional(key);
}

YAML::Node required(ControllerParams::Impl& impl, const std::string& key) {
  return impl.reader.required(key);
}

}  // namespace

double ControllerParams::number(const std::string& key) const {
  return read_finite(impl_->source, required(*impl_, key), impl_->reader.path_of(key));
}

double ControllerParams::number(const std::string& key, double fallback) const {
  const YAML::Node node = lookup(*impl_, key);
  return node.IsDefined() ? read_finite(impl_->source, node, impl_->reader.path_of(key)) : fallback;
}

std::int64_t ControllerParams::integer(const std::string& key) const {
  return read_integer(impl_->source, required(*impl_, key), impl_->reader.path_of(key));
}

std::int64_t ControllerParams::integer(const std::string& key, std::int64_t fallback) const {
  const YAML::Node node = lookup(*impl_, key);
  return node.IsDefined() ? read_integer(impl_->source, node, impl_->reader.path_of(key)) : fallback;
}

Vec2 ControllerParams::point(const std::string& key) const {
  return read_vec2(impl_->source, required(*impl_, key), impl_->reader.path_of(key));
}

Vec2 ControllerParams::point(const std::string& key, Vec2 fallback) const {
  const YAML::Node node = lookup(*impl_, key);
  return node.IsDefined() ? read_vec2(impl_->source, node, impl_->reader.path_of(key)) : fallback;
}

std::vector<double> ControllerParams::numbers(const std::string& key) const {
  const YAML::Node node = required(*impl_, key);
  const std::string path = impl_->reader.path_of(key);
  if (!node.IsSequence()) impl_->source.fail(node, path, "must be a list of numbers, got " + describe(node));
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i)
    values.push_back(read_finite(impl_->source, node[i], index_path(path, i)));
  return values;
}

std::string ControllerParams::text(const std::string& key) const {
  return read_string(impl_->source, required(*impl_, key), impl_->reader.path_of(key));
}

std::string ControllerParams::text(const std::string& key, const std::string& fallback) const {
  const YAML::Node node = lookup(*impl_, key);
  return node.IsDefined() ? read_string(impl_->source, node, impl_->reader.path_of(key)) : fallback;
}

std::string ControllerParams::choice(const std::string& key, const std::vector<std::string>& choices) const {
  return read_choice(impl_->source, required(*impl_, key), impl_->reader.path_of(key), choices);
}

std::string ControllerParams::choice(const std::string& key, const std::vector<std::string>& choices,
                                     const std::string& fallback) const {
  const YAML::Node node = lookup(*impl_, key);
  return node.IsDefined() ? read_choice(impl_->source, node, impl_->reader.path_of(key), choices) : fallback;
}

bool ControllerParams::flag(const std::string& key, bool fallback) const {
  const YAML::Node node = lookup(*impl_, key);
  return node.IsDefined() ? read_bool(impl_->source, node, impl_->reader.path_of(key)) : fallback;
}

void ControllerParams::fail(const std::string& key, const std::string& problem) const {
  const YAML::Node node = lookup(*impl_, key);
  impl_->source.fail(node.IsDefined() ? node : impl_->reader.node(), impl_->reader.path_of(key), problem);
}

void ControllerParams::finish() const {
  impl_->reader.finish();
}

}  // namespace swarmbox

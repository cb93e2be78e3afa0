#include "convert.hpp"

#include <nlohmann/json.hpp>

#include <pybind11/numpy.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "swarmbox/render/pictures.hpp"
#include "swarmbox/sim/pairs.hpp"

namespace swarmbox::python {

// A string as a YAML scalar that reads back as exactly that string: a plain word where YAML reads
// it so (`euler`, as --set physics=euler writes it: the same bytes in study.json), else in JSON's
// quoting, which is YAML's double-quoted style ("run #1" keeps its '#1', "leader: A" is no mapping,
// "2" and "true" stay strings)
std::string quoted(const std::string& text) {
  auto word_char = [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == ' '; };
  std::string lower;
  for (unsigned char c : text) lower += static_cast<char>(std::tolower(c));
  static const char* const special[] = {"true", "false", "yes", "no", "on", "off", "y", "n", "null",
                                        "pi", "inf", "infinity", "nan"};  // read as booleans, null, numbers
  bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_') &&
               text.back() != ' ' && std::all_of(text.begin(), text.end(), word_char) &&
               lower.rfind("pi", 0) != 0;  // `pi`, `pi/4`, `pi - 1`: number expressions
  for (const char* word : special) plain = plain && lower != word;
  return plain ? text : nlohmann::json(text).dump();
}

// The value as YAML text that reads back as that value: Python values are never re-parsed as YAML
// (sb.Yaml is the one way to hand over YAML text)
std::string yaml_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value))
    return py::hasattr(value, "__swarmbox_yaml__") ? value.cast<std::string>() : quoted(value.cast<std::string>());
  if (value.is_none()) return "null";
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    std::string text = "{";
    for (const auto& [k, v] : value.cast<py::dict>())
      text += (text.size() > 1 ? ", " : "") + quoted(py::str(k).cast<std::string>()) + ": " + yaml_text(v);
    return text + "}";
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) || py::hasattr(value, "tolist")) {
    const py::object items =
        py::hasattr(value, "tolist") ? value.attr("tolist")() : py::reinterpret_borrow<py::object>(value);
    if (!py::isinstance<py::list>(items) && !py::isinstance<py::tuple>(items)) return yaml_text(items);
    std::string text = "[";
    for (const auto& item : items) text += (text.size() > 1 ? ", " : "") + yaml_text(item);
    return text + "]";
  }
  return py::str(value).cast<std::string>();  // ints, and numpy's scalar types
}

py::object to_python(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case Json::value_t::number_float:
      return py::float_(j.get<double>());
    case Json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case Json::value_t::array: {
      py::list list;
      for (const Json& item : j) list.append(to_python(item));
      return list;
    }
    case Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    default:
      return py::none();
  }
}

std::vector<Override> overrides_from(const py::object& set) {
  std::vector<Override> overrides;
  if (set.is_none()) return overrides;
  if (!py::isinstance<py::dict>(set))
    throw py::type_error("set= must be a dict of {key: value}, e.g. {\"physics\": \"euler\"}");
  for (const auto& [key, value] : set.cast<py::dict>())
    overrides.push_back({py::str(key).cast<std::string>(), yaml_text(value)});
  return overrides;
}

OutputOptions output_options(const py::dict& kwargs, OutputOptions o) {
  std::string size_text;             // read once the dpi is known: inches make pixels at it
  std::string context = "notebook";  // folds into the font scale, as --context does
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key).cast<std::string>();
    if (name == "every")
      o.every = value.cast<std::int64_t>();
    else if (name == "format") {
      // "csv", "hdf5", "csv,hdf5" or a list of those names
      std::string formats;
      if (py::isinstance<py::str>(value)) {
        formats = value.cast<std::string>();
      } else {
        for (const auto& f : value.cast<py::list>()) formats += (formats.empty() ? "" : ",") + f.cast<std::string>();
      }
      set_trajectory_formats(o, formats);
    } else if (name == "plots")
      o.plots = value.cast<bool>();
    else if (name == "frames")
      o.frames = value.cast<bool>();
    else if (name == "video")
      o.video = value.cast<bool>();
    else if (name == "fps")
      o.fps = value.cast<double>();
    else if (name == "speed")
      o.speed = value.cast<double>();
    else if (name == "svg")
      o.svg = value.cast<bool>();
    else if (name == "pdf")
      o.pdf = value.cast<bool>();
    else if (name == "unwrap_angles")
      o.unwrap_angles = value.cast<bool>();
    else if (name == "dpi")
      o.dpi = value.cast<double>();
    else if (name == "font_scale")
      o.font_scale = value.cast<double>();
    else if (name == "context")
      context = value.cast<std::string>();
    else if (name == "size") {
      if (py::isinstance<py::str>(value)) {
        size_text = value.cast<std::string>();
      } else {
        const auto size = value.cast<std::pair<int, int>>();
        o.width = size.first;
        o.height = size.second;
      }
    } else {
      throw py::type_error("unknown output option '" + name +
                           "' (every, format, plots, frames, video, fps, speed, size, dpi, font_scale, context, svg, pdf, unwrap_angles)");
    }
  }
  if (!size_text.empty()) std::tie(o.width, o.height) = parse_size(size_text, o.dpi);
  o.font_scale *= context_scale(context);
  if (o.plots) figure_scale(o);  // a size too small for its text at that dpi: refused now, not after the run
  return o;
}

void read_controls(const py::handle& value, std::size_t n, Controls& u) {
  const auto a = py::array_t<double, py::array::forcecast>::ensure(value);
  if (!a) throw py::value_error("controls must be an (N, 2) array of numbers");
  if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(n) || a.shape(1) != 2) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
    throw py::value_error("controls have shape " + shape + (a.ndim() == 1 ? ",)" : ")") + "; the world has " +
                          std::to_string(n) + " robots: expected (" + std::to_string(n) + ", 2)");
  }
  const auto r = a.unchecked<2>();
  u.ux.resize(n);
  u.uy.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    u.ux[i] = r(static_cast<py::ssize_t>(i), 0);
    u.uy[i] = r(static_cast<py::ssize_t>(i), 1);
  }
}

py::tuple pairs_to_numpy(std::unique_ptr<NeighborPairs> found, bool distances) {
  NeighborPairs* raw = found.release();
  const py::capsule owner(raw, [](void* p) { delete static_cast<NeighborPairs*>(p); });
  const auto n = static_cast<py::ssize_t>(raw->size());
  // a zero-size array still needs a pointer: an empty vector's may be null
  static std::int64_t no_index = 0;
  static double no_distance = 0.0;
  std::int64_t* i = n > 0 ? raw->i.data() : &no_index;
  std::int64_t* j = n > 0 ? raw->j.data() : &no_index;
  py::array_t<std::int64_t> ia(n, i, owner), ja(n, j, owner);
  if (!distances) return py::make_tuple(ia, ja);
  return py::make_tuple(ia, ja, py::array_t<double>(n, n > 0 ? raw->distance.data() : &no_distance, owner));
}

}  // namespace swarmbox::python

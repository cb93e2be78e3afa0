#include "swarmbox/render/svg.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "rectangle_raster.hpp"
#include "swarmbox/render/image.hpp"

namespace swarmbox {
namespace {

// Fixed decimals, trailing zeros dropped, never "-0": the same number always gives the same text,
// whatever the locale.
std::string number(double v, int decimals = 2) {
  std::array<char, 64> buffer{};
  const auto [end, error] =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::fixed, decimals);
  if (error != std::errc()) return "0";
  std::string s(buffer.data(), end);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string hex(Color c) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s = "#";
  for (std::uint8_t v : {c.r, c.g, c.b}) {
    s += kDigits[v >> 4];
    s += kDigits[v & 15];
  }
  return s;
}

std::string fill(Color c) {
  std::string s = " fill=\"" + hex(c) + "\"";
  if (c.a != 255) s += " fill-opacity=\"" + number(c.a / 255.0, 3) + "\"";
  return s;
}

std::string stroke(Color c, double width) {
  std::string s = " fill=\"none\" stroke=\"" + hex(c) + "\" stroke-width=\"" + number(width) + "\"";
  if (c.a != 255) s += " stroke-opacity=\"" + number(c.a / 255.0, 3) + "\"";
  return s;
}

std::string attribute(const char* name, double v) {
  return std::string(" ") + name + "=\"" + number(v) + "\"";
}

std::string points(const std::vector<Vec2>& ps) {
  std::string s = " points=\"";
  for (std::size_t i = 0; i < ps.size(); ++i) s += (i ? " " : "") + number(ps[i].x) + "," + number(ps[i].y);
  return s + "\"";
}

std::string xml_text(const std::string& text) {
  std::string s;
  for (char c : text) {
    switch (c) {
      case '&':
        s += "&amp;";
        break;
      case '<':
        s += "&lt;";
        break;
      case '>':
        s += "&gt;";
        break;
      case '"':
        s += "&quot;";
        break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') s += c;
    }
  }
  return s;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string s;
  s.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) s += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return s;
}

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// Colour maps and gradients have no SVG element: they become pixels (rectangle_raster.hpp).
bool needs_pixels(const VectorItem& item) {
  if (std::holds_alternative<ColormapItem>(item)) return true;
  const auto* r = std::get_if<RectangleItem>(&item);
  return r && !r->flat();
}

void write_image(std::string& out, const std::vector<const VectorItem*>& rectangles) {
  const RasterPatch patch = rasterize_rectangles(rectangles);
  if (patch.image.width == 0) return;
  out += "<image x=\"" + std::to_string(patch.x) + "\" y=\"" + std::to_string(patch.y) + "\" width=\"" +
         std::to_string(patch.image.width) + "\" height=\"" + std::to_string(patch.image.height) +
         "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64," +
         base64(encode_png(patch.image, PngCompression::small)) + "\"/>\n";
}

// One element (an arrow: two) for an item that SVG draws itself.
void write_item(std::string& out, const VectorItem& item) {
  std::visit(
      [&](const auto& it) {
        using T = std::decay_t<decltype(it)>;
        if constexpr (std::is_same_v<T, TriangleItem>) {
          if (finite(it.a) && finite(it.b) && finite(it.c))
            out += "<polygon" + points({it.a, it.b, it.c}) + fill(it.color) + "/>\n";
        } else if constexpr (std::is_same_v<T, RectangleItem>) {
          if (finite(it.min) && finite(it.max))
            out += "<rect" + attribute("x", std::min(it.min.x, it.max.x)) +
                   attribute("y", std::min(it.min.y, it.max.y)) + attribute("width", std::abs(it.max.x - it.min.x)) +
                   attribute("height", std::abs(it.max.y - it.min.y)) + fill(it.top_left) + "/>\n";
        } else if constexpr (std::is_same_v<T, DiscItem>) {
          if (finite(it.center) && std::isfinite(it.radius))
            out += "<circle" + attribute("cx", it.center.x) + attribute("cy", it.center.y) + attribute("r", it.radius) +
                   fill(it.color) + "/>\n";
        } else if constexpr (std::is_same_v<T, RingItem>) {
          if (!finite(it.center) || !std::isfinite(it.radius) || !std::isfinite(it.width)) return;
          // a ring thicker than its radius is a disc, as the canvas draws it
          const double outer = it.radius + it.width / 2;
          if (it.radius - it.width / 2 <= 0)
            out += "<circle" + attribute("cx", it.center.x) + attribute("cy", it.center.y) + attribute("r", outer) +
                   fill(it.color) + "/>\n";
          else
            out += "<circle" + attribute("cx", it.center.x) + attribute("cy", it.center.y) + attribute("r", it.radius) +
                   stroke(it.color, it.width) + "/>\n";
        } else if constexpr (std::is_same_v<T, LineItem>) {
          if (finite(it.a) && finite(it.b))
            out += "<line" + attribute("x1", it.a.x) + attribute("y1", it.a.y) + attribute("x2", it.b.x) +
                   attribute("y2", it.b.y) + stroke(it.color, it.width) + "/>\n";
        } else if constexpr (std::is_same_v<T, PolylineItem>) {
          // a point that is not finite breaks the line, as it leaves a gap in the canvas's segments
          std::vector<Vec2> run;
          auto flush = [&] {
            if (run.size() >= 2)
              out += "<polyline" + points(run) + stroke(it.color, it.width) + " stroke-linejoin=\"round\"/>\n";
            run.clear();
          };
          for (Vec2 p : it.points) {
            if (finite(p))
              run.push_back(p);
            else
              flush();
          }
          flush();
        } else if constexpr (std::is_same_v<T, BandItem>) {
          std::vector<Vec2> outline(it.lower.begin(), it.lower.end());
          outline.insert(outline.end(), it.upper.rbegin(), it.upper.rend());
          if (std::all_of(outline.begin(), outline.end(), [](Vec2 p) { return finite(p); }))
            out += "<polygon" + points(outline) + fill(it.color) + "/>\n";
        } else if constexpr (std::is_same_v<T, ArrowItem>) {
          if (!finite(it.from) || !finite(it.shaft_end) || !finite(it.tip) || !finite(it.left) || !finite(it.right))
            return;
          out += "<line" + attribute("x1", it.from.x) + attribute("y1", it.from.y) + attribute("x2", it.shaft_end.x) +
                 attribute("y2", it.shaft_end.y) + stroke(it.color, it.width) + "/>\n";
          out += "<polygon" + points({it.tip, it.left, it.right}) + fill(it.color) + "/>\n";
        } else if constexpr (std::is_same_v<T, TextItem>) {
          if (!finite(it.at)) return;
          const char* anchor = it.align == Align::center ? "middle" : it.align == Align::right ? "end" : "start";
          const double dy = baseline_offset(it.valign, it.size);
          out += "<text";
          if (it.vertical)
            out += " transform=\"translate(" + number(it.at.x) + " " + number(it.at.y) + ") rotate(-90)\"" +
                   attribute("x", 0) + attribute("y", dy);
          else
            out += attribute("x", it.at.x) + attribute("y", it.at.y + dy);
          out += attribute("font-size", it.em) + " text-anchor=\"" + anchor + "\"" + fill(it.color) + ">" +
                 xml_text(it.text) + "</text>\n";
        } else {
          static_assert(std::is_same_v<T, ColormapItem>);  // written as pixels, by write_image
        }
      },
      item);
}

}  // namespace

std::string svg_document(const DrawList& list, int width, int height, Color background) {
  if (!list.empty() && !list.keeps_vector())
    throw std::logic_error(
        "svg_document: the draw list did not keep its vector items (call keep_vector(true) "
        "before drawing)");
  const std::string w = std::to_string(width), h = std::to_string(height);
  // the list's own units inside, the image's pixels outside (a figure laid out for 300 dpi)
  const double scale = list.device_scale();
  const std::string vw = scale == 1.0 ? w : number(width / scale), vh = scale == 1.0 ? h : number(height / scale);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out +=
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" "
      "width=\"" +
      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + vw + " " + vh + "\" font-family=\"DejaVu Sans\">\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + vw + "\" height=\"" + vh + "\"" + fill(background) + "/>\n";
  // consecutive rectangles that need pixels share one image
  std::vector<const VectorItem*> pending;
  for (const VectorItem& item : list.vector_items()) {
    if (needs_pixels(item)) {
      pending.push_back(&item);
      continue;
    }
    if (!pending.empty()) write_image(out, pending), pending.clear();
    write_item(out, item);
  }
  if (!pending.empty()) write_image(out, pending);
  return out + "</svg>\n";
}

}  // namespace swarmbox

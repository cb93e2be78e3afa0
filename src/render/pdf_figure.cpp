#include "swarmbox/render/pdf_figure.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "rectangle_raster.hpp"
#include "swarmbox/render/image.hpp"

namespace swarmbox {
namespace {

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

void source(cairo_t* cr, Color c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

void stroke_with(cairo_t* cr, Color c, double width) {
  source(cr, c);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void polygon(cairo_t* cr, const std::vector<Vec2>& points, Color c) {
  cairo_new_path(cr);
  for (std::size_t i = 0; i < points.size(); ++i)
    i == 0 ? cairo_move_to(cr, points[i].x, points[i].y) : cairo_line_to(cr, points[i].x, points[i].y);
  cairo_close_path(cr);
  source(cr, c);
  cairo_fill(cr);
}

bool needs_pixels(const VectorItem& item) {
  if (std::holds_alternative<ColormapItem>(item)) return true;
  const auto* r = std::get_if<RectangleItem>(&item);
  return r && !r->flat();
}

// Colour maps and gradients: pixels, as in the SVG (rectangle_raster.hpp).
void draw_patch(cairo_t* cr, const std::vector<const VectorItem*>& rectangles) {
  const RasterPatch patch = rasterize_rectangles(rectangles);
  if (patch.image.width == 0) return;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, patch.image.width, patch.image.height);
  if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(img);
    throw std::runtime_error("Cairo cannot hold a " + std::to_string(patch.image.width) + " × " +
                             std::to_string(patch.image.height) + " colour map (more than 32767 pixels a side)");
  }
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int y = 0; y < patch.image.height; ++y)
    for (int x = 0; x < patch.image.width; ++x) {
      const std::uint8_t* p = &patch.image.rgba[(static_cast<std::size_t>(y) * patch.image.width + x) * 4];
      const double a = p[3] / 255.0;
      unsigned char* q = data + y * stride + x * 4;  // premultiplied BGRA (little-endian ARGB32)
      q[0] = static_cast<unsigned char>(std::lround(p[2] * a));
      q[1] = static_cast<unsigned char>(std::lround(p[1] * a));
      q[2] = static_cast<unsigned char>(std::lround(p[0] * a));
      q[3] = p[3];
    }
  cairo_surface_mark_dirty(img);
  cairo_set_source_surface(cr, img, patch.x, patch.y);
  cairo_paint(cr);
  cairo_surface_destroy(img);
}

void draw_text(cairo_t* cr, const TextItem& t) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, t.em);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, t.text.c_str(), &ext);
  const double dx = t.align == Align::center ? -ext.x_advance / 2 : t.align == Align::right ? -ext.x_advance : 0.0;
  const double dy = baseline_offset(t.valign, t.size);
  cairo_save(cr);
  cairo_translate(cr, t.at.x, t.at.y);
  if (t.vertical) cairo_rotate(cr, -M_PI / 2);
  // vertical text is centred on its anchor, as Font::draw_vertical centres it (and the SVG's)
  cairo_move_to(cr, dx, dy);
  source(cr, t.color);
  cairo_show_text(cr, t.text.c_str());
  cairo_restore(cr);
}

void draw_item(cairo_t* cr, const VectorItem& item) {
  std::visit(
      [&](const auto& it) {
        using T = std::decay_t<decltype(it)>;
        if constexpr (std::is_same_v<T, TriangleItem>) {
          if (finite(it.a) && finite(it.b) && finite(it.c)) polygon(cr, {it.a, it.b, it.c}, it.color);
        } else if constexpr (std::is_same_v<T, RectangleItem>) {
          if (!finite(it.min) || !finite(it.max)) return;
          cairo_rectangle(cr, std::min(it.min.x, it.max.x), std::min(it.min.y, it.max.y), std::abs(it.max.x - it.min.x),
                          std::abs(it.max.y - it.min.y));
          source(cr, it.top_left);
          cairo_fill(cr);
        } else if constexpr (std::is_same_v<T, DiscItem>) {
          if (!finite(it.center) || !std::isfinite(it.radius)) return;
          cairo_new_path(cr);
          cairo_arc(cr, it.center.x, it.center.y, it.radius, 0, 2 * M_PI);
          source(cr, it.color);
          cairo_fill(cr);
        } else if constexpr (std::is_same_v<T, RingItem>) {
          if (!finite(it.center) || !std::isfinite(it.radius) || !std::isfinite(it.width)) return;
          cairo_new_path(cr);
          if (it.radius - it.width / 2 <= 0) {  // a ring thicker than its radius is a disc
            cairo_arc(cr, it.center.x, it.center.y, it.radius + it.width / 2, 0, 2 * M_PI);
            source(cr, it.color);
            cairo_fill(cr);
          } else {
            cairo_arc(cr, it.center.x, it.center.y, it.radius, 0, 2 * M_PI);
            stroke_with(cr, it.color, it.width);
          }
        } else if constexpr (std::is_same_v<T, LineItem>) {
          if (!finite(it.a) || !finite(it.b)) return;
          cairo_new_path(cr);
          cairo_move_to(cr, it.a.x, it.a.y);
          cairo_line_to(cr, it.b.x, it.b.y);
          stroke_with(cr, it.color, it.width);
        } else if constexpr (std::is_same_v<T, PolylineItem>) {
          // a point that is not finite breaks the line, as in the canvas and the SVG
          cairo_new_path(cr);
          bool open = false;
          for (Vec2 p : it.points) {
            if (!finite(p)) {
              open = false;
              continue;
            }
            open ? cairo_line_to(cr, p.x, p.y) : cairo_move_to(cr, p.x, p.y);
            open = true;
          }
          cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
          stroke_with(cr, it.color, it.width);
          cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
        } else if constexpr (std::is_same_v<T, BandItem>) {
          std::vector<Vec2> outline(it.lower.begin(), it.lower.end());
          outline.insert(outline.end(), it.upper.rbegin(), it.upper.rend());
          if (std::all_of(outline.begin(), outline.end(), [](Vec2 p) { return finite(p); }))
            polygon(cr, outline, it.color);
        } else if constexpr (std::is_same_v<T, ArrowItem>) {
          if (!finite(it.from) || !finite(it.shaft_end) || !finite(it.tip) || !finite(it.left) || !finite(it.right))
            return;
          cairo_new_path(cr);
          cairo_move_to(cr, it.from.x, it.from.y);
          cairo_line_to(cr, it.shaft_end.x, it.shaft_end.y);
          stroke_with(cr, it.color, it.width);
          polygon(cr, {it.tip, it.left, it.right}, it.color);
        } else if constexpr (std::is_same_v<T, TextItem>) {
          if (finite(it.at)) draw_text(cr, it);
        } else {
          static_assert(std::is_same_v<T, ColormapItem>);  // drawn as pixels, by draw_patch
        }
      },
      item);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string pdf_document(const DrawList& list, int width, int height, Color background, double dpi) {
  if (!list.empty() && !list.keeps_vector())
    throw std::logic_error("pdf_document: the draw list did not keep its vector items (call keep_vector(true) before drawing)");
  std::string bytes;
  const double points_per_pixel = 72.0 / dpi;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(append, &bytes, width * points_per_pixel, height * points_per_pixel);
  // no creation date: the same figure gives the same file
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "swarmbox");
  cairo_t* cr = cairo_create(surface);
  // the list's units (a figure laid out for its inches) onto the page's points
  const double scale = points_per_pixel * list.device_scale();
  cairo_scale(cr, scale, scale);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);  // flat ends, as the canvas draws them
  source(cr, background);
  cairo_paint(cr);
  try {
    std::vector<const VectorItem*> pending;
    for (const VectorItem& item : list.vector_items()) {
      if (needs_pixels(item)) {
        pending.push_back(&item);
        continue;
      }
      if (!pending.empty()) draw_patch(cr, pending), pending.clear();
      draw_item(cr, item);
    }
    if (!pending.empty()) draw_patch(cr, pending);
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_show_page(cr);
  cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);  // fonts are subset and written here: its errors count too
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("Cairo could not draw the PDF: ") + cairo_status_to_string(status));
  return bytes;
}

}  // namespace swarmbox

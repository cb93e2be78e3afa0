#pragma once
// A small plotting kit for the figures: axes with nice ticks, grid, labels, clipping of data to the
// plot box, legends and titles, all drawn into a DrawList.
#include <cstdint>
#include <string>
#include <vector>

#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/render/font.hpp"

namespace swarmbox {

/// An interval of data values; starts empty.
struct Range {
  double lo = 1.0, hi = -1.0;
  bool empty() const { return !(lo <= hi); }
  void include(double v);
  void include(const Range& r);
  /// Grown by `fraction` of its span on both sides (a degenerate range gets a span of 1).
  Range padded(double fraction) const;
};

/// A region of the plane, as two ranges.
struct Range2 {
  Range x, y;
};

/// A rectangle in pixels.
struct Box {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

/// About `target` evenly spaced values at 1, 2 or 5 × 10^k covering [lo, hi]: at least four, and
/// at most `at_most` (as many as fit the axis; one at the least).
std::vector<double> nice_ticks(double lo, double hi, int target, std::size_t at_most = SIZE_MAX);
/// nice_ticks for an axis `pixels` long: as few as keep neighbouring labels a line and a half of
/// tick text apart.
std::vector<double> ticks_fitting(double lo, double hi, double pixels, int target);
/// A tick's text: as many decimals as the spacing needs, "−" for minus.
std::string tick_label(double value, double spacing);

/// How a line is drawn. Predictions are dashed (drawn over what they predict, they stay visible
/// where they agree with it); series past the tenth colour cycle again, dashed, then dotted.
enum class Stroke { solid, dashed, dotted };
/// The stroke of series i: solid for the first ten colours, dashed for the next ten, dotted for the
/// ten after, then round again.
Stroke series_stroke(std::size_t i);

struct LegendEntry {
  /// Each the glyph figures draw: target is the goal's ring with a cross (glyphs.hpp), diamond the
  /// predicted meeting point, dashed and dotted lines (a reference path, a prediction, series past
  /// the tenth).
  enum Kind { line, disc, ring, cross, star, triangle, hollow_triangle, arrow, diamond, target, dashed, dotted };
  std::string label;
  Color color;
  Kind kind = line;
};

/// One panel: data coordinates mapped into a pixel box.
class Axes {
 public:
  /// With equal_aspect the ranges grow (about their centres) so one unit has the same length on both axes.
  Axes(Box box, Range x, Range y, bool equal_aspect = false);

  Vec2 to_pixel(Vec2 data) const;
  double pixels_per_unit() const { return sx_; }  ///< along x (and y when equal_aspect)
  const Box& box() const { return box_; }
  const Range& x_range() const { return x_; }
  const Range& y_range() const { return y_; }

  /// The y data are log10 of the values: ticks at whole powers, labelled 10ᵏ.
  void set_log_y() { log_y_ = true; }
  /// The x data are categories at 0, 1, 2, ...: ticks there, labelled with these names.
  void set_x_categories(std::vector<std::string> names) { x_categories_ = std::move(names); }

  /// The plot area's background and grid lines; call before the data.
  void draw_background(DrawList& list) const;
  /// Spines, ticks, tick labels and axis titles; call after the data.
  void draw_frame(DrawList& list, const Font& font, const std::string& x_title, const std::string& y_title,
                  bool x_tick_labels = true) const;
  /// A data polyline, clipped to the plot box; dashes follow the line's length in pixels.
  void draw_line(DrawList& list, const std::vector<Vec2>& data, double width, Color color,
                 Stroke stroke = Stroke::solid) const;
  /// Where draw_legend puts it, in pixels.
  Box legend_box(const Font& font, const std::vector<LegendEntry>& entries, bool left, bool bottom) const;
  /// A legend in the first corner (upper right, upper left, lower right, lower left) that covers
  /// none of the data points (or the fewest).
  void draw_legend_clear_of(DrawList& list, const Font& font, const std::vector<LegendEntry>& entries,
                            const std::vector<Vec2>& data) const;
  /// Whether some corner's legend would cover none of the data points.
  bool legend_fits_clear_of(const Font& font, const std::vector<LegendEntry>& entries,
                            const std::vector<Vec2>& data) const;
  /// A legend outside the box, beside its upper right corner (where a figure left it room: legend_room).
  void draw_legend_outside(DrawList& list, const Font& font, const std::vector<LegendEntry>& entries) const;
  /// Whether a legend at that corner would leave everything plotted in the list so far uncovered.
  bool legend_clear_at(const DrawList& list, const Font& font, const std::vector<LegendEntry>& entries, bool left,
                       bool bottom) const;
  /// Whether some corner's legend would (legend_clear_at).
  bool legend_fits_clear(const DrawList& list, const Font& font, const std::vector<LegendEntry>& entries) const;
  /// A legend in a corner of the box: upper right unless told left or bottom — or, where that
  /// would cover what the list already plots, the first corner that would not (when one does not).
  void draw_legend(DrawList& list, const Font& font, const std::vector<LegendEntry>& entries, bool left = false,
                   bool bottom = false) const;

 private:
  std::vector<double> x_ticks() const;
  std::vector<double> y_ticks() const;
  std::pair<std::size_t, std::size_t> clearest_corner(const Font& font, const std::vector<LegendEntry>& entries,
                                                      const std::vector<Vec2>& data) const;
  std::string y_label(double tick, double spacing) const;

  Box box_;
  Range x_, y_;
  double sx_, sy_;
  bool log_y_ = false;
  std::vector<std::string> x_categories_;
};

/// The "on" pieces of a polyline under a dash pattern (on, off lengths in pixels), the pattern
/// running on across its vertices.
std::vector<std::vector<Vec2>> dash_pieces(const std::vector<Vec2>& line, double on, double off);

/// The width a legend drawn outside the axes needs right of them, gap included [px].
double legend_room(const Font& font, const std::vector<LegendEntry>& entries);

/// "10" followed by k in superscript digits, e.g. 10⁻³.
std::string power_of_ten_label(int k);

/// A legend entry's glyph for a line of this stroke.
LegendEntry::Kind legend_kind(Stroke stroke);

/// Draws a legend glyph of the given kind centred at p.
void draw_legend_glyph(DrawList& list, const LegendEntry& entry, Vec2 p);

/// The lines a subtitle is drawn as, at most this many (the room the figures leave above the plot).
inline constexpr std::size_t kMaxSubtitleLines = 2;

/// A subtitle cut into the lines it is drawn as: paragraphs at each '\n', each broken before a " · "
/// where a line would be wider than the figure (a piece still wider is shortened, ending in "…").
/// At most kMaxSubtitleLines: the first paragraph (the run, one line when others follow) and the
/// last (the figure's own note) come before those between (the law's parameters, which captions and summary.json give); a
/// paragraph cut short ends in "…".
std::vector<std::string> subtitle_lines(const Font& font, double width, const std::string& subtitle);

/// The figure's title, centred above everything (shortened to the width, ending in "…"); the
/// subtitle's lines below it (subtitle_lines).
void draw_title(DrawList& list, const Font& font, double width, const std::string& title,
                const std::string& subtitle = "");

/// Whether anything the list plots (paths, markers, rings, arrows, bands; its vector items) enters the box.
bool plotted_in(const DrawList& list, const Box& box);

/// Clips the segment ab to the box; false when nothing of it is inside.
bool clip_segment(Vec2& a, Vec2& b, const Box& box);

}  // namespace swarmbox

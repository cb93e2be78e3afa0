#include "swarmbox/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmbox {
namespace {

constexpr float kTickFont = 13.0f, kTitleFont = 15.0f;
constexpr double kTickLength = 5.0;

// The text cut to fit `room` px: before the last " · " that leaves room for " …", else by letters.
std::string shortened(const Font& font, const std::string& text, double room, float size) {
  if (font.width(text, size) <= room) return text;
  const std::string separator = " · ", ellipsis = " …";
  for (std::size_t cut = text.rfind(separator); cut != std::string::npos && cut > 0; cut = text.rfind(separator, cut - 1))
    if (font.width(text.substr(0, cut) + ellipsis, size) <= room) return text.substr(0, cut) + ellipsis;
  std::string kept = text;
  while (!kept.empty() && font.width(kept + "…", size) > room) {
    kept.pop_back();
    while (!kept.empty() && (static_cast<unsigned char>(kept.back()) & 0xC0) == 0x80) kept.pop_back();  // whole letters
    if (!kept.empty() && (static_cast<unsigned char>(kept.back()) & 0xC0) == 0xC0) kept.pop_back();
  }
  return kept + "…";
}

}  // namespace

void Range::include(double v) {
  if (!std::isfinite(v)) return;
  if (empty()) lo = hi = v;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

void Range::include(const Range& r) {
  if (r.empty()) return;
  include(r.lo);
  include(r.hi);
}

Range Range::padded(double fraction) const {
  if (empty()) return {0.0, 1.0};
  const double span = hi - lo;
  // a single value: a span of its own size (or 1) around it
  if (span <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double half = std::max(0.5, 0.1 * std::abs(lo));
    return {lo - half, hi + half};
  }
  return {lo - fraction * span, hi + fraction * span};
}

std::vector<double> nice_ticks(double lo, double hi, int target, std::size_t at_most) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(1, target);
  double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  double mantissa = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  // at least kMinTicks: a smaller step of the 1, 2, 5 sequence until they fit
  constexpr std::size_t kMinTicks = 4;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const double step = mantissa * magnitude;
    ticks.clear();
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
      ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    if (ticks.size() >= std::min(kMinTicks, at_most)) break;
    if (mantissa == 1.0) mantissa = 5.0, magnitude /= 10.0;
    else mantissa = mantissa == 10.0 ? 5.0 : mantissa == 5.0 ? 2.0 : 1.0;
  }
  // no more than fit the axis: a larger step of the sequence until they do
  while (ticks.size() > std::max<std::size_t>(at_most, 1)) {
    if (mantissa == 10.0) mantissa = 1.0, magnitude *= 10.0;
    mantissa = mantissa == 1.0 ? 2.0 : mantissa == 2.0 ? 5.0 : 10.0;
    const double step = mantissa * magnitude;
    ticks.clear();
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
      ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

std::vector<double> ticks_fitting(double lo, double hi, double pixels, int target) {
  // labels a line and a half of tick text apart at least
  const double apart = 1.6 * kTickFont;
  auto fit = static_cast<std::size_t>(std::max(1.0, std::floor(pixels / apart) + 1));
  auto ticks = nice_ticks(lo, hi, target, fit);
  while (ticks.size() > 1 && (ticks[1] - ticks[0]) / (hi - lo) * pixels < apart) {
    fit = ticks.size() - 1;
    ticks = nice_ticks(lo, hi, target, fit);
  }
  return ticks;
}

std::string tick_label(double value, double spacing) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(spacing) - 1e-9)), 0, 8);
  char text[64];
  if (std::abs(value) >= 1e6 || (std::abs(value) < 1e-4 && value != 0.0))
    std::snprintf(text, sizeof text, "%.2g", value);
  else
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);  // a real minus sign
  return s;
}

bool clip_segment(Vec2& a, Vec2& b, const Box& box) {
  // Liang–Barsky
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - box.x0, box.x1 - a.x, a.y - box.y0, box.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Vec2 start = a;
  a = start + t0 * d;
  b = start + t1 * d;
  return true;
}

Axes::Axes(Box box, Range x, Range y, bool equal_aspect) : box_(box), x_(x), y_(y) {
  if (x_.empty() || x_.hi - x_.lo <= 0) x_ = x_.padded(0.5);
  if (y_.empty() || y_.hi - y_.lo <= 0) y_ = y_.padded(0.5);
  sx_ = box.width() / (x_.hi - x_.lo);
  sy_ = box.height() / (y_.hi - y_.lo);
  if (equal_aspect) {
    // the smaller scale wins; the other range grows about its centre
    const double s = std::min(sx_, sy_);
    const double cx = 0.5 * (x_.lo + x_.hi), cy = 0.5 * (y_.lo + y_.hi);
    const double hx = box.width() / s / 2, hy = box.height() / s / 2;
    x_ = {cx - hx, cx + hx};
    y_ = {cy - hy, cy + hy};
    sx_ = sy_ = s;
  }
}

std::string power_of_ten_label(int k) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = "10";
  if (k < 0) s += "⁻";
  for (char c : std::to_string(std::abs(k))) s += digits[c - '0'];
  return s;
}

std::vector<double> Axes::x_ticks() const {
  // as few as keep each label 8 px clear of the next
  const Font& font = Font::standard();
  std::size_t fit = SIZE_MAX;
  std::vector<double> ticks = nice_ticks(x_.lo, x_.hi, std::max(3, static_cast<int>(box_.width() / 110)), fit);
  while (ticks.size() > 1) {
    const double spacing = ticks[1] - ticks[0];
    double widest = 0.0;
    for (double t : ticks) widest = std::max(widest, font.width(tick_label(t, spacing), kTickFont));
    if (spacing * sx_ >= widest + 8) break;
    fit = ticks.size() - 1;
    ticks = nice_ticks(x_.lo, x_.hi, std::max(3, static_cast<int>(box_.width() / 110)), fit);
  }
  return ticks;
}

std::vector<double> Axes::y_ticks() const {
  // labels a line and a half of tick text apart at least
  const auto ticks = ticks_fitting(y_.lo, y_.hi, box_.height(), std::max(3, static_cast<int>(box_.height() / 70)));
  if (!log_y_) return ticks;
  // whole powers; over too few decades for four of them, 2 and 5 times them too, then every digit
  const double step = std::max(1.0, ticks.size() > 1 ? std::round(ticks[1] - ticks[0]) : 1.0);
  std::vector<double> powers;
  for (double k = std::ceil(y_.lo / step) * step; k <= y_.hi; k += step) powers.push_back(k);
  const auto fit = static_cast<std::size_t>(std::floor(box_.height() / (1.6 * kTickFont)) + 1);
  const auto crowded = [&](const std::vector<double>& t) {
    for (std::size_t k = 1; k < t.size(); ++k)
      if ((t[k] - t[k - 1]) * sy_ < 1.6 * kTickFont) return true;
    return false;
  };
  for (const std::vector<int>& digits : {std::vector<int>{2, 5}, std::vector<int>{2, 3, 4, 5, 6, 7, 8, 9}}) {
    if (powers.size() >= std::min<std::size_t>(4, fit)) break;
    const std::vector<double> whole = powers;
    powers.clear();
    for (double k = std::floor(y_.lo); k <= y_.hi; ++k)
      for (int d = 1; d <= 9; ++d) {
        const double t = k + std::log10(static_cast<double>(d));
        if ((d == 1 || std::find(digits.begin(), digits.end(), d) != digits.end()) && t >= y_.lo && t <= y_.hi)
          powers.push_back(t);
      }
    if (crowded(powers)) {  // the digits between do not fit: the powers alone
      powers = whole;
      break;
    }
  }
  return powers;
}

std::string Axes::y_label(double tick, double spacing) const {
  if (!log_y_) return tick_label(tick, spacing);
  // d·10ᵏ at a digit d between the powers
  const double k = std::floor(tick + 1e-9);
  const long digit = std::lround(std::pow(10.0, tick - k));
  return digit <= 1 ? power_of_ten_label(static_cast<int>(k))
                    : std::to_string(digit) + "×" + power_of_ten_label(static_cast<int>(k));
}

Vec2 Axes::to_pixel(Vec2 d) const {
  return {box_.x0 + (d.x - x_.lo) * sx_, box_.y1 - (d.y - y_.lo) * sy_};
}

void Axes::draw_background(DrawList& list) const {
  list.rectangle({box_.x0, box_.y0}, {box_.x1, box_.y1}, colors::white);
  for (double t : x_ticks())
    list.line(to_pixel({t, y_.lo}), to_pixel({t, y_.hi}), 1.0, colors::grid);
  for (double t : y_ticks()) list.line(to_pixel({x_.lo, t}), to_pixel({x_.hi, t}), 1.0, colors::grid);
}

void Axes::draw_frame(DrawList& list, const Font& font, const std::string& x_title, const std::string& y_title,
                      bool x_tick_labels) const {
  const Color c = colors::axis;
  // spines and ticks: one pixel wide on whole pixels, crisp
  const double x0 = std::floor(box_.x0), x1 = std::floor(box_.x1), y0 = std::floor(box_.y0), y1 = std::floor(box_.y1);
  list.rectangle({x0, y0}, {x1 + 1, y0 + 1}, c);
  list.rectangle({x0, y1}, {x1 + 1, y1 + 1}, c);
  list.rectangle({x0, y0}, {x0 + 1, y1 + 1}, c);
  list.rectangle({x1, y0}, {x1 + 1, y1 + 1}, c);
  // x ticks and labels: numbers, or the category names at 0, 1, 2, ...
  std::vector<double> xt;
  for (std::size_t k = 0; k < x_categories_.size(); ++k) xt.push_back(static_cast<double>(k));
  if (x_categories_.empty()) xt = x_ticks();
  for (std::size_t k = 0; k < xt.size(); ++k) {
    const Vec2 p = to_pixel({xt[k], y_.lo});
    list.rectangle({std::floor(p.x), y1 + 1}, {std::floor(p.x) + 1, y1 + 1 + kTickLength}, c);
    // a category's name is shortened to the room between ticks
    const double spacing = xt.size() > 1 ? (to_pixel({xt[1], y_.lo}).x - to_pixel({xt[0], y_.lo}).x) - 6 : box_.width();
    if (x_tick_labels)
      font.draw(list,
                x_categories_.empty() ? tick_label(xt[k], xt.size() > 1 ? xt[1] - xt[0] : 1.0)
                                      : shortened(font, x_categories_[k], spacing, kTickFont),
                p + Vec2{0, kTickLength + 3}, kTickFont, colors::text, Align::center, VAlign::top);
  }
  // y ticks and labels
  const auto yt = y_ticks();
  double widest = 0.0;
  for (double t : yt) {
    const Vec2 p = to_pixel({x_.lo, t});
    list.rectangle({x0 - kTickLength, std::floor(p.y)}, {x0, std::floor(p.y) + 1}, c);
    const std::string label = y_label(t, yt.size() > 1 ? yt[1] - yt[0] : 1.0);
    widest = std::max(widest, font.width(label, kTickFont));
    font.draw(list, label, p - Vec2{kTickLength + 4, 0}, kTickFont, colors::text, Align::right, VAlign::middle);
  }
  // axis titles
  if (!x_title.empty())
    font.draw(list, x_title, {0.5 * (box_.x0 + box_.x1), box_.y1 + kTickLength + 24}, kTitleFont, colors::text,
              Align::center, VAlign::top);
  if (!y_title.empty()) {
    // a title longer than its panel goes on as many lines as the room left of the ticks takes,
    // broken between words, the last nearest the axis; a line still too long is shortened
    const double room = box_.height() + 16, x = box_.x0 - kTickLength - 18 - widest;
    const double line_gap = kTitleFont * 1.25;
    const auto most = static_cast<std::size_t>(std::max(1.0, std::floor((x - kTitleFont / 2 - 2) / line_gap) + 1));
    std::vector<std::string> lines;
    std::string current;
    for (std::size_t from = 0; from <= y_title.size();) {
      const std::size_t space = std::min(y_title.find(' ', from), y_title.size());
      const std::string word = y_title.substr(from, space - from);
      const std::string joined = current.empty() ? word : current + " " + word;
      if (!current.empty() && font.width(joined, kTitleFont) > room && lines.size() + 1 < most) {
        lines.push_back(current);
        current = word;
      } else {
        current = joined;
      }
      from = space + 1;
    }
    lines.push_back(current);
    for (std::size_t k = 0; k < lines.size(); ++k)
      font.draw_vertical(list, shortened(font, lines[k], room, kTitleFont),
                         {x - line_gap * static_cast<double>(lines.size() - 1 - k), 0.5 * (box_.y0 + box_.y1)},
                         kTitleFont, colors::text);
  }
}

namespace {

// distance from p to the segment ab
double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = squared_norm(d);
  const double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * d));
}

// Douglas–Peucker: the fewest points that stay within `tolerance` pixels of the polyline.
std::vector<Vec2> simplify(const std::vector<Vec2>& points, double tolerance) {
  if (points.size() < 3) return points;
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, points.size() - 1}};
  while (!stack.empty()) {
    const auto [first, last] = stack.back();
    stack.pop_back();
    double worst = 0.0;
    std::size_t index = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = segment_distance(points[i], points[first], points[last]);
      if (d > worst) worst = d, index = i;
    }
    if (worst <= tolerance) continue;
    keep[index] = 1;
    stack.emplace_back(first, index);
    stack.emplace_back(index, last);
  }
  std::vector<Vec2> kept;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i]) kept.push_back(points[i]);
  return kept;
}

// a quarter pixel: invisible, and most of a smooth path's points go
constexpr double kSimplifyTolerance = 0.25;

}  // namespace

std::vector<std::vector<Vec2>> dash_pieces(const std::vector<Vec2>& line, double on, double off) {
  std::vector<std::vector<Vec2>> pieces;
  if (line.size() < 2) return pieces;
  bool drawing = true;
  double left = on;  // of the current dash or gap
  std::vector<Vec2> piece{line[0]};
  for (std::size_t i = 1; i < line.size(); ++i) {
    Vec2 a = line[i - 1];
    const Vec2 b = line[i];
    double length = norm(b - a);
    while (length > left) {
      const Vec2 cut = a + (left / length) * (b - a);
      if (drawing) {
        piece.push_back(cut);
        pieces.push_back(std::move(piece));
        piece.clear();
      } else {
        piece = {cut};
      }
      length -= left;
      a = cut;
      drawing = !drawing;
      left = drawing ? on : off;
    }
    left -= length;
    if (drawing) piece.push_back(b);
  }
  if (drawing && piece.size() > 1) pieces.push_back(std::move(piece));
  return pieces;
}

Stroke series_stroke(std::size_t i) {
  constexpr Stroke kCycle[] = {Stroke::solid, Stroke::dashed, Stroke::dotted};
  return kCycle[(i / 10) % 3];
}

LegendEntry::Kind legend_kind(Stroke stroke) {
  return stroke == Stroke::dashed ? LegendEntry::dashed : stroke == Stroke::dotted ? LegendEntry::dotted
                                                                                    : LegendEntry::line;
}

void Axes::draw_line(DrawList& list, const std::vector<Vec2>& data, double width, Color color, Stroke stroke) const {
  std::vector<Vec2> run;  // consecutive visible points, drawn as one polyline
  // matplotlib's patterns, in line widths: dashed 3.7 on 1.6 off, dotted 1 on 1.65 off
  const double on = stroke == Stroke::dashed ? 3.7 * width : width, off = stroke == Stroke::dashed ? 1.6 * width
                                                                                                   : 1.65 * width;
  auto flush = [&] {
    if (stroke == Stroke::solid)
      list.polyline(simplify(run, kSimplifyTolerance), width, color);
    else
      for (const auto& piece : dash_pieces(simplify(run, kSimplifyTolerance), on, off))
        list.polyline(piece, width, color);
    run.clear();
  };
  for (std::size_t i = 1; i < data.size(); ++i) {
    const Vec2 a = to_pixel(data[i - 1]), b = to_pixel(data[i]);
    Vec2 ca = a, cb = b;
    if (!clip_segment(ca, cb, box_)) {
      flush();
      continue;
    }
    // a segment entering the box starts a new run
    if (run.empty() || ca.x != a.x || ca.y != a.y) {
      flush();
      run.push_back(ca);
    }
    if (cb.x != b.x || cb.y != b.y) {  // leaves the box
      run.push_back(cb);
      flush();
      continue;
    }
    run.push_back(cb);
  }
  flush();
}

void draw_legend_glyph(DrawList& list, const LegendEntry& e, Vec2 p) {
  switch (e.kind) {
    case LegendEntry::line:
      list.line(p - Vec2{11, 0}, p + Vec2{11, 0}, 2.5, e.color);
      break;
    case LegendEntry::disc:
      list.disc(p, 6, e.color);
      break;
    case LegendEntry::ring:
      list.circle(p, 5.5, 2, e.color);
      break;
    case LegendEntry::cross:
      list.line(p - Vec2{5, 5}, p + Vec2{5, 5}, 2.2, e.color);
      list.line(p - Vec2{5, -5}, p + Vec2{5, -5}, 2.2, e.color);
      break;
    case LegendEntry::star:
      for (int k = 0; k < 5; ++k) {
        const double a = -M_PI / 2 + 2 * M_PI * k / 5;
        list.line(p, p + 8.0 * Vec2{std::cos(a), std::sin(a)}, 2.2, e.color);
      }
      break;
    case LegendEntry::triangle:
      list.oriented_triangle(p, 8, 0, e.color);
      break;
    case LegendEntry::hollow_triangle: {
      const Vec2 a = p + Vec2{8, 0}, b = p + Vec2{-4.8, 4.4}, c = p + Vec2{-4.8, -4.4};
      list.polyline({a, b, c, a}, 1.8, e.color);
      break;
    }
    case LegendEntry::arrow:
      list.arrow(p - Vec2{11, 0}, p + Vec2{11, 0}, 1.8, 7, e.color);
      break;
    case LegendEntry::diamond:  // draw_meeting_point, smaller
      list.polyline({p + Vec2{0, -7}, p + Vec2{7, 0}, p + Vec2{0, 7}, p + Vec2{-7, 0}, p + Vec2{0, -7}}, 2.0, e.color);
      list.disc(p, 2.0, e.color);
      break;
    case LegendEntry::target:  // draw_goal, in its proportions at legend size
      list.circle(p, 5.5, 2.0, e.color);
      list.line(p - Vec2{8, 0}, p + Vec2{8, 0}, 1.6, e.color);
      list.line(p - Vec2{0, 8}, p + Vec2{0, 8}, 1.6, e.color);
      break;
    case LegendEntry::dashed:
      for (double x = -11; x < 11; x += 8) list.line(p + Vec2{x, 0}, p + Vec2{std::min(x + 5, 11.0), 0}, 2.0, e.color);
      break;
    case LegendEntry::dotted:
      for (double x = -11; x < 11; x += 4.5) list.line(p + Vec2{x, 0}, p + Vec2{std::min(x + 2, 11.0), 0}, 2.0, e.color);
      break;
  }
}

namespace {
constexpr double kLegendRow = 20, kLegendPad = 8, kLegendGlyph = 30;
}  // namespace

Box Axes::legend_box(const Font& font, const std::vector<LegendEntry>& entries, bool left, bool bottom) const {
  double widest = 0.0;
  for (const LegendEntry& e : entries) widest = std::max(widest, font.width(e.label, kTickFont));
  const double w = kLegendPad * 2 + kLegendGlyph + widest;
  const double h = kLegendPad * 2 + kLegendRow * static_cast<double>(entries.size());
  const Vec2 lo{left ? box_.x0 + 10 : box_.x1 - w - 10, bottom ? box_.y1 - h - 10 : box_.y0 + 10};
  return {lo.x, lo.y, lo.x + w, lo.y + h};
}

namespace {
constexpr bool kCorners[4][2] = {{false, false}, {true, false}, {false, true}, {true, true}};
}  // namespace

// the first corner whose legend covers none of the data, else the one covering least; and how many
std::pair<std::size_t, std::size_t> Axes::clearest_corner(const Font& font, const std::vector<LegendEntry>& entries,
                                                          const std::vector<Vec2>& data) const {
  std::size_t best = 0, least = SIZE_MAX;
  for (std::size_t c = 0; c < 4 && least > 0; ++c) {
    Box b = legend_box(font, entries, kCorners[c][0], kCorners[c][1]);
    const bool inside = b.x0 >= box_.x0 && b.x1 <= box_.x1 && b.y0 >= box_.y0 && b.y1 <= box_.y1;
    b = {b.x0 - 8, b.y0 - 8, b.x1 + 8, b.y1 + 8};  // not even touching: markers have a size
    std::size_t covered = inside ? 0 : data.size() + 1;  // a legend larger than the plot covers all
    for (Vec2 p : data) covered += b.contains(to_pixel(p)) ? 1 : 0;
    if (covered < least) best = c, least = covered;
  }
  return {best, least};
}

void Axes::draw_legend_clear_of(DrawList& list, const Font& font, const std::vector<LegendEntry>& entries,
                                const std::vector<Vec2>& data) const {
  const std::size_t best = clearest_corner(font, entries, data).first;
  draw_legend(list, font, entries, kCorners[best][0], kCorners[best][1]);
}

bool Axes::legend_fits_clear_of(const Font& font, const std::vector<LegendEntry>& entries,
                                const std::vector<Vec2>& data) const {
  return entries.empty() || clearest_corner(font, entries, data).second == 0;
}

double legend_room(const Font& font, const std::vector<LegendEntry>& entries) {
  double widest = 0.0;
  for (const LegendEntry& e : entries) widest = std::max(widest, font.width(e.label, kTickFont));
  return 12 + kLegendPad * 2 + kLegendGlyph + widest + 8;
}

void Axes::draw_legend_outside(DrawList& list, const Font& font, const std::vector<LegendEntry>& entries) const {
  // drawn where the upper right corner's legend would be, moved past the box's right edge
  const Box inside = legend_box(font, entries, false, false);
  const double shift = box_.x1 + 12 - inside.x0;
  Axes moved = *this;
  moved.box_ = {box_.x0 + shift, box_.y0 - 10, box_.x1 + shift, box_.y1 - 10};
  moved.draw_legend(list, font, entries);
}

bool plotted_in(const DrawList& list, const Box& box) {
  const auto enters = [&](Vec2 a, Vec2 b) { return clip_segment(a, b, box); };
  const auto near = [&](Vec2 c, double r) {
    return c.x + r > box.x0 && c.x - r < box.x1 && c.y + r > box.y0 && c.y - r < box.y1;
  };
  for (const VectorItem& item : list.vector_items()) {
    if (const auto* l = std::get_if<PolylineItem>(&item)) {
      for (std::size_t k = 0; k + 1 < l->points.size(); ++k)
        if (enters(l->points[k], l->points[k + 1])) return true;
      if (l->points.size() == 1 && near(l->points[0], 0)) return true;
    } else if (const auto* d = std::get_if<DiscItem>(&item)) {
      if (near(d->center, d->radius)) return true;
    } else if (const auto* r = std::get_if<RingItem>(&item)) {
      if (near(r->center, 0)) return true;
    } else if (const auto* a = std::get_if<ArrowItem>(&item)) {
      if (enters(a->from, a->tip)) return true;
    } else if (const auto* b = std::get_if<BandItem>(&item)) {
      for (const auto* side : {&b->lower, &b->upper})
        for (std::size_t k = 0; k + 1 < side->size(); ++k)
          if (enters((*side)[k], (*side)[k + 1])) return true;
    }
  }
  return false;
}

bool Axes::legend_clear_at(const DrawList& list, const Font& font, const std::vector<LegendEntry>& entries, bool left,
                           bool bottom) const {
  const Box b = legend_box(font, entries, left, bottom);
  if (b.x0 < box_.x0 || b.x1 > box_.x1 || b.y0 < box_.y0 || b.y1 > box_.y1) return false;  // larger than the plot
  return plotted_in(list, {b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1}) == false;
}

bool Axes::legend_fits_clear(const DrawList& list, const Font& font, const std::vector<LegendEntry>& entries) const {
  if (entries.empty()) return true;
  for (const auto& corner : kCorners)
    if (legend_clear_at(list, font, entries, corner[0], corner[1])) return true;
  return false;
}

void Axes::draw_legend(DrawList& list, const Font& font, const std::vector<LegendEntry>& entries, bool left,
                       bool bottom) const {
  if (entries.empty()) return;
  // the corner asked for unless what is plotted there would be under it: then the first that is free
  if (!legend_clear_at(list, font, entries, left, bottom)) {
    bool found = false;
    for (const auto& corner : kCorners)
      if (legend_clear_at(list, font, entries, corner[0], corner[1])) {
        left = corner[0], bottom = corner[1];
        found = true;
        break;
      }
    if (!found) list.want_legend_room(legend_room(font, entries));
  }
  constexpr double kRow = kLegendRow, kPad = kLegendPad, kGlyph = kLegendGlyph;
  const Box b = legend_box(font, entries, left, bottom);
  const double w = b.width(), h = b.height();
  const Vec2 lo{b.x0, b.y0};
  const std::size_t first_item = list.vector_items().size();
  list.rectangle(lo - Vec2{1, 1}, lo + Vec2{w + 1, h + 1}, with_alpha(colors::axis, 0.35));
  list.rectangle(lo, lo + Vec2{w, h}, with_alpha(colors::white, 0.92));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Vec2 row = lo + Vec2{kPad, kPad + kRow * (static_cast<double>(i) + 0.5)};
    draw_legend_glyph(list, entries[i], row + Vec2{kGlyph / 2 - 2, 0});
    font.draw(list, entries[i].label, row + Vec2{kGlyph + 2, 0}, kTickFont, colors::text, Align::left, VAlign::middle);
  }
  list.mark_legend(lo - Vec2{1, 1}, lo + Vec2{w + 1, h + 1}, first_item);
}

namespace {

constexpr float kSubtitleFont = 13.0f, kFigureTitleFont = 20.0f;
constexpr double kTitleRoom = 40;  // px left and right of a title and its subtitle, together

// A paragraph's lines: broken before a " · " that keeps each inside `room`, a piece wider than it
// shortened
std::vector<std::string> wrapped(const Font& font, double room, std::string line) {
  const std::string separator = " · ";
  std::vector<std::string> lines;
  while (font.width(line, kSubtitleFont) > room) {
    std::size_t cut = line.rfind(separator);
    while (cut != std::string::npos && cut > 0 && font.width(line.substr(0, cut), kSubtitleFont) > room)
      cut = line.rfind(separator, cut - 1);
    if (cut == std::string::npos || cut == 0) break;
    lines.push_back(line.substr(0, cut));
    line = line.substr(cut + separator.size());
  }
  if (!line.empty()) lines.push_back(shortened(font, line, room, kSubtitleFont));
  return lines;
}

}  // namespace

std::vector<std::string> subtitle_lines(const Font& font, double width, const std::string& subtitle) {
  const double room = width - kTitleRoom;
  std::vector<std::vector<std::string>> paragraphs;
  std::size_t start = 0;
  while (start <= subtitle.size()) {
    const std::size_t end = std::min(subtitle.find('\n', start), subtitle.size());
    paragraphs.push_back(wrapped(font, room, subtitle.substr(start, end - start)));
    start = end + 1;
  }
  // the lines go first to the run (the first paragraph), then to the figure's own note (the last),
  // then to those between (the law's parameters, which the caption and summary.json also give)
  std::vector<std::size_t> priority;
  if (!paragraphs.empty()) priority.push_back(0);
  for (std::size_t p = paragraphs.size(); p-- > 1;) priority.push_back(p);
  std::vector<std::size_t> kept(paragraphs.size(), 0);  // lines of each paragraph drawn
  std::size_t left = kMaxSubtitleLines;
  for (std::size_t p : priority) {
    // the run takes one line where a note follows it
    const std::size_t cap = p == 0 && paragraphs.size() > 1 ? 1 : paragraphs[p].size();
    const std::size_t take = std::min({left, paragraphs[p].size(), cap});
    // a paragraph cut short ends in "…" on its last line drawn
    if (take > 0 && take < paragraphs[p].size())
      paragraphs[p][take - 1] = shortened(font, paragraphs[p][take - 1] + " · …", room, kSubtitleFont);
    kept[p] = take;
    left -= take;
  }
  std::vector<std::string> lines;
  for (std::size_t p = 0; p < paragraphs.size(); ++p)
    lines.insert(lines.end(), paragraphs[p].begin(), paragraphs[p].begin() + static_cast<std::ptrdiff_t>(kept[p]));
  return lines;
}

void draw_title(DrawList& list, const Font& font, double width, const std::string& title, const std::string& subtitle) {
  font.draw(list, shortened(font, title, width - kTitleRoom, kFigureTitleFont), {width / 2, 14}, kFigureTitleFont,
            colors::text, Align::center, VAlign::top);
  const std::vector<std::string> lines = subtitle_lines(font, width, subtitle);
  for (std::size_t k = 0; k < lines.size(); ++k)
    font.draw(list, lines[k], {width / 2, 40 + 15 * static_cast<double>(k)}, kSubtitleFont,
              with_alpha(colors::text, 0.75), Align::center, VAlign::top);
}

}  // namespace swarmbox

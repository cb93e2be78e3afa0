// Figures laid out for the size they are read at: every figure kind at a column's 3.35 × 2.2 in and
// a page's 6.9 × 3 in in the paper context, and at the screen's 12.8 × 7.2 in in the notebook one —
// every text inside the figure, no two texts on each other, no legend over what is plotted.
#include <doctest/doctest.h>

#include <sstream>

#include "render/figure_layout.hpp"
#include "support.hpp"
#include "swarmbox/analysis/user_metrics.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/render/compare_figures.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/study/study.hpp"
#include "swarmbox/study/study_journal.hpp"
#include "swarmbox/study/study_outputs.hpp"
#include "swarmbox/world_files/text_file.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

struct PrintSize {
  double width_in, height_in;
  const char* context;
  int width() const { return static_cast<int>(std::lround(width_in * 100 / context_scale(context))); }
  int height() const { return static_cast<int>(std::lround(height_in * 100 / context_scale(context))); }
};

// and the report's own: a column 3.35 × 2.05 in, the page's width 6.86 × 2.4 in (print_figures.cpp);
// the smallest and largest a paper's or a screen's figure is, and the other contexts
const PrintSize kSizes[] = {{3.35, 2.2, "paper"},  {6.9, 3.0, "paper"},  {12.8, 7.2, "notebook"},
                            {3.35, 2.05, "paper"}, {6.86, 2.4, "paper"},  {3.0, 2.0, "paper"},
                            {16.0, 9.0, "notebook"}, {6.9, 3.0, "notebook"}, {12.8, 7.2, "talk"}};

// A run's figures, from a short run of a shipped world.
std::vector<Figure> run_figures(const std::string& world_file, const std::vector<Override>& overrides, int w, int h) {
  const World world = lab_world(world_file, overrides);
  Record record(world);
  RunOptions options;
  options.observers.push_back(&record);
  const RunResult result = simulate(world, options);
  return all_figures(world, record, result, w, h);
}

// Every figure kind at one layout size.
std::vector<Figure> every_kind(const fs::path& folders, int w, int h) {
  std::vector<Figure> all;
  const auto add = [&](std::vector<Figure> figures) {
    for (Figure& f : figures) all.push_back(std::move(f));
  };
  add(run_figures("consensus_all_to_all_5.yaml", {}, w, h));              // trajectories, positions, velocities, disagreement
  add(run_figures("consensus_graph_two_pairs.yaml", {}, w, h));           // components of a graph
  add(run_figures("unicycle_two_obstacles.yaml", {{"time.duration", "6"}}, w, h));  // field, unicycle speeds
  add(run_figures("flocking_circle_radius.yaml", {{"time.duration", "8"}}, w, h));  // components, the reference
  add(run_figures("flocking_olfati_saber_obstacles.yaml", {{"time.duration", "5"}}, w, h));  // lattice
  {
    const World world = lab_world("consensus_all_to_all_5.yaml");
    MetricSeries a{"spread", "world", {0, 1, 2, 3}, {4, 2, 1, 0.5}}, b{"energy", "controller", {0, 1, 2, 3}, {1, 3, 2, 2.5}};
    all.push_back(metrics_figure(world, {a, b}, w, h));
  }
  std::vector<RunOnDisk> runs{read_run_folder(folders / "star"), read_run_folder(folders / "path")};
  add(compare_figures(runs, {"star graph", "path graph"}, w, h));
  for (const char* sweep : {"sweep1", "sweep2"}) {
    const fs::path folder = folders / sweep;
    const Study study = Study::from_description(
        Json::parse(read_text_file(folder / "study.json", 1 << 24, "study.json")), folder / "study.json");
    const std::vector<StudyRow> rows = read_study_folder(study, folder);
    add(study_figures(study, grid_statistics(study, rows), w, h));
  }
  return all;
}

struct TextBox {
  std::string text;
  double x0, y0, x1, y1;
};

// Each text's box, from the font's advance widths and DejaVu's ascent and descent.
std::vector<TextBox> text_boxes(const DrawList& list) {
  std::vector<TextBox> boxes;
  for (const VectorItem& item : list.vector_items()) {
    const auto* t = std::get_if<TextItem>(&item);
    if (!t || t->text.empty()) continue;
    const double w = font().width(t->text, static_cast<float>(t->size));
    if (t->vertical) {  // centred on `at`, turned a quarter counter-clockwise
      boxes.push_back({t->text, t->at.x - 0.5 * t->size, t->at.y - w / 2, t->at.x + 0.5 * t->size, t->at.y + w / 2});
      continue;
    }
    const double x0 = t->at.x - (t->align == Align::center ? w / 2 : t->align == Align::right ? w : 0.0);
    const double baseline = t->at.y + baseline_offset(t->valign, t->size);
    boxes.push_back({t->text, x0, baseline - 0.76 * t->size, x0 + w, baseline + 0.24 * t->size});
  }
  return boxes;
}

// Two texts read as one closer than 2 px side by side ("1.5" "2" as "1.52"); lines of text may touch.
bool overlap(const TextBox& a, const TextBox& b) {
  constexpr double kApart = 2.0, kTouch = 0.5;
  return a.x0 < b.x1 + kApart && b.x0 < a.x1 + kApart && a.y0 < b.y1 - kTouch && b.y0 < a.y1 - kTouch;
}

// Whether the segment ab passes through the box (Liang–Barsky).
bool crosses(Vec2 a, Vec2 b, const LegendMark& m) {
  double t0 = 0, t1 = 1;
  const double p[4] = {-(b.x - a.x), b.x - a.x, -(b.y - a.y), b.y - a.y};
  const double q[4] = {a.x - m.min.x, m.max.x - a.x, a.y - m.min.y, m.max.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

// What is plotted (paths, markers, arrows) that a legend's box covers: the first such item, or "".
std::string covered_by(const DrawList& list, const LegendMark& m) {
  const auto& items = list.vector_items();
  const auto inside = [&](Vec2 p, double r) {
    return p.x + r > m.min.x && p.x - r < m.max.x && p.y + r > m.min.y && p.y - r < m.max.y;
  };
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i >= m.first_item && i < m.end_item) continue;  // the legend's own glyphs
    std::ostringstream what;
    if (const auto* l = std::get_if<PolylineItem>(&items[i])) {
      for (std::size_t k = 0; k + 1 < l->points.size(); ++k)
        if (crosses(l->points[k], l->points[k + 1], m)) {
          what << "a line through (" << l->points[k].x << ", " << l->points[k].y << ")";
          return what.str();
        }
    } else if (const auto* d = std::get_if<DiscItem>(&items[i])) {
      if (inside(d->center, d->radius)) what << "a marker at (" << d->center.x << ", " << d->center.y << ")";
    } else if (const auto* r = std::get_if<RingItem>(&items[i])) {
      if (inside(r->center, 0)) what << "a ring at (" << r->center.x << ", " << r->center.y << ")";
    } else if (const auto* a = std::get_if<ArrowItem>(&items[i])) {
      if (crosses(a->from, a->tip, m)) what << "an arrow from (" << a->from.x << ", " << a->from.y << ")";
    }
    if (!what.str().empty()) return what.str();
  }
  return "";
}

}  // namespace

TEST_CASE("every figure kind at a column, a page and a screen: texts inside, apart, legends off the data") {
  ScratchFolder dir("figure-print");
  for (const char* graph : {"star", "path"})
    REQUIRE(swarmbox_cli({"run", world_path(std::string("consensus_graph_") + graph + ".yaml"), "--out", dir / graph,
                          "--quiet", "--no-plots", "--set", "time.duration=6"})
                .status == cli::kOk);
  REQUIRE(swarmbox_cli({"sweep", world_path("consensus_four_graphs.yaml"), "--out", dir / "sweep1", "--quiet",
                        "--summary-only", "--set", "time.duration=4"})
              .status == cli::kOk);
  REQUIRE(swarmbox_cli({"sweep", world_path("study_flocking_fragmentation.yaml"), "--out", dir / "sweep2", "--quiet",
                        "--summary-only", "--set", "time.duration=2", "--seeds", "1:2"})
              .status == cli::kOk);
  std::size_t kinds = 0;
  for (const PrintSize& size : kSizes) {
    const int w = size.width(), h = size.height();
    const std::vector<Figure> figures = every_kind(dir.path(), w, h);
    kinds = std::max(kinds, figures.size());
    for (const Figure& f : figures) {
      INFO(f.file << " at " << size.width_in << " × " << size.height_in << " in, " << std::string(size.context) << " (" << w << " × "
                  << (f.height ? f.height : h) << " layout px)");
      const double fig_h = f.height ? f.height : h;
      const std::vector<TextBox> boxes = text_boxes(f.list);
      for (const TextBox& b : boxes) {
        INFO("\"" << b.text << "\" at [" << b.x0 << ", " << b.y0 << "; " << b.x1 << ", " << b.y1 << "]");
        CHECK((b.x0 >= -0.5 && b.y0 >= -0.5 && b.x1 <= w + 0.5 && b.y1 <= fig_h + 0.5));
      }
      for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
          INFO("\"" << boxes[i].text << "\" [" << boxes[i].x0 << ", " << boxes[i].y0 << "; " << boxes[i].x1 << ", "
                    << boxes[i].y1 << "] and \"" << boxes[j].text << "\" [" << boxes[j].x0 << ", " << boxes[j].y0
                    << "; " << boxes[j].x1 << ", " << boxes[j].y1 << "]");
          CHECK_FALSE(overlap(boxes[i], boxes[j]));
        }
      for (const LegendMark& m : f.list.legends()) {
        INFO("the legend at [" << m.min.x << ", " << m.min.y << "; " << m.max.x << ", " << m.max.y << "]");
        CHECK(covered_by(f.list, m) == "");
      }
    }
  }
  CHECK(kinds >= 20);
}

TEST_CASE("trajectories.png rings where each pair first touched, and says so in its legend") {
  const auto contact_rings = [](const Figure& f) {
    std::size_t rings = 0;
    for (const VectorItem& item : f.list.vector_items())
      if (const auto* r = std::get_if<RingItem>(&item); r && r->color == colors::collision) ++rings;
    return rings;
  };
  const auto legend_says = [](const Figure& f, const std::string& words) {
    for (const VectorItem& item : f.list.vector_items())
      if (const auto* t = std::get_if<TextItem>(&item); t && t->text == words) return true;
    return false;
  };
  const std::vector<Figure> touched = run_figures("collision_no_repulsion.yaml", {}, 1280, 720);
  CHECK(contact_rings(touched[0]) >= 2);  // the mark and its legend glyph
  CHECK(legend_says(touched[0], "where it touched"));
  const std::vector<Figure> clear = run_figures("unicycle_two_obstacles.yaml", {{"time.duration", "6"}}, 1280, 720);
  CHECK(contact_rings(clear[0]) == 0);
  CHECK_FALSE(legend_says(clear[0], "where it touched"));
}

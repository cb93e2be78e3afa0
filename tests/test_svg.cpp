// Figures as SVG: a draw list's vector items become exactly the expected elements, colour maps
// become an embedded image with the canvas's own colours, real figures give well-formed documents
// with their labels as text, and `run --svg` writes NAME.svg beside each NAME.png.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <regex>
#include <string>
#include <vector>

#include "support.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/font.hpp"
#include "swarmbox/render/image.hpp"
#include "swarmbox/render/svg.hpp"
#include "swarmbox/sim/record.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

// The names of the document's elements in order, and whether every tag was closed in turn (a
// small XML check: declarations, self-closing tags, text between).
struct Elements {
  std::vector<std::string> names;
  bool balanced = true;
};

Elements parse_elements(const std::string& doc) {
  Elements e;
  std::vector<std::string> open;
  for (std::size_t i = doc.find('<'); i != std::string::npos; i = doc.find('<', i)) {
    const std::size_t end = doc.find('>', i);
    if (end == std::string::npos) {
      e.balanced = false;
      break;
    }
    const std::string tag = doc.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty() || tag[0] == '?') continue;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) e.balanced = false;
      if (!open.empty()) open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" /"));
    e.names.push_back(name);
    if (tag.back() != '/') open.push_back(name);
  }
  if (!open.empty()) e.balanced = false;
  // text may not hold a raw '<' or '&' that is not an entity
  if (std::regex_search(doc, std::regex("&(?!amp;|lt;|gt;|quot;)"))) e.balanced = false;
  return e;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + what.size())) ++n;
  return n;
}

std::string decode_base64(const std::string& text) {
  static const std::string kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t bits = 0;
  int n = 0;
  for (char c : text) {
    const std::size_t v = kAlphabet.find(c);
    if (v == std::string::npos) break;  // '='
    bits = bits << 6 | static_cast<std::uint32_t>(v);
    n += 6;
    if (n >= 8) {
      n -= 8;
      out += static_cast<char>((bits >> n) & 0xFF);
    }
  }
  return out;
}

// The PNG embedded in the document's first <image>.
Image embedded_image(const std::string& doc, const fs::path& scratch) {
  const std::string marker = "data:image/png;base64,";
  const std::size_t from = doc.find(marker);
  REQUIRE(from != std::string::npos);
  const std::size_t begin = from + marker.size();
  write_text(scratch, decode_base64(doc.substr(begin, doc.find('"', begin) - begin)));
  return read_png(scratch);
}

const Color kInk{30, 90, 200, 255};

// One call of each kind.
void draw_one_of_each(DrawList& list) {
  list.line({10, 20}, {30.5, 20}, 2, kInk);
  list.polyline({{10, 40}, {20, 50}, {30, 40}}, 2.5, with_alpha(kInk, 0.5));
  list.disc({50, 50}, 6, colors::goal);
  list.circle({70, 50}, 8, 2, colors::axis);
  list.triangle({100, 10}, {110, 30}, {90, 30}, colors::black);
  list.rectangle({120, 10}, {140, 20}, with_alpha(colors::white, 0.92));
  list.arrow({10, 80}, {50, 80}, 1.5, 7, colors::black);
  list.oriented_triangle({150, 60}, 8, 0, kInk);
  Font::standard().draw(list, "x [m] & <y>", {100, 90}, 15, colors::text, Align::center, VAlign::top);
  Font::standard().draw_vertical(list, "y [m]", {20, 60}, 15, colors::text);
}

}  // namespace

TEST_CASE("an SVG of a hand-built draw list has exactly the expected elements") {
  DrawList list;
  list.keep_vector(true);
  draw_one_of_each(list);
  const std::string doc = svg_document(list, 200, 100, colors::background);

  const Elements e = parse_elements(doc);
  CHECK(e.balanced);
  // the background, then one element per call (the arrow: its shaft and head)
  CHECK(e.names == std::vector<std::string>{"svg", "rect", "line", "polyline", "circle", "circle", "polygon", "rect",
                                            "line", "polygon", "polygon", "text", "text"});
  CHECK(doc.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n<svg ", 0) == 0);
  CHECK(doc.find("version=\"1.1\" width=\"200\" height=\"100\" viewBox=\"0 0 200 100\" font-family=\"DejaVu Sans\"") !=
        std::string::npos);
  CHECK(doc.find("<rect x=\"0\" y=\"0\" width=\"200\" height=\"100\" fill=\"#ffffff\"/>") != std::string::npos);
  // flat ends as the canvas draws them; round joins; opacity kept
  CHECK(doc.find(
            "<line x1=\"10\" y1=\"20\" x2=\"30.5\" y2=\"20\" fill=\"none\" stroke=\"#1e5ac8\" stroke-width=\"2\"/>") !=
        std::string::npos);
  CHECK(doc.find("<polyline points=\"10,40 20,50 30,40\" fill=\"none\" stroke=\"#1e5ac8\" stroke-width=\"2.5\" "
                 "stroke-opacity=\"0.502\" stroke-linejoin=\"round\"/>") != std::string::npos);
  CHECK(doc.find("<circle cx=\"50\" cy=\"50\" r=\"6\" fill=\"#d62728\"/>") != std::string::npos);
  CHECK(doc.find("<circle cx=\"70\" cy=\"50\" r=\"8\" fill=\"none\" stroke=\"#3c3c3c\" stroke-width=\"2\"/>") !=
        std::string::npos);
  CHECK(doc.find("<polygon points=\"100,10 110,30 90,30\" fill=\"#000000\"/>") != std::string::npos);
  CHECK(doc.find("<rect x=\"120\" y=\"10\" width=\"20\" height=\"10\" fill=\"#ffffff\" fill-opacity=\"0.922\"/>") !=
        std::string::npos);
  // the arrow's head (7 px long) starts at x = 43, its shaft ends 1.4 px into it
  CHECK(doc.find("<line x1=\"10\" y1=\"80\" x2=\"44.4\" y2=\"80\"") != std::string::npos);
  CHECK(doc.find("<polygon points=\"50,80 43,83.15 43,76.85\" fill=\"#000000\"/>") != std::string::npos);
  // text: escaped, anchored as Font::draw anchors it (top: the baseline 0.76 em below)
  CHECK(doc.find("<text x=\"100\" y=\"101.4\" font-size=\"12.89\" text-anchor=\"middle\" fill=\"#222222\">"
                 "x [m] &amp; &lt;y&gt;</text>") != std::string::npos);
  CHECK(doc.find("<text transform=\"translate(20 60) rotate(-90)\" x=\"0\" y=\"5.4\" font-size=\"12.89\" "
                 "text-anchor=\"middle\" fill=\"#222222\">y [m]</text>") != std::string::npos);
  CHECK(doc.substr(doc.size() - 7) == "</svg>\n");
  // the same list, the same bytes
  CHECK(svg_document(list, 200, 100, colors::background) == doc);
}

TEST_CASE("keeping the vector description leaves the triangles unchanged and is off by default") {
  DrawList plain, kept;
  kept.keep_vector(true);
  draw_one_of_each(plain);
  draw_one_of_each(kept);
  CHECK_FALSE(plain.keeps_vector());
  CHECK(plain.vector_items().empty());
  CHECK(kept.vector_items().size() == 10);  // one per call, the text included
  REQUIRE(plain.vertices().size() == kept.vertices().size());
  CHECK(std::memcmp(plain.vertices().data(), kept.vertices().data(), plain.vertices().size() * sizeof(Vertex)) == 0);
  CHECK_THROWS_AS(svg_document(plain, 200, 100, colors::background), std::logic_error);
  kept.clear();
  CHECK(kept.vector_items().empty());
  CHECK(VectorDrawList().keeps_vector());
}

TEST_CASE("colour-map rectangles are embedded as an image with the canvas's own colours") {
  ScratchFolder dir("svg-colormap");
  DrawList list;
  list.keep_vector(true);
  // two neighbouring cells, banded like the potential field, then a line over them
  list.colormap_rectangle({10, 10}, {42.5, 40}, 0.0, 0.4, 0.9, 0.2, 7);
  list.colormap_rectangle({42.5, 10}, {74, 40}, 0.4, 1.0, 0.6, 0.9, 7);
  list.line({0, 50}, {80, 50}, 1, colors::black);
  const std::string doc = svg_document(list, 96, 64, colors::white);
  CHECK(parse_elements(doc).names == std::vector<std::string>{"svg", "rect", "image", "line"});
  CHECK(doc.find("<image x=\"10\" y=\"10\" width=\"64\" height=\"30\" preserveAspectRatio=\"none\" "
                 "xlink:href=\"data:image/png;base64,") != std::string::npos);
  const Image patch = embedded_image(doc, dir.path() / "patch.png");
  REQUIRE(patch.width == 64);
  REQUIRE(patch.height == 30);

  Image rendered;
  make_canvas(96, 64)->render(list, colors::white, rendered);
  std::size_t differing = 0;
  for (int y = 0; y < patch.height; ++y)
    for (int x = 0; x < patch.width; ++x) {
      const Color a = patch.at(x, y), b = rendered.at(x + 10, y + 10);
      CHECK(a.a == 255);
      differing += std::abs(a.r - b.r) > 2 || std::abs(a.g - b.g) > 2 || std::abs(a.b - b.b) > 2;
    }
  // float against double arithmetic may move a band edge by a pixel here and there
  CHECK(differing <= 3);
}

TEST_CASE("a real figure gives a well-formed SVG with every label as text") {
  const World world = lab_world("unicycle_point_obstacle.yaml", {parse_override("time.duration=3")});
  Record record(world);
  RunOptions options;
  options.observers.push_back(&record);
  const RunResult result = simulate(world, options);

  const Figure trajectories = trajectories_figure(world, record, 960, 540, &result);
  const std::string doc = svg_document(trajectories.list, 960, 540, colors::background);
  const Elements e = parse_elements(doc);
  CHECK(e.balanced);
  std::size_t texts = 0;
  for (const VectorItem& item : trajectories.list.vector_items()) texts += std::holds_alternative<TextItem>(item);
  CHECK(texts > 10);  // ticks, axis titles, legend, title
  CHECK(count(doc, "<text ") == texts);
  CHECK(std::count(e.names.begin(), e.names.end(), "text") == static_cast<std::ptrdiff_t>(texts));
  for (const char* label : {">x [m]</text>", ">y [m]</text>", ">Trajectories</text>", ">start</text>", ">goal</text>"})
    CHECK_MESSAGE(doc.find(label) != std::string::npos, label);
  CHECK(doc.find("rotate(-90)") != std::string::npos);  // the y axis title
  CHECK(count(doc, "<polyline ") >= 1);                 // the robot's path
  CHECK(doc.find("<image") == std::string::npos);       // nothing to rasterize here

  const auto* spec = std::get_if<PotentialFieldSpec>(&world.controller);
  REQUIRE(spec);
  const Figure field = field_figure(world, *spec, record, 960, 540);
  const std::string field_doc = svg_document(field.list, 960, 540, colors::background);
  CHECK(parse_elements(field_doc).balanced);
  CHECK(count(field_doc, "<image ") == 2);  // the bands, then the colour bar
  CHECK(field_doc.find(">U</text>") != std::string::npos);
}

TEST_CASE("run --svg writes NAME.svg beside each figure's PNG") {
  ScratchFolder dir("run-svg");
  const fs::path out = dir.path() / "out";
  const Outcome o = swarmbox_cli({"run", world_path("unicycle_point_obstacle.yaml"), "--out", out.string(),
                                  "--svg", "--size", "640x360", "--set", "time.duration=3"});
  REQUIRE(o.status == cli::kOk);
  std::size_t pngs = 0;
  for (const std::string& name : listing(out)) {
    if (fs::path(name).extension() != ".png") continue;
    ++pngs;
    const fs::path svg = (out / name).replace_extension(".svg");
    CAPTURE(svg.filename().string());
    REQUIRE(fs::exists(svg));
    const std::string doc = read_text(svg);
    CHECK(parse_elements(doc).balanced);
    CHECK(doc.find("viewBox=\"0 0 640 360\"") != std::string::npos);
    CHECK(o.out.find("wrote " + svg.string()) != std::string::npos);
  }
  CHECK(pngs == 4);  // trajectories, positions, velocities, field
  CHECK(fs::exists(out / "trajectories.svg"));
  CHECK(fs::exists(out / "field.svg"));

  // without the flag, none
  const Outcome plain = swarmbox_cli({"run", world_path("unicycle_point_obstacle.yaml"), "--out", out.string(), "-q",
                                      "--size", "640x360", "--set", "time.duration=3"});
  REQUIRE(plain.status == cli::kOk);
  for (const std::string& name : listing(out)) CHECK(fs::path(name).extension() != ".svg");
}

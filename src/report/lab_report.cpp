#include "swarmbox/report/lab_report.hpp"

#include "swarmbox/report/print_figures.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "outputs/html_page.hpp"
#include "report_appendix.hpp"
#include "report_notes.hpp"
#include "report_style.hpp"
#include "swarmbox/report/law_description.hpp"
#include "swarmbox/report/print_figures.hpp"
#include "swarmbox/report/tex_mathml.hpp"
#include "swarmbox/version.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxTableColumns = 8;
constexpr std::size_t kMaxTableRows = 24;  // a study of hundreds of runs: its sweep.csv has them all
constexpr double kFigurePrintWidth = 3.35;  // inches: half of A4's text width, less the gap

// A PNG's width in inches, from IHDR and pHYs (100 dpi when it states none).
double png_inches(const std::string& bytes) {
  const auto be32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  if (bytes.size() < 24 || bytes.compare(12, 4, "IHDR") != 0) return 0.0;
  const double width = be32(16);
  double dpi = 100.0;
  if (const std::size_t p = bytes.find("pHYs"); p != std::string::npos && p + 13 <= bytes.size() && bytes[p + 12] == 1)
    dpi = be32(p + 4) * 0.0254;  // pixels per metre
  return dpi > 0 ? width / dpi : 0.0;
}

struct PlacedFigure {
  fs::path file;
  std::string svg;  // drawn again for print (print_figures.hpp); empty: the run's PNG, `raster_because`
  std::string raster_because;
  bool wide = false;  // across the page
  std::size_t source = 0;
  std::string what;     // "positions over time"
  std::string context;  // "Consensus on the path P4, N = 4, k = 1" (HTML)
  int number = 0;
};

// What a figure shows, from its file name.
std::string what_of(const std::string& name, const World& world, const std::vector<std::string>& keys) {
  bool unicycles = !world.robots.empty();
  for (const Robot& r : world.robots) unicycles = unicycles && r.model == Model::unicycle;
  static const std::map<std::string, std::string> known{
      {"trajectories.png", "the robots' trajectories in the plane"},
      {"positions.png", "the robots' positions over time"},
      {"field.png", "the potential field U, its descent direction −∇U and the paths"},
      {"disagreement.png", "the disagreement over time (log scale), measured beside the predicted decay"},
      {"components.png", "connected components and minimum separation over time"},
      {"lattice.png", "Olfati-Saber's lattice measures over time"},
      {"metrics.png", "the world's own metrics over time"},
      {"filmstrip.png", "frames of the run's video at the times shown"},
      {"compare_trajectories.png", "every run's trajectories"},
      {"compare_positions.png", "positions over time, a panel per run"},
      {"compare_velocities.png", "velocities over time, a panel per run"},
      {"compare_disagreement.png", "every run's disagreement beside its predicted rate"},
      {"compare_metrics.png", "every run's metrics over time"},
      {"sweep_heatmap.png", "the outcome over both swept keys"}};
  if (name == "velocities.png") return unicycles ? "the robots' speeds and headings over time" : "the robots' velocities over time";
  if (name == "sweep.png") {
    std::string k;
    for (const std::string& key : keys) k += (k.empty() ? "" : ", ") + key;
    return "outcomes against " + (k.empty() ? std::string("the swept key") : k) + ", across seeds";
  }
  if (const auto at = known.find(name); at != known.end()) return at->second;
  std::string stem = fs::path(name).stem().string();
  std::replace(stem.begin(), stem.end(), '_', ' ');
  return stem;
}

// "N = 4, k = 1": the robots and the law's first two gains, for captions.
std::string key_parameters(const World& world) {
  const LawDescription law = describe_law(world);
  // the world's name often says N already ("All-to-all consensus, N = 5")
  std::string out = world.name.find("N = ") == std::string::npos ? "N = " + std::to_string(world.robots.size()) : "";
  int taken = 0;
  for (const ParameterRow& p : law.parameters) {
    if (taken == 2 || p.symbol.empty() || p.symbol == "N" || p.symbol == "g" || p.symbol == "\\Delta t" ||
        p.symbol == "T" || p.value.find(',') != std::string::npos)
      continue;
    if (!out.empty()) out += ", ";
    out += symbol_html(p.symbol) + " = " + html::escape(p.value);
    ++taken;
  }
  return out;
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read the figure " + file.string());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The bytes as a data: URI of that media type.
std::string data_uri_of(const std::string& bytes, const std::string& media_type) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:" + media_type + ";base64,";
  out.reserve(out.size() + bytes.size() * 4 / 3 + 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += alphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string data_uri(const fs::path& picture) {
  const std::string bytes = read_bytes(picture);
  return data_uri_of(bytes, bytes.rfind("\xff\xd8", 0) == 0 ? "image/jpeg" : "image/png");
}

// A folder's label in the notes' paths and in errors: its name.
std::string folder_name(const fs::path& folder) {
  const fs::path clean = folder.lexically_normal();
  return (clean.filename().empty() ? clean.parent_path() : clean).filename().string();
}

bool ends_with_path(const fs::path& full, const fs::path& tail) {
  auto f = std::vector<fs::path>(full.begin(), full.end());
  auto t = std::vector<fs::path>(tail.begin(), tail.end());
  while (!t.empty() && (t.back().empty())) t.pop_back();
  if (t.empty() || t.size() > f.size()) return false;
  return std::equal(t.rbegin(), t.rend(), f.rbegin());
}

class Document {
 public:
  explicit Document(const LabReportInput& in) : in_(in) {
    for (std::size_t s = 0; s < in.sources.size(); ++s) {
      const ReportSource& src = in.sources[s];
      // figures printed a column wide first, two abreast, then those across the page
      std::vector<std::string> order = src.figures;
      if (in_.print_figures)
        std::stable_partition(order.begin(), order.end(), [](const std::string& f) { return !print_size(f).full_width; });
      for (const std::string& f : order) add_figure(s, src.folder / f, src.world, "");
    }
    if (!in.notes.empty()) {
      notes_ = std::make_unique<Notes>(in.notes, in.notes_file.filename().string());
      resolve_notes();
    }
    number_figures();
  }

  std::string html() const {
    std::string body = title_block();
    body += notes_before_any_figure();
    for (std::size_t s = 0; s < in_.sources.size(); ++s) body += source_section(s);
    body += appendix();
    return page(body);
  }

  std::size_t figure_count() const { return figures_.size(); }

  std::vector<std::string> raster_figures() const {
    std::vector<std::string> out;
    for (std::size_t i : print_order_) {
      const PlacedFigure& f = figures_[i];
      if (in_.print_figures && f.svg.empty())
        out.push_back("Figure " + std::to_string(f.number) + " (" + folder_name(f.file.parent_path()) + "/" +
                      f.file.filename().string() + ") is the run's PNG: " + f.raster_because);
    }
    return out;
  }

  double smallest_print_scale() const {
    double smallest = 1.0;
    for (const PlacedFigure& f : figures_)
      if (const double inches = f.svg.empty() ? png_inches(read_bytes(f.file)) : 0; inches > 0)
        smallest = std::min(smallest, kFigurePrintWidth / inches);
    return smallest;
  }

 private:
  void add_figure(std::size_t s, const fs::path& file, const World& world, const std::string& run_label) {
    const ReportSource& src = in_.sources[s];
    PlacedFigure f;
    f.file = file;
    f.source = s;
    f.what = what_of(file.filename().string(), world, src.swept_keys);
    if (in_.print_figures) {
      f.svg = in_.print_figures->svg(file, f.raster_because);
      if (!f.svg.empty()) f.wide = print_size(file.filename().string()).full_width;
    }
    std::string name = html::escape(world.name);
    if (src.sweep && run_label.empty()) {
      std::string labels;
      for (const std::string& v : src.swept_values) labels += (labels.empty() ? "" : "; ") + v;
      f.context = name + " (" + html::escape(labels) + ")";
    } else {
      const std::string parameters = key_parameters(world);
      f.context = (run_label.empty() ? name : html::escape(run_label) + ", " + name) + (parameters.empty() ? "" : ", " + parameters);
    }
    figures_.push_back(f);
  }

  // Each image of the notes: a figure of the report, a figure of one of a sweep's runs (added to
  // the report), or a picture of the students' own beside the notes.
  void resolve_notes() {
    const fs::path dir = in_.notes_file.parent_path();
    for (std::size_t p = 0; p < notes_->part_count(); ++p)
      for (const NotesImage& image : notes_->images(p))
        if (const int index = resolve(image, dir); index >= 0) url_figure_[image.url] = static_cast<std::size_t>(index);
  }

  [[noreturn]] void notes_error(const NotesImage& image, const std::string& problem) const {
    throw std::invalid_argument(in_.notes_file.string() + ":" + std::to_string(image.line) + ":" +
                                std::to_string(image.column) + ": ![](" + image.url + ") " + problem);
  }

  int resolve(const NotesImage& image, const fs::path& dir) {
    const fs::path url(image.url);
    if (image.url.empty()) notes_error(image, "names no file");
    if (url.is_absolute() || image.url.find("://") != std::string::npos)
      notes_error(image, "must name a figure by a relative path (the report keeps no machine's paths)");
    std::error_code ec;
    const fs::path here = fs::weakly_canonical(dir / url, ec);
    // a figure the report has, by its path or by the end of it
    std::vector<int> matches;
    for (std::size_t i = 0; i < figures_.size(); ++i) {
      const fs::path f = fs::weakly_canonical(figures_[i].file, ec);
      if (f == here) return static_cast<int>(i);
      const fs::path named = fs::path(folder_name(in_.sources[figures_[i].source].folder)) / figures_[i].file.filename();
      if (ends_with_path(named, url)) matches.push_back(static_cast<int>(i));
    }
    if (matches.size() == 1) return matches[0];
    if (matches.size() > 1) {
      std::string which;
      for (int m : matches)
        which += (which.empty() ? "" : ", ") + folder_name(in_.sources[figures_[m].source].folder) + "/" +
                 figures_[m].file.filename().string();
      notes_error(image, "is in several of the report's folders: name one, " + which);
    }
    // a figure of one of a sweep's runs: "P4/positions.png", "sweep/3_path_P4/positions.png"
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (std::size_t s = 0; s < in_.sources.size(); ++s)
      for (std::size_t r = 0; r < in_.sources[s].runs.size(); ++r) {
        const ReportSource::Run& run = in_.sources[s].runs[r];
        const fs::path folder = run.run.folder;
        if (std::find(run.figures.begin(), run.figures.end(), url.filename().string()) == run.figures.end()) continue;
        const fs::path full = fs::path(folder_name(in_.sources[s].folder)) / folder_name(folder) / url.filename();
        const fs::path by_label = fs::path(run.label) / url.filename();
        if (fs::weakly_canonical(folder / url.filename(), ec) == here || ends_with_path(full, url) || by_label == url)
          runs.emplace_back(s, r);
      }
    if (runs.size() == 1) {
      const auto [s, r] = runs[0];
      const ReportSource::Run& run = in_.sources[s].runs[r];
      add_figure(s, run.run.folder / url.filename(), run.run.world, run.label);
      return static_cast<int>(figures_.size() - 1);
    }
    if (runs.size() > 1) notes_error(image, "is a figure of several runs: name its run's folder too, e.g. RUN/" + url.filename().string());
    if (fs::is_regular_file(dir / url, ec)) {
      // a picture of the students' own: PNG or JPEG by its bytes, not by its name
      const std::string head = read_bytes(dir / url).substr(0, 8);
      if (head.rfind("\x89PNG\r\n\x1a\n", 0) != 0 && head.rfind("\xff\xd8\xff", 0) != 0)
        notes_error(image, "is neither a figure of the report nor a PNG or JPEG picture");
      own_pictures_[image.url] = dir / url;
      return -1;
    }
    std::string known;
    for (const PlacedFigure& f : figures_)
      known += (known.empty() ? "" : ", ") + folder_name(in_.sources[f.source].folder) + "/" + f.file.filename().string();
    notes_error(image, "names no figure of the report (its figures: " + known + ") and no file beside the notes");
  }

  // Figures numbered in the order they print: each folder's own, then those its notes added.
  void number_figures() {
    std::vector<std::size_t> order(figures_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return figures_[a].source < figures_[b].source; });
    for (std::size_t k = 0; k < order.size(); ++k) figures_[order[k]].number = static_cast<int>(k + 1);
    print_order_ = order;
    // a part naming no figure follows the part before it
    int carried = -1;
    for (std::size_t p = 0; notes_ && p < notes_->part_count(); ++p) {
      int after = -1;
      for (const NotesImage& image : notes_->images(p))
        if (const auto at = url_figure_.find(image.url); at != url_figure_.end())
          after = std::max(after, figures_[at->second].number);
      carried = after >= 0 ? after : carried;
      part_after_.push_back(carried);
    }
    if (!notes_) return;
    for (std::size_t p = 0; p < notes_->part_count(); ++p)
      if (part_after_[p] < 0) leading_ += part_html(p);
  }

  std::string part_html(std::size_t p) const {
    return "<div class=\"notes\">" +
           notes_->part_html(p, [&](const std::string& url) -> std::string {
             if (const auto own = own_pictures_.find(url); own != own_pictures_.end())
               return "<img class=\"own\" alt=\"\" src=\"" + data_uri(own->second) + "\">";
             const PlacedFigure& f = figures_.at(url_figure_.at(url));
             return "<a href=\"#figure-" + std::to_string(f.number) + "\">Figure " + std::to_string(f.number) + "</a>";
           }) +
           "</div>\n";
  }

  std::string notes_after(int number) const {
    std::string out;
    for (std::size_t p = 0; notes_ && p < notes_->part_count(); ++p)
      if (part_after_[p] == number) out += part_html(p);
    return out;
  }

  std::string notes_before_any_figure() const { return leading_; }

  std::string title_block() const {
    const ReportSpec& spec = in_.spec;
    std::string title = spec.title;
    if (title.empty()) title = in_.sources.size() == 1 ? in_.sources[0].world.name : "swarmbox report";
    std::string out = "<header class=\"title\">\n<h1>" + html::escape(title) + "</h1>\n";
    if (!spec.authors.empty()) {
      std::string names;
      for (std::size_t i = 0; i < spec.authors.size(); ++i)
        names += (i == 0 ? "" : i + 1 == spec.authors.size() ? " and " : ", ") + html::escape(spec.authors[i]);
      out += "<p class=\"authors\">" + names + "</p>\n";
    }
    std::string meta;
    if (!spec.course.empty()) meta += html::escape(spec.course);
    meta += (meta.empty() ? "" : " · ") + html::escape(in_.date);
    out += "<p class=\"meta\">" + meta + "</p>\n";
    std::string contents;
    for (std::size_t s = 0; s < in_.sources.size(); ++s)
      contents += "<li>" + html::escape(title_of(s)) + "</li>";
    if (in_.sources.size() > 1) out += "<ol class=\"contents\">" + contents + "</ol>\n";
    return out + "</header>\n";
  }

  // A sweep's base world, its swept keys said so: the network row of a network sweep is not the runs'.
  LawDescription law_of(std::size_t s) const {
    const ReportSource& src = in_.sources[s];
    LawDescription law = describe_law(src.world);
    // a sweep over the law itself: the base world's law is not what ran, so neither its title,
    // its equations nor its own parameters are the section's
    for (std::size_t k = 0; k < src.swept_keys.size(); ++k) {
      const std::string& key = src.swept_keys[k];
      if (key != "controller" && key != "controller.type") continue;
      const LawDescription setting = describe_law(without_law(src.world));
      law.title = "swept over its runs, " + key + " = " + (k < src.swept_values.size() ? src.swept_values[k] : "");
      law.equations.clear();
      law.parameters = setting.parameters;
      break;
    }
    for (const std::string& key : src.swept_keys) {
      if (key == "controller" || key == "controller.type") continue;
      if (key == "network")
        law.parameters.erase(std::remove_if(law.parameters.begin(), law.parameters.end(), [](const ParameterRow& p) {
                               return p.meaning.find("network") != std::string::npos || p.meaning.find("message") != std::string::npos;
                             }), law.parameters.end());
      const std::size_t k = static_cast<std::size_t>(&key - src.swept_keys.data());
      law.parameters.push_back({"", "swept", "", key + ": " + (k < src.swept_values.size() ? src.swept_values[k] : "")});
    }
    return law;
  }

  static World without_law(World w) {
    w.controller = NoController{};
    return w;
  }

  std::string law_block(std::size_t s) const {
    const LawDescription law = law_of(s);
    // the first section with the same law shows it; later ones name only what differs
    for (std::size_t e = 0; e < s; ++e) {
      const LawDescription earlier = law_of(e);
      if (earlier.title != law.title || earlier.equations != law.equations) continue;
      std::vector<std::string> changes;
      for (const ParameterRow& p : law.parameters) {
        const auto same = std::find_if(earlier.parameters.begin(), earlier.parameters.end(), [&](const ParameterRow& q) {
          return q.symbol == p.symbol && q.meaning == p.meaning;
        });
        if (same == earlier.parameters.end() || same->value != p.value)
          changes.push_back(p.value.empty()    ? html::escape(p.meaning)  // "all-to-all network"
                            : p.symbol.empty() ? html::escape(p.meaning) + ": " + html::escape(p.value)
                                               : symbol_html(p.symbol) + " = " + html::escape(p.value) +
                                                     (p.unit.empty() ? "" : " " + html::escape(p.unit)));
      }
      std::string out = "<p class=\"law\">The law of Section " + std::to_string(e + 1) + " (" + html::escape(law.title) + ")";
      if (changes.empty()) return out + ", with the same parameters.</p>\n";
      out += ", with ";
      for (std::size_t i = 0; i < changes.size(); ++i) out += (i ? ", " : "") + changes[i];
      return out + ".</p>\n";
    }
    std::string out = "<p class=\"law\">The law: " + html::escape(law.title) + ".</p>\n";
    for (const std::string& eq : law.equations) out += "<div class=\"equation\">" + tex_to_mathml(eq, true) + "</div>\n";
    std::string rows;
    for (const ParameterRow& p : law.parameters)
      rows += "<tr><td class=\"sym\">" + symbol_html(p.symbol) + "</td><td class=\"num\">" + html::escape(p.value) +
              "</td><td>" + html::escape(p.unit) + "</td><td>" + html::escape(p.meaning) + "</td></tr>";
    return out + "<table class=\"data params\"><caption>Parameters</caption><tr><th>symbol</th><th>value</th><th>unit</th><th>meaning</th></tr>" +
           rows + "</table>\n";
  }

  std::string verdicts_block(std::size_t s) const {
    const ReportSource& src = in_.sources[s];
    if (src.sweep) return sweep_table(src);
    std::string out;
    if (const auto v = src.summary.find("verdicts"); v != src.summary.end() && v->is_array()) {
      out += "<ul class=\"verdicts\">";
      for (const Json& line : *v)
        if (line.is_string()) out += "<li>" + html::escape(tidy_numbers(line.get<std::string>())) + "</li>";
      out += "</ul>\n";
    }
    if (const auto w = src.summary.find("warnings"); w != src.summary.end() && w->is_array() && !w->empty()) {
      out += "<ul class=\"warnings\">";
      for (const Json& line : *w)
        if (line.is_string()) out += "<li>warning: " + html::escape(tidy_numbers(line.get<std::string>())) + "</li>";
      out += "</ul>\n";
    }
    return out;
  }

  static const std::vector<std::pair<std::string, std::string>>& known_outcomes() {
    static const std::vector<std::pair<std::string, std::string>> known{
        {"lambda2", symbol_html("\\lambda_2")},
        {"rate_continuous", symbol_html("k \\lambda_2") + " [1/s]"},
        {"rate_discrete", "predicted rate [1/s]"},
        {"measured_rate", "measured rate [1/s]"},
        {"time_to_consensus", "time to consensus [s]"},
        {"final_disagreement", "final disagreement [m]"},
        {"collisions", "contacts"},
        {"min_clearance", "min. clearance [m]"}};
    return known;
  }

  // A study over seeds: sweep_stats.csv, each grid point's mean and 95% interval of each outcome.
  std::string stats_table(const ReportSource& src) const {
    const auto& h = src.stats_header;
    const auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
    };
    std::vector<std::pair<std::string, std::string>> shown;
    for (const auto& [name, header] : known_outcomes())
      if (column(name + "_mean") < h.size() && shown.size() < kMaxTableColumns - 2) shown.emplace_back(name, header);
    std::string out = "<table class=\"data results num\"><caption>Results: mean [95% interval] over " +
                      std::to_string(src.seeds) +
                      " seeds, or over the n of them that reached a quantity where fewer did</caption><tr><th>" + html::escape(src.swept_keys.empty() ? "" : src.swept_keys[0]) +
                      "</th><th>runs</th>";
    for (const auto& s : shown) out += "<th>" + s.second + "</th>";
    out += "</tr>";
    const std::size_t label = column("label"), runs = column("runs");
    for (std::size_t r = 0; r < src.stats_rows.size() && r < kMaxTableRows; ++r) {
      const auto& row = src.stats_rows[r];
      const auto at = [&](std::size_t c) { return c < row.size() ? row[c] : std::string(); };
      out += "<tr><td>" + html::escape(at(label)) + "</td><td>" + html::escape(at(runs)) + "</td>";
      for (const auto& s : shown) {
        const std::string mean = at(column(s.first + "_mean"));
        out += "<td>" + cell(mean);
        const std::string lo = at(column(s.first + "_ci95_low")), hi = at(column(s.first + "_ci95_high"));
        if (!lo.empty() && !mean.empty() && cell(lo) != cell(hi))  // no spread across seeds: the mean says it
          out += " [" + cell(lo) + ", " + cell(hi) + "]";
        // a statistic over a subset says so: "(n = 2 of 10)", never the seeds' count alone
        if (const std::string n = at(column(s.first + "_n")); !mean.empty() && !n.empty() && n != at(runs))
          out += " <span class=\"n\">(n = " + html::escape(n) + " of " + html::escape(at(runs)) + ")</span>";
        out += "</td>";
      }
      out += "</tr>";
    }
    if (src.stats_rows.size() > kMaxTableRows)
      out += "<tr><td colspan=\"" + std::to_string(shown.size() + 2) + "\">… and " +
             std::to_string(src.stats_rows.size() - kMaxTableRows) + " more, in sweep_stats.csv</td></tr>";
    return out + "</table>\n";
  }

  // sweep.csv as a table: the run's label, then its outcomes under symbols and units.
  std::string sweep_table(const ReportSource& src) const {
    if (!src.stats_rows.empty()) return stats_table(src);
    const auto& known = known_outcomes();
    static const std::vector<std::string> skipped{"run", "label", "folder", "error", "verdict", "rate_comparable",
                                                  "blocked_at", "nothing_to_agree_on", "collided", "seed", "robots"};
    const auto& h = src.table_header;
    std::vector<std::size_t> columns;
    std::vector<std::string> headers;
    const auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
    };
    for (const auto& [name, header] : known)
      if (column(name) < h.size() && columns.size() < kMaxTableColumns) {
        columns.push_back(column(name));
        headers.push_back(header);
      }
    for (std::size_t c = 0; c < h.size() && columns.size() < kMaxTableColumns; ++c) {
      const bool taken = std::find(columns.begin(), columns.end(), c) != columns.end();
      const bool key = std::find(src.swept_keys.begin(), src.swept_keys.end(), h[c]) != src.swept_keys.end();
      const bool skip = std::find(skipped.begin(), skipped.end(), h[c]) != skipped.end();
      const bool listed = std::any_of(known.begin(), known.end(), [&](const auto& k) { return k.first == h[c]; });
      if (!taken && !key && !skip && !listed) {
        columns.push_back(c);
        std::string label = h[c];
        std::replace(label.begin(), label.end(), '_', ' ');
        headers.push_back(html::escape(label));
      }
    }
    std::string out = "<table class=\"data results num\"><caption>Results of each run</caption><tr><th>run</th>";
    for (const std::string& hd : headers) out += "<th>" + hd + "</th>";
    out += "</tr>";
    const std::size_t label = column("label");
    for (std::size_t r = 0; r < src.table_rows.size(); ++r) {
      const auto& row = src.table_rows[r];
      if (r == kMaxTableRows) {
        out += "<tr><td colspan=\"" + std::to_string(columns.size() + 1) + "\">… and " +
               std::to_string(src.table_rows.size() - r) + " more runs, in sweep.csv</td></tr>";
        break;
      }
      out += "<tr><td>" + html::escape(label < row.size() ? row[label] : "") + "</td>";
      for (std::size_t c : columns) out += "<td>" + cell(row[c]) + "</td>";
      out += "</tr>";
    }
    return out + "</table>\n";
  }

  static std::string cell(const std::string& text) {
    if (text.empty()) return "—";
    if (text == "true") return "yes";
    if (text == "false") return "no";
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end && *end == '\0' && text.find_first_of(".eE") != std::string::npos) return significant(v);
    return html::escape(text);
  }

  std::string source_section(std::size_t s) const {
    const ReportSource& src = in_.sources[s];
    const std::string heading = std::to_string(s + 1) + ". " + title_of(s);
    std::string out = "<section class=\"source\">\n<h2>" + html::escape(heading) + "</h2>\n";
    out += "<p class=\"setting\">" + setting_sentence(src) + "</p>\n";
    out += law_block(s);
    out += verdicts_block(s);
    out += "<div class=\"figures\">\n";
    for (std::size_t i : print_order_) {
      const PlacedFigure& f = figures_[i];
      if (f.source != s) continue;
      out += "<figure id=\"figure-" + std::to_string(f.number) + "\"" + (f.wide ? " class=\"wide\"" : "") +
             "><img alt=\"" + html::escape(f.what) + "\" src=\"" +
             (f.svg.empty() ? data_uri(f.file) : data_uri_of(f.svg, "image/svg+xml")) + "\"><figcaption><b>Figure " + std::to_string(f.number) + ":</b> " + html::escape(f.what) +
             "; " + f.context + ".</figcaption></figure>\n";
      if (const std::string notes = notes_after(f.number); !notes.empty())
        out += "</div>\n" + notes + "<div class=\"figures\">\n";
    }
    out += "</div>\n</section>\n";
    return out;
  }

  // A section's own title: its world's name, a sweep's keys after it, and its folder when another
  // section would read the same (two runs of one world, a sweep beside its base run).
  std::string title_of(std::size_t s) const {
    const auto plain = [&](std::size_t k) {
      const ReportSource& src = in_.sources[k];
      std::string t = src.world.name.empty() ? folder_name(src.folder) : src.world.name;
      if (src.sweep) {
        std::string keys;
        for (const std::string& key : src.swept_keys) keys += (keys.empty() ? "" : ", ") + key;
        t += ": a sweep of " + (keys.empty() ? std::string("seeds") : keys);
      }
      return t;
    };
    const std::string mine = plain(s);
    for (std::size_t k = 0; k < in_.sources.size(); ++k)
      if (k != s && plain(k) == mine) return mine + " (" + folder_name(in_.sources[s].folder) + ")";
    return mine;
  }

  std::string setting_sentence(const ReportSource& src) const {
    const World& w = src.world;
    std::string out;
    if (src.sweep) {
      std::string keys;
      for (const std::string& k : src.swept_keys) keys += (keys.empty() ? "" : ", ") + k;
      out = "A sweep of " + html::escape(keys) + " over " + std::to_string(src.table_rows.size()) + " runs: ";
      for (std::size_t k = 0; k < src.swept_values.size(); ++k)
        out += (k ? "; " : "") + html::escape(src.swept_keys[k]) + " = " + html::escape(src.swept_values[k]);
      if (src.seeds > 1) out += ", each with " + std::to_string(src.seeds) + " seeds";
      out += ". ";
    }
    const std::string file = w.source.empty() ? "" : fs::path(w.source).filename().string();
    out += std::to_string(w.robots.size()) + " robot" + (w.robots.size() == 1 ? "" : "s") + ", " +
           html::escape(significant(w.time.duration)) + " s at Δt = " + html::escape(significant(w.time.dt)) + " s, seed " +
           std::to_string(w.seed) + "; folder " + html::escape(folder_name(src.folder)) + ".";
    (void)file;
    return out;
  }

  std::string appendix() const {
    std::string out = "<section class=\"appendix\">\n<h2>Appendix: the runs' summaries</h2>\n";
    std::vector<std::pair<std::string, const Json*>> glance;
    for (const ReportSource& src : in_.sources) {
      if (!src.sweep) glance.emplace_back(src.world.name, &src.summary);
      for (const ReportSource::Run& r : src.runs) glance.emplace_back(r.label, &r.run.summary);
    }
    const std::size_t empty = out.size();
    out += runs_glance_html(glance);
    for (std::size_t s = 0; s < in_.sources.size(); ++s) {
      const ReportSource& src = in_.sources[s];
      const std::string tables = src.sweep ? sweep_appendix_html(src) : run_appendix_html(src.summary);
      if (tables.empty()) continue;  // the glance said it all
      out += "<h3>A." + std::to_string(s + 1) + " " + html::escape(title_of(s)) + "</h3>\n<div class=\"tables\">\n" +
             tables + "</div>\n";
    }
    if (out.size() == empty) return "";  // a study that kept no run folders: its table said it all
    return out + "</section>\n";
  }

  std::string page(const std::string& body) const {
    std::string footer = "swarmbox " + std::string(SWARMBOX_VERSION_STRING) + " · " + in_.date;
    if (!in_.spec.course.empty()) footer += " · " + in_.spec.course;
    std::string title = in_.spec.title.empty() ? "swarmbox report" : in_.spec.title;
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n" + std::string(kReportGenerator) +
           "\n"
           // nothing but the page itself: no script, no fetch (its figures are data: URIs); Chromium's
           // own switch for scripts also stops it printing, so the page says it
           "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'\">\n<title>" + html::escape(title) +
           "</title>\n<style>\n" + report_stylesheet(footer) + "</style>\n</head>\n<body>\n" + body +
           "<footer class=\"screen-only\">" + html::escape(footer) + "</footer>\n</body>\n</html>\n";
  }

  const LabReportInput& in_;
  std::vector<PlacedFigure> figures_;
  std::vector<std::size_t> print_order_;
  std::unique_ptr<Notes> notes_;
  std::vector<int> part_after_;  // per notes part: the figure number it follows, or −1 (before all)
  std::map<std::string, fs::path> own_pictures_;  // the notes' own images, by their url
  std::map<std::string, std::size_t> url_figure_;  // the notes' images that are figures
  std::string leading_;                             // the notes' parts before any figure they name
};

std::string last_name(const std::string& author) {
  std::istringstream words(author);
  std::string last;
  for (std::string w; words >> w;) last = w;
  // the file name in ASCII capitals: accents dropped (É → E), other characters left out
  static const std::map<std::string, char> accents{
      {"à", 'A'}, {"á", 'A'}, {"â", 'A'}, {"ä", 'A'}, {"ã", 'A'}, {"å", 'A'}, {"ç", 'C'}, {"è", 'E'}, {"é", 'E'},
      {"ê", 'E'}, {"ë", 'E'}, {"ì", 'I'}, {"í", 'I'}, {"î", 'I'}, {"ï", 'I'}, {"ñ", 'N'}, {"ò", 'O'}, {"ó", 'O'},
      {"ô", 'O'}, {"ö", 'O'}, {"õ", 'O'}, {"ø", 'O'}, {"ù", 'U'}, {"ú", 'U'}, {"û", 'U'}, {"ü", 'U'}, {"ý", 'Y'},
      {"ÿ", 'Y'}, {"À", 'A'}, {"Á", 'A'}, {"Â", 'A'}, {"Ä", 'A'}, {"Ç", 'C'}, {"È", 'E'}, {"É", 'E'}, {"Ê", 'E'},
      {"Ë", 'E'}, {"Î", 'I'}, {"Ï", 'I'}, {"Ñ", 'N'}, {"Ô", 'O'}, {"Ö", 'O'}, {"Ù", 'U'}, {"Ú", 'U'}, {"Û", 'U'},
      {"Ü", 'U'}, {"ß", 'S'}};
  std::string out;
  for (std::size_t i = 0; i < last.size();) {
    const unsigned char c = static_cast<unsigned char>(last[i]);
    if (c < 0x80) {
      if (std::isalnum(c) || c == '-') out += static_cast<char>(std::toupper(c));
      ++i;
      continue;
    }
    const std::size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
    if (const auto a = accents.find(last.substr(i, len)); a != accents.end()) out += a->second;
    i += len;
  }
  return out;
}

}  // namespace

LabReport lab_report(const LabReportInput& input) {
  if (input.sources.empty()) throw std::invalid_argument("a report needs at least one run or sweep folder");
  const Document doc(input);
  return {doc.html(), doc.figure_count(), doc.smallest_print_scale(), doc.raster_figures()};
}

std::string report_file_name(const ReportSpec& spec, const std::vector<ReportSource>& sources,
                             const std::string& extension) {
  if (spec.authors.empty()) return "report." + extension;
  std::string lab = spec.lab;
  if (lab.empty() && !sources.empty()) {
    const ControllerSpec& c = sources[0].world.controller;
    lab = std::holds_alternative<PotentialFieldSpec>(c) ? "Navigation"
          : std::holds_alternative<ConsensusSpec>(c)    ? "Consensus"
          : std::holds_alternative<FlockingSpec>(c)     ? "Flocking"
                                                        : "Report";
  }
  std::string name = "BE_" + lab;
  std::string first;
  for (const std::string& a : spec.authors)
    if (const std::string last = last_name(a); !last.empty()) {
      if (first.empty()) first = name + "_" + last;
      name += "_" + last;
    }
  // a file's name has at most 255 bytes: past 120, the first author "et al." (never a name the
  // disk refuses after Chromium printed), and a single name cut to fit
  constexpr std::size_t kLongestStem = 120;
  if (name.size() > kLongestStem) name = first.substr(0, kLongestStem - 6) + "_et_al";
  return name + "." + extension;
}

}  // namespace swarmbox

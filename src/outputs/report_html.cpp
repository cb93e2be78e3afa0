#include "swarmbox/outputs/report_html.hpp"

#include <filesystem>
#include <sstream>

#include "html_page.hpp"
#include "summary_tables.hpp"
#include "swarmbox/outputs/verdicts.hpp"
#include "report/report_appendix.hpp"
#include "swarmbox/report/law_description.hpp"
#include "swarmbox/report/tex_mathml.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

std::string lines_html(const std::vector<std::string>& lines, const std::string& kind, const std::string& none) {
  if (lines.empty()) return "<p class=\"none\">" + html::escape(none) + "</p>\n";
  std::string out = "<ul class=\"lines " + kind + "\">\n";
  for (const std::string& l : lines) out += "<li>" + html::escape(l) + "</li>\n";
  return out + "</ul>\n";
}

std::string world_html(const std::string& yaml) {
  if (yaml.empty()) return "<p class=\"none\">This world was built in code, not read from YAML.</p>\n";
  return "<pre>" + html::escape(yaml) + "</pre>\n";
}

std::string link(const std::string& href, const std::string& text) {
  return "<a href=\"" + html::escape(href) + "\">" + html::escape(text) + "</a>";
}

std::string name_of(const fs::path& p) {
  return p.filename().string();
}

// What a reader needs to place the run: file, controller, physics, size, time, seed, overrides.
std::string run_subtitle(const World& world) {
  std::ostringstream out;
  if (!world.source.empty()) out << world.source << " · ";
  out << "controller " << driver_of(world);
  if (const std::string note = unused_law_note(world); !note.empty()) out << " (" << note << ")";
  out << " · physics " << to_string(world.physics) << " · "
      << world.robots.size() << " robot" << (world.robots.size() == 1 ? "" : "s") << " · " << world.time.duration
      << " s at dt = " << world.time.dt << " s · seed " << world.seed;
  for (const std::string& s : world.sets) out << " · --set " << s;
  return out.str();
}

std::string header_html(const std::string& title, const std::string& subtitle) {
  return "<header>\n<h1>" + html::escape(title) + "</h1>\n<p class=\"subtitle\">" + html::escape(subtitle) +
         "</p>\n</header>\n";
}

// The law as the lab report shows it: its equations and a table of its parameters.
std::string law_html(const World& world) {
  const LawDescription law = describe_law(world);
  std::string out = "<p>" + html::escape(law.title) + "</p>\n";
  for (const std::string& eq : law.equations) out += tex_to_mathml(eq, true) + "\n";
  std::string rows;
  for (const ParameterRow& p : law.parameters)
    rows += "<tr><td>" + symbol_html(p.symbol) + "</td><td>" + html::escape(p.value) + "</td><td>" + html::escape(p.unit) +
            "</td><td>" + html::escape(p.meaning) + "</td></tr>\n";
  return out + "<table>\n<tr><th>symbol</th><th>value</th><th>unit</th><th>meaning</th></tr>\n" + rows + "</table>\n";
}

std::string video_html(const OutputsWritten& written) {
  std::string out;
  if (!written.pictures.video.empty()) {
    const std::string name = name_of(written.pictures.video);
    const std::string print_note = "The video, " + name + ", plays on screen in the run folder's report.html.";
    out += "<figure class=\"screen-only\"><video controls preload=\"metadata\" src=\"" + html::escape(name) +
           "\"></video><figcaption>" + link(name, name) + "</figcaption></figure>\n<p class=\"print-only note\">" +
           html::escape(print_note) + "</p>\n";
  }
  if (written.pictures.frames > 0)
    out += "<p>" + link("frames/", "frames/") + ": " + std::to_string(written.pictures.frames) + " PNG frames, from " +
           link("frames/frame_000000.png", "frame_000000.png") + ".</p>\n";
  return out;
}

std::string files_html(const OutputsWritten& written) {
  std::vector<fs::path> files{written.trajectory, written.summary, written.world};
  if (!written.trajectory_h5.empty() && written.trajectory_h5 != written.trajectory)
    files.insert(files.begin() + 1, written.trajectory_h5);
  files.insert(files.end(), written.details.begin(), written.details.end());
  files.push_back(written.pictures.video);
  std::string out = "<ul class=\"files\">\n";
  for (const fs::path& f : files)
    if (!f.empty()) out += "<li>" + link(name_of(f), name_of(f)) + "</li>\n";
  if (written.pictures.frames > 0) out += "<li>" + link("frames/", "frames/") + "</li>\n";
  return out + "</ul>\n";
}

}  // namespace

std::string run_report_html(const World& world, const RunResult& result, const Json& summary,
                            const OutputsWritten& written) {
  std::vector<std::string> figures;
  for (const fs::path& f : written.pictures.figures) figures.push_back(name_of(f));
  std::string body = header_html(world.name, run_subtitle(world));
  body += html::section("Verdicts", lines_html(run_verdicts(world, result), "verdicts", "No verdicts."), "verdicts");
  body += html::section("Warnings", lines_html(run_warnings(world, result), "warnings", "No warnings."), "warnings");
  body += html::section("Law", law_html(world), "law");
  body += html::section("World", world_html(world.yaml), "world");
  body += html::section("Figures", html::figures(figures), "figures");
  body += html::section("Video and frames", video_html(written), "video");
  body += html::section("Summary", html::summary_tables(summary), "summary");
  body += html::section("Files", files_html(written), "files");
  return html::page(world.name, body);
}

std::string sweep_report_html(const SweepReport& report) {
  std::string body = header_html(report.title, report.subtitle);
  body += html::section("Sweep",
                        report.header.empty() ? ""
                                              : html::table(report.header, report.rows) +
                                                    (report.table_note.empty() ? "" : "<p>" + html::escape(report.table_note) + "</p>\n"),
                        "sweep");
  body += html::section("Figures", html::figures(report.figures), "figures");
  std::string runs;
  for (const SweepRunLink& r : report.runs) {
    const std::string folder = r.folder.empty() || r.folder.back() == '/' ? r.folder : r.folder + "/";
    // a run without a folder (--summary-only) is named, not linked to a page that is not there
    runs += "<li><strong>" + (folder.empty() ? html::escape(r.label) : link(folder + "report.html", r.label)) + "</strong>" +
            (folder.empty() ? "" : " (" + link(folder, folder) + ")") +
            (r.verdict.empty() ? "" : ": " + html::escape(r.verdict)) + "</li>\n";
  }
  body += html::section("Runs", runs.empty() ? "" : "<ul class=\"lines\">\n" + runs + "</ul>\n", "runs");
  body += html::section("World", world_html(report.world_yaml), "world");
  return html::page(report.title, body);
}

}  // namespace swarmbox

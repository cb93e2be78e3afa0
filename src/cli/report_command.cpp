// swarmbox report FOLDER... --out FILE.pdf|FILE.html: a lab report of runs and sweeps.
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "commands.hpp"
#include "interrupts.hpp"
#include "plugins.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/report/lab_report.hpp"
#include "swarmbox/report/print_figures.hpp"
#include "swarmbox/report/pdf_print.hpp"
#include "swarmbox/world_files/report_file.hpp"
#include "swarmbox/world_files/text_file.hpp"

namespace swarmbox::cli {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxNotesBytes = 1 << 20;

// --config, else a report.yaml in a folder or beside it, else the first world's `report:`.
ReportSpec find_spec(const ReportArgs& args, const std::vector<ReportSource>& sources) {
  if (!args.config.empty()) return load_report_file(args.config);
  for (const ReportSource& s : sources) {
    fs::path folder = s.folder.lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();  // "runs/a/" as shells complete it
    for (const fs::path& candidate : {folder / "report.yaml", folder.parent_path() / "report.yaml"})
      if (fs::is_regular_file(candidate)) return load_report_file(candidate);
  }
  for (const ReportSource& s : sources)
    if (s.world.report) return *s.world.report;
  return {};
}

// The notes, relative to the file that names them; a world's `report:` read from a run folder's
// world.yaml also looks beside the world file the run was made from.
fs::path find_notes(const ReportSpec& spec, const std::vector<ReportSource>& sources) {
  const fs::path named(spec.notes);
  if (named.is_absolute()) return named;
  std::vector<fs::path> places{fs::path(spec.source).parent_path() / named};
  for (const ReportSource& s : sources)
    if (s.world.report && s.world.report->source == spec.source)
      if (const auto f = s.summary.find("world"); f != s.summary.end() && f->contains("file"))
        places.push_back(fs::path((*f)["file"].get<std::string>()).parent_path() / named);
  for (const fs::path& p : places)
    if (fs::is_regular_file(p)) return p;
  throw WorldError(spec.source, "report.notes", "the notes " + spec.notes + " are not there (relative to " +
                                                   fs::path(spec.source).filename().string() + "'s folder)");
}

// Today (UTC), or the day of SOURCE_DATE_EPOCH when set: reproducible builds of a report.
std::string today() {
  std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    // seconds since 1970, as reproducible-builds.org defines it: anything else would date it 1970
    char* end = nullptr;
    errno = 0;
    const long long seconds = std::strtoll(epoch, &end, 10);
    if (*end != '\0' || errno != 0 || seconds < 0)
      throw std::invalid_argument(std::string("SOURCE_DATE_EPOCH=") + epoch +
                                  ": must be a whole number of seconds since 1970-01-01 (date +%s prints it)");
    now = static_cast<std::time_t>(seconds);
  }
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &utc);
  return text;
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Where the report goes: the file --out names, or the lab's name in the folder it names (or here).
fs::path target_of(const std::string& out, const ReportSpec& spec, const std::vector<ReportSource>& sources) {
  const fs::path p(out);
  const std::string ext = p.extension().string();
  if (ext == ".pdf" || ext == ".html") return p;
  if (!out.empty() && !fs::is_directory(p) && out.back() != '/')
    throw std::invalid_argument("--out " + out + ": name a .pdf or .html file, or a folder for the lab's name (" +
                                report_file_name(spec, sources, "pdf") + ")");
  return (out.empty() ? fs::path(".") : p) / report_file_name(spec, sources, "pdf");
}


// What --out may replace: a report this command wrote before (its page's generator, or a PDF
// Chromium printed of one).
bool is_report_file(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size > (std::uintmax_t{256} << 20)) return false;
  const std::string text = read_all(file);
  if (file.extension() == ".html") return text.find(kReportGenerator) != std::string::npos;
  return text.rfind("%PDF-", 0) == 0 && text.find("HeadlessChrome") != std::string::npos;
}

}  // namespace

int report_command(const ReportArgs& args) {
  const InterruptGuard interrupts;  // Chromium's printing stops with the command, its scratch removed
  return with_exit_status([&] {
    load_plugins(args.plugins);  // the runs' worlds may name a plugin's law
    std::vector<ReportSource> sources;
    for (const std::string& folder : args.folders) sources.push_back(read_report_source(folder));
    LabReportInput input;
    input.spec = find_spec(args, sources);
    input.date = input.spec.date.empty() ? today() : input.spec.date;
    if (!input.spec.notes.empty()) {
      input.notes_file = find_notes(input.spec, sources);
      input.notes = read_text_file(input.notes_file, kMaxNotesBytes, "the report's notes");
      if (const Utf8Error bad = find_invalid_utf8(input.notes); bad.offset)
        throw WorldError(input.notes_file.string(), bad.line, bad.column, "",
                         "the notes are not UTF-8 text (byte " + std::to_string(bad.offset) + "): save them as UTF-8");
    }
    const fs::path target = target_of(args.out, input.spec, sources);
    std::vector<fs::path> inputs(args.folders.begin(), args.folders.end());
    if (!args.config.empty()) inputs.push_back(args.config);
    if (!input.notes_file.empty()) inputs.push_back(input.notes_file);
    check_output_file(target, {"a report", inputs, {}, is_report_file}, "--out");
    const std::size_t folders = sources.size();
    input.sources = std::move(sources);
    PrintFigures print_figures;  // each figure drawn again at the size it prints, as vector
    input.print_figures = &print_figures;
    const LabReport report = lab_report(input);
    if (target.extension() == ".html") {
      write_file_atomically(target, report.html);
    } else {
      const std::string chromium = find_chromium();
      if (chromium.empty())
        throw std::runtime_error("a PDF is printed by headless Chromium, which is not installed (Debian: apt-get "
                                 "install chromium; or set SWARMBOX_CHROMIUM); --out FILE.html writes the page alone");
      std::string scratch_name = (fs::temp_directory_path() / "swarmbox-report-XXXXXX").string();
      if (!mkdtemp(scratch_name.data())) throw std::runtime_error("cannot make a scratch folder for Chromium");
      const fs::path scratch(scratch_name);
      try {
        // a neutral name: the PDF's title is the page's <title>, nothing of this folder
        write_file_atomically(scratch / "report.html", report.html);
        print_pdf(chromium, scratch / "report.html", scratch / "report.pdf", scratch, 180.0,
                  CancelFlag(InterruptGuard::flag()));
        write_file_atomically(target, read_all(scratch / "report.pdf"));
      } catch (...) {
        std::error_code ec;
        fs::remove_all(scratch, ec);
        throw;
      }
      std::error_code ec;
      fs::remove_all(scratch, ec);
    }
    if (!args.quiet)
      for (const std::string& raster : report.raster_figures) std::cerr << "note: " << raster << "\n";
    if (!args.quiet && report.smallest_print_scale < 0.5)
      std::cerr << "note: figures print " << 3.35 << " in wide, at " << static_cast<int>(report.smallest_print_scale * 100 + 0.5)
                << "% of the size they were drawn for: their text is that much smaller than its size in points. "
                   "Runs meant for print read better drawn smaller, e.g. --size 1280x720 --dpi 200.\n";
    if (!args.quiet)
      std::cout << "wrote " << target.string() << " (" << folders << " folder" << (folders == 1 ? "" : "s")
                << ", " << report.figure_count << " figure" << (report.figure_count == 1 ? "" : "s") << ")\n";
    return static_cast<int>(kOk);
  });
}

}  // namespace swarmbox::cli

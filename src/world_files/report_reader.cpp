#include "report_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "swarmbox/world_files/report_file.hpp"
#include "swarmbox/world_files/text_file.hpp"

namespace swarmbox {
namespace {

constexpr std::size_t kMaxReportFileBytes = 1 << 20;

std::string read_text_key(const YamlSource& src, MapReader& m, const char* key) {
  const YAML::Node v = m.optional(key);
  if (!v.IsDefined() || v.IsNull()) return "";
  std::string text = read_string(src, v, m.path_of(key));
  if (text.find('\n') != std::string::npos) src.fail(v, m.path_of(key), "must be one line");
  return text;
}

}  // namespace

std::optional<ReportSpec> read_report(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  if (!node.IsDefined()) return std::nullopt;
  if (!node.IsMap()) src.fail(node, path, "must be a mapping of title, authors, course, date, notes, lab");
  MapReader m(src, node, path);
  ReportSpec spec;
  spec.source = src.file();
  spec.title = read_text_key(src, m, "title");
  spec.course = read_text_key(src, m, "course");
  spec.date = read_text_key(src, m, "date");
  spec.notes = read_text_key(src, m, "notes");
  // the notes are the author's, beside the world: a shared world naming /etc/passwd or ../../x
  // would put another file of this machine into the report
  if (!spec.notes.empty()) {
    const std::filesystem::path named(spec.notes);
    bool escapes = named.is_absolute();
    for (const auto& part : named) escapes = escapes || part == "..";
    if (escapes)
      src.fail(m.optional("notes"), m.path_of("notes"),
               "names a file relative to this file's folder and below it (no absolute path, no '..'), got " +
                   spec.notes);
  }
  spec.lab = read_text_key(src, m, "lab");
  for (char c : spec.lab)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
      src.fail(m.optional("lab"), m.path_of("lab"), "names the PDF (BE_<lab>_…): letters, digits, - and _ only");
  if (const YAML::Node authors = m.optional("authors"); authors.IsDefined() && !authors.IsNull()) {
    const std::string at = m.path_of("authors");
    if (authors.IsScalar()) {
      spec.authors.push_back(read_string(src, authors, at));
    } else if (authors.IsSequence()) {
      for (std::size_t i = 0; i < authors.size(); ++i) spec.authors.push_back(read_string(src, authors[i], index_path(at, i)));
    } else {
      src.fail(authors, at, "must be a name or a list of names");
    }
    for (std::size_t i = 0; i < spec.authors.size(); ++i)
      if (spec.authors[i].find_first_not_of(" \t") == std::string::npos)
        src.fail(authors.IsSequence() ? authors[i] : authors, index_path(at, i), "an author's name is empty");
  }
  m.finish();
  return spec;
}

ReportSpec load_report_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::string text;
  try {
    text = read_text_file(name, kMaxReportFileBytes, "the report file");
  } catch (const std::invalid_argument& e) {
    throw WorldError(name, 0, 0, "", e.what());
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw WorldError(name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw WorldError(name, 0, 0, "", "a report file must be a mapping of title, authors, course, date, notes, lab");
  const YamlSource src(name, {});
  return *read_report(src, root, "");
}

}  // namespace swarmbox

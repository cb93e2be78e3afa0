#pragma once
// The students' notes.md (CommonMark, through Debian's libcmark), cut into parts at its headings,
// each part knowing the figures its images name, so the report can place it after them. Raw HTML
// in the notes is shown as text, never run; links to scripts are dropped.
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace swarmbox {

struct NotesImage {
  std::string url;  ///< as written: "trajectories.png", "consensus/P4/positions.png"
  int line = 0, column = 0;
};

class Notes {
 public:
  /// Parses the Markdown; `file` names it in errors.
  Notes(const std::string& markdown, std::string file);
  ~Notes();
  Notes(const Notes&) = delete;
  Notes& operator=(const Notes&) = delete;

  const std::string& file() const { return file_; }
  std::size_t part_count() const;
  /// The images of part p, in order.
  std::vector<NotesImage> images(std::size_t p) const;
  /// Part p as HTML, each image replaced by what `image_html(url)` returns (a link to its figure).
  std::string part_html(std::size_t p, const std::function<std::string(const std::string& url)>& image_html) const;

  struct Impl;

 private:
  std::string file_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmbox

#include "report_notes.hpp"

#include "notes_math.hpp"

#include <cmark.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace swarmbox {

struct Notes::Impl {
  cmark_node* document = nullptr;
  std::vector<std::vector<cmark_node*>> parts;  // top-level blocks, a new part at each heading
  std::vector<std::string> formulas;             // the notes' $…$ and $$…$$, as MathML
};

namespace {

bool script_url(const char* url) {
  std::string u = url ? url : "";
  u.erase(0, u.find_first_not_of(" \t\r\n"));
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* scheme : {"javascript:", "vbscript:", "data:", "file:"})
    if (u.rfind(scheme, 0) == 0) return true;
  return false;
}

std::vector<cmark_node*> nodes_of(cmark_node* root, cmark_node_type type) {
  std::vector<cmark_node*> found;
  cmark_iter* it = cmark_iter_new(root);
  for (cmark_event_type ev; (ev = cmark_iter_next(it)) != CMARK_EVENT_DONE;)
    if (ev == CMARK_EVENT_ENTER && cmark_node_get_type(cmark_iter_get_node(it)) == type)
      found.push_back(cmark_iter_get_node(it));
  cmark_iter_free(it);
  return found;
}

// The images of a tree that are not inside another image (an image's alt text may hold one; it
// goes with its outer image).
std::vector<cmark_node*> outer_images(cmark_node* root) {
  std::vector<cmark_node*> found;
  for (cmark_node* image : nodes_of(root, CMARK_NODE_IMAGE)) {
    bool nested = false;
    for (cmark_node* up = cmark_node_parent(image); up && up != root; up = cmark_node_parent(up))
      nested = nested || cmark_node_get_type(up) == CMARK_NODE_IMAGE;
    if (!nested) found.push_back(image);
  }
  return found;
}

// Raw HTML becomes the text it is (the page runs nothing of the notes'); headings go two levels
// down, under the report's own section headings.
void make_safe(cmark_node* document) {
  for (cmark_node_type raw : {CMARK_NODE_HTML_BLOCK, CMARK_NODE_HTML_INLINE}) {
    for (cmark_node* n : nodes_of(document, raw)) {
      const bool block = raw == CMARK_NODE_HTML_BLOCK;
      cmark_node* text = cmark_node_new(block ? CMARK_NODE_CODE_BLOCK : CMARK_NODE_CODE);
      cmark_node_set_literal(text, cmark_node_get_literal(n));
      cmark_node_replace(n, text);
      cmark_node_free(n);
    }
  }
  for (cmark_node* link : nodes_of(document, CMARK_NODE_LINK))
    if (script_url(cmark_node_get_url(link))) cmark_node_set_url(link, "");
  for (cmark_node* h : nodes_of(document, CMARK_NODE_HEADING))
    cmark_node_set_heading_level(h, std::min(6, cmark_node_get_heading_level(h) + 2));
}

}  // namespace

Notes::Notes(const std::string& markdown, std::string file) : file_(std::move(file)), impl_(std::make_unique<Impl>()) {
  NotesMath math = extract_math(markdown, file_);
  impl_->formulas = std::move(math.html);
  impl_->document = cmark_parse_document(math.markdown.data(), math.markdown.size(), CMARK_OPT_SOURCEPOS | CMARK_OPT_SMART);
  if (!impl_->document) throw std::runtime_error(file_ + ": the Markdown parser ran out of memory");
  make_safe(impl_->document);
  for (cmark_node* block = cmark_node_first_child(impl_->document); block; block = cmark_node_next(block)) {
    if (impl_->parts.empty() || cmark_node_get_type(block) == CMARK_NODE_HEADING) impl_->parts.emplace_back();
    impl_->parts.back().push_back(block);
  }
}

Notes::~Notes() {
  if (impl_ && impl_->document) cmark_node_free(impl_->document);
}

std::size_t Notes::part_count() const {
  return impl_->parts.size();
}

std::vector<NotesImage> Notes::images(std::size_t p) const {
  std::vector<NotesImage> out;
  for (cmark_node* block : impl_->parts.at(p))
    for (cmark_node* image : outer_images(block)) {
      const char* url = cmark_node_get_url(image);
      out.push_back({url ? url : "", cmark_node_get_start_line(image), cmark_node_get_start_column(image)});
    }
  return out;
}

std::string Notes::part_html(std::size_t p, const std::function<std::string(const std::string& url)>& image_html) const {
  std::string html;
  for (cmark_node* block : impl_->parts.at(p)) {
    for (cmark_node* image : outer_images(block)) {
      const char* url = cmark_node_get_url(image);
      cmark_node* ours = cmark_node_new(CMARK_NODE_HTML_INLINE);
      cmark_node_set_literal(ours, image_html(url ? url : "").c_str());
      cmark_node_replace(image, ours);
      cmark_node_free(image);
    }
  }
  // the notes' own HTML became text at parsing: the only HTML left is ours
  for (cmark_node* block : impl_->parts.at(p)) {
    char* rendered = cmark_render_html(block, CMARK_OPT_UNSAFE);
    html += rendered;
    std::free(rendered);
  }
  return restore_math(html, impl_->formulas);
}

}  // namespace swarmbox

#pragma once
// The pieces every report page shares: escaping, the page shell with its inline stylesheet, and
// the figures section. Pages are self-contained: no script, nothing from the network.
#include <string>
#include <string_view>
#include <vector>

namespace swarmbox::html {

/// Text safe inside an element or a quoted attribute.
std::string escape(std::string_view text);

/// A whole document: <head> with the title and the stylesheet (screen and print), then `body`.
std::string page(const std::string& title, const std::string& body);

/// <section> with a heading, or nothing when `content` is empty.
std::string section(const std::string& heading, const std::string& content, const std::string& id = "");

/// One <figure> per PNG, by relative file name; an SVG beside a PNG of the same stem is linked
/// from its caption, an SVG alone is shown itself.
std::string figures(const std::vector<std::string>& names);

/// A <table> with a header row and rows of text cells (escaped).
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

}  // namespace swarmbox::html

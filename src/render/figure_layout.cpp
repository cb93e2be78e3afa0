#include "figure_layout.hpp"

#include <sstream>

namespace swarmbox {

const Font& font() {
  return Font::standard();
}

std::string describe_run(const World& w) {
  std::ostringstream s;
  s << w.name << " · " << w.robots.size() << (w.robots.size() == 1 ? " robot" : " robots") << " · " << w.time.duration
    << " s · dt " << w.time.dt << " s · " << to_string(w.physics);
  return s.str();
}

std::vector<Axes> stacked_panels(DrawList& list, int width, int height, Range x, const std::vector<Range>& ys) {
  constexpr double kGap = 24;  // between panels [px]
  const auto n = static_cast<double>(ys.size());
  const double panel = (height - kTop - kBottom - kGap * (n - 1)) / n;
  std::vector<Axes> panels;
  for (std::size_t k = 0; k < ys.size(); ++k) {
    const double top = kTop + static_cast<double>(k) * (panel + kGap);
    panels.emplace_back(Box{kLeft, top, width - kRight, top + panel}, x, ys[k]);
    panels.back().draw_background(list);
  }
  return panels;
}

std::pair<Axes, Axes> stacked_axes(DrawList& list, int width, int height, Range x, Range top, Range bottom) {
  const std::vector<Axes> panels = stacked_panels(list, width, height, x, {top, bottom});
  return {panels[0], panels[1]};
}

}  // namespace swarmbox

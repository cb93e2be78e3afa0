#include "swarmbox/sim/pending_headings.hpp"

#include <cmath>

#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {

void PendingHeadings::settle(State& s) {
  parallel_for(x_.size(), [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      if (x_[i] == 0.0 && y_[i] == 0.0) continue;
      s.heading[i] = std::atan2(y_[i], x_[i]);
      x_[i] = y_[i] = 0.0;
    }
  });
}

}  // namespace swarmbox

#pragma once
// summary.json as tables for report.html: the top-level scalars as one table, every block as a
// key/value table (nested keys dotted), small lists of records as tables, small matrices as
// matrices; big arrays are counted, not shown (they stay in summary.json).
#include <string>

#include "swarmbox/simulation.hpp"

namespace swarmbox::html {

std::string summary_tables(const Json& summary);

}  // namespace swarmbox::html

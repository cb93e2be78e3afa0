#pragma once
// A study's rows read back from its folder (merge joins shards with them, --resume goes on from a
// journal): every line, cell and timing checked against the study.
#include <filesystem>
#include <vector>

#include "swarmbox/study/study.hpp"

namespace swarmbox {

/// Reads a study folder's sweep.csv rows (those of a whole study, a shard or a partial one); a torn
/// last line (a study killed mid-write) is left out. std::invalid_argument names a bad line.
std::vector<StudyRow> read_study_rows(const Study& study, const std::filesystem::path& csv);

/// A study folder's rows (its sweep.csv), each with its rank and wall time from sweep_timing.csv
/// where that file has them; a run listed twice (a journal) is kept once.
std::vector<StudyRow> read_study_folder(const Study& study, const std::filesystem::path& folder);

}  // namespace swarmbox

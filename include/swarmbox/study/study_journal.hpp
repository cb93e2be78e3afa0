#pragma once
// A study's rows read back from its folder (merge joins shards with them, --resume goes on from a
// journal): every line, cell and timing checked against the study.
#include <filesystem>
#include <vector>

#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/study/study.hpp"

namespace swarmbox {

/// Reads a study folder's sweep.csv rows (those of a whole study, a shard or a partial one); a torn
/// last line (a study killed mid-write) is left out. std::invalid_argument names a bad line.
std::vector<StudyRow> read_study_rows(const Study& study, const std::filesystem::path& csv);

/// A study folder's rows (its sweep.csv), each with its rank and wall time from sweep_timing.csv
/// where that file has them; a run listed twice (a journal) is kept once.
std::vector<StudyRow> read_study_folder(const Study& study, const std::filesystem::path& folder);

/// A description with its keys in one order, to compare as a value (nlohmann's ordered_json
/// compares the order too).
Json canonical_description(const Json& description);

/// A study's description (study.json), canonical, without what tells its parts apart: "shard" (which runs a
/// folder holds) and "run_outputs" (what each run's folder was written with). Two folders hold
/// runs of one study when these are equal.
Json study_identity(Json description);

/// What differs between two descriptions, key by key, for a message: "shard is 0/2 there and 1/2
/// here; run_outputs.folders is true there and false here" (a long value: "world_yaml differs").
std::string description_difference(const Json& there, const Json& here);

}  // namespace swarmbox

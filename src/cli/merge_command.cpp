// swarmbox merge DIR... --out OUT: a study's shards (sweep --shard i/n) joined into the files one
// whole run of the study writes, byte for byte (sweep_timing.csv aside: it records wall times).
#include <fstream>
#include <iostream>
#include <map>

#include "cli.hpp"
#include "commands.hpp"
#include "interrupts.hpp"
#include "plugins.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/world_files/text_file.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/study/study_journal.hpp"
#include "swarmbox/study/study_outputs.hpp"

namespace swarmbox::cli {
namespace fs = std::filesystem;
namespace {

Json read_description(const fs::path& folder) {
  if (!fs::is_regular_file(folder / "study.json"))
    throw std::invalid_argument(folder.string() + " holds no study.json: not the folder of a sweep");
  const Json d = Json::parse(read_text_file(folder / "study.json", kMaxWorldFileBytes * 2, "the study's description"),
                             nullptr, false);
  if (d.is_discarded() || !d.is_object())
    throw std::invalid_argument((folder / "study.json").string() + " is not JSON (cut short?)");
  return d;
}

}  // namespace

int merge_command(const MergeArgs& args) {
  const InterruptGuard interrupts;
  return with_exit_status([&] {
    load_plugins(args.plugins);  // the study's world may name a plugin's controller
    const Json description = read_description(args.folders.at(0));
    const Json first_outputs = canonical_description(description.value("run_outputs", Json()));
    for (const std::string& folder : args.folders) {
      const Json d = read_description(folder);
      if (study_identity(d) != study_identity(description))
        throw std::invalid_argument(folder + " is a shard of another study than " + args.folders[0] + " (" +
                                    description_difference(study_identity(description), study_identity(d)) + ")");
      // one study's runs alike: all with their folders or none, their figures of one size
      if (canonical_description(d.value("run_outputs", Json())) != first_outputs)
        throw std::invalid_argument(folder + "'s runs were written with other options than " + args.folders[0] +
                                    "'s (" + description_difference(Json{{"run_outputs", first_outputs}},
                                                                    Json{{"run_outputs", d.value("run_outputs", Json())}}) +
                                    "; \"there\" is " + args.folders[0] + "): run that shard again with the same "
                                    "--summary-only, --size, --dpi, --font-scale, --svg and --pdf as the others");
    }
    const Study study = Study::from_description(description, fs::path(args.folders.at(0)) / "study.json");
    std::map<std::size_t, std::pair<StudyRow, fs::path>> rows;  // run → its row and the folder holding it
    for (const std::string& folder : args.folders) {
      for (StudyRow& row : read_study_folder(study, folder)) {
        const auto [at, fresh] = rows.try_emplace(row.index, row, folder);
        if (!fresh && study.csv_line(at->second.first) != study.csv_line(row))
          throw std::invalid_argument("run " + std::to_string(row.index) + " differs between " +
                                      at->second.second.string() + " and " + folder);
      }
    }
    if (rows.size() != study.size()) {
      std::size_t first_missing = 0;
      while (rows.count(first_missing)) ++first_missing;
      throw std::invalid_argument(std::to_string(study.size() - rows.size()) + " of the study's " +
                                  std::to_string(study.size()) + " runs are in none of these folders (the first: run " +
                                  std::to_string(first_missing) + "): merge every shard");
    }
    // every run folder a shard's table lists is there, before anything is written
    const bool with_folders = first_outputs.is_object() && first_outputs.value("folders", false);
    for (const auto& [index, entry] : rows) {
      // shards that keep run folders keep one for every run that ran
      if (!entry.first.has_folder && with_folders && entry.first.error.empty())
        throw std::invalid_argument((entry.second / "sweep.csv").string() + ": run " + std::to_string(index) +
                                    " ran, but its row names no folder, which every run of this study has: run "
                                    "that shard again");
      if (!entry.first.has_folder) continue;
      const fs::path run = entry.second / study.run(index).folder;
      std::error_code ec;
      if (fs::is_symlink(fs::symlink_status(run, ec)))
        throw std::invalid_argument(run.string() + ", the folder of run " + std::to_string(index) +
                                    ", is a symbolic link: merge copies run folders a shard wrote, and follows no link");
      if (!fs::is_directory(run, ec))
        throw std::invalid_argument(entry.second.string() + " lacks " + study.run(index).folder + "/, the folder of run " +
                                    std::to_string(index) + " its sweep.csv lists: copy it back from where the shard "
                                    "ran, or run that shard again");
      for (auto it = fs::recursive_directory_iterator(run, ec); !ec && it != fs::recursive_directory_iterator();
           it.increment(ec))
        if (it->is_symlink(ec))  // copied, it would bring the file it points at into the study
          throw std::invalid_argument(it->path().string() + " is a symbolic link: a run writes none, and merge "
                                      "follows no link; put the run's own file back, or run that shard again");
      // only what the shard's run wrote is copied into the study, which a later merge replaces whole
      if (const auto foreign = unmarked_entries(run); !foreign.empty())
        throw std::invalid_argument(run.string() + " holds files its run did not write (" + foreign.front() +
                                    (foreign.size() > 1 ? ", and " + std::to_string(foreign.size() - 1) + " more" : "") +
                                    "): move them out of the shard, then merge");
    }
    std::vector<fs::path> inputs(args.folders.begin(), args.folders.end());
    inputs.insert(inputs.end(), args.plugins.begin(), args.plugins.end());
    OutputTransaction out(args.out, {OutputKind::study, inputs});
    const CancelFlag cancel(InterruptGuard::flag());
    std::vector<StudyRow> joined;
    for (const auto& [index, entry] : rows) {
      const StudyRow& row = entry.first;
      if (row.has_folder) {
        cancel.check();
        const std::string name = study.run(index).folder;
        try {
          fs::copy(entry.second / name, out.folder() / name, fs::copy_options::recursive);
        } catch (const fs::filesystem_error& e) {
          throw std::runtime_error("cannot copy run " + std::to_string(index) + "'s folder " +
                                   (entry.second / name).string() + " into " + out.folder().string() + ": " +
                                   e.code().message() + "; nothing written, " + args.out + " is as it was");
        }
      }
      joined.push_back(row);
    }
    StudyOutputOptions outputs;
    std::tie(outputs.width, outputs.height) = parse_size(args.size, args.dpi);
    outputs.dpi = args.dpi;
    outputs.font_scale = args.font_scale;
    outputs.svg = args.svg;
    outputs.pdf = args.pdf;
    const auto written = write_study_outputs(study, joined, out.folder(), outputs, cancel);
    out.commit();
    if (!args.quiet) {
      std::cout << "merged " << joined.size() << " runs from " << args.folders.size() << " folders\n";
      for (const fs::path& f : written) std::cout << "wrote " << (out.target() / f.filename()).string() << "\n";
    }
    return static_cast<int>(kOk);
  });
}

}  // namespace swarmbox::cli

// swarmbox sweep WORLD: a study — every combination of the --vary keys' values, once per seed — run
// here, in a shard (--shard i/n), or over the ranks of `mpirun`. Rows are journaled into
// DIR.partial/sweep.csv as runs finish (so --resume can go on after any stop); at the end the
// study's files are written beside every run's folder and DIR.partial becomes DIR in one step.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

#include "cli.hpp"
#include "progress.hpp"
#include "python_plugins.hpp"
#include "commands.hpp"
#include "interrupts.hpp"
#include "mpi_study.hpp"
#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/world_files/text_file.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/study/compare.hpp"
#include "swarmbox/study/run_folder.hpp"
#include "swarmbox/study/study_journal.hpp"
#include "swarmbox/study/study_outputs.hpp"
#include "swarmbox/study/sweep.hpp"

namespace swarmbox::cli {
namespace fs = std::filesystem;
namespace {

constexpr char kNoStudy[] = "\x01";  // rank 0 could not start the study: the other ranks leave

// The table, its columns as wide as their widest cell.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c == 0)
        std::cout << std::left << std::setw(static_cast<int>(width[c])) << row[c];
      else
        std::cout << "  " << std::right << std::setw(static_cast<int>(width[c])) << row[c];
    }
    std::cout << "\n";
  }
}

// The study the arguments describe: --vary (repeatable) or the world's sweep, --seeds or its seeds.
Study study_of(const SweepArgs& args, bool notes = true) {
  const World base = load(args);
  require_controller(base, args);
  StudySpec spec;
  if (!args.vary.empty()) {
    if (base.sweep && notes && !args.quiet) std::cerr << "note: --vary replaces the world's own sweep\n";
    if (args.labels.size() > args.vary.size())
      throw WorldError(
          "--labels", "sweep",
          std::to_string(args.labels.size()) + " --labels for " + std::to_string(args.vary.size()) + " --vary");
    for (std::size_t k = 0; k < args.vary.size(); ++k)
      spec.axes.push_back(parse_vary(args.vary[k], k < args.labels.size() ? args.labels[k] : ""));
  } else if (base.sweep) {
    spec = *base.sweep;
    for (std::size_t k = 0; k < args.labels.size() && k < spec.axes.size(); ++k)
      spec.axes[k].labels = parse_labels(args.labels[k], spec.axes[k].values.size());
  } else {
    throw WorldError(args.world, "sweep", "nothing to sweep: the world has no sweep key and no --vary was given");
  }
  if (!args.seeds.empty()) {
    try {
      spec.seeds = parse_seeds(args.seeds);
    } catch (const std::invalid_argument& e) {
      throw WorldError("--seeds " + args.seeds, "seed", e.what());
    }
  }
  return Study(args.world, overrides(args), std::move(spec));
}

struct Shard {
  std::size_t index = 0, count = 1;
};

Shard parse_shard(const std::string& text) {
  if (text.empty()) return {};
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoul(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    s.count = std::stoul(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw WorldError("--shard " + text, "shard", "must be I/N with whole numbers, e.g. 0/4 (runs 0, 4, 8, ...)");
  }
  if (s.count == 0 || s.index >= s.count)
    throw WorldError("--shard " + text, "shard", "I must be one of 0 … N−1, got " + text);
  return s;
}

RunStudyOptions run_options(const SweepArgs& args, const fs::path& folder) {
  RunStudyOptions run;
  run.folder = args.summary_only ? fs::path() : folder;
  std::tie(run.outputs.width, run.outputs.height) = parse_size(args.size, args.dpi);
  run.outputs.dpi = args.dpi;
  run.outputs.font_scale = args.font_scale;
  figure_scale(run.outputs);  // a size too small for its text: refused before the first run
  run.outputs.svg = args.svg;
  run.outputs.pdf = args.pdf;
  run.cancel = InterruptGuard::flag();
  return run;
}

// What each run's folder is written with. A journal resumes, and shards merge, only with the same:
// else one study would hold runs with and without folders, or figures of two sizes.
Json run_outputs_of(const SweepArgs& args) {
  const auto [width, height] = parse_size(args.size, args.dpi);
  return Json{{"folders", !args.summary_only}, {"size", std::to_string(width) + "x" + std::to_string(height)},
              {"dpi", args.dpi},           {"font_scale", args.font_scale},
              {"svg", args.svg},           {"pdf", args.pdf}};
}

// The description a study's journal and its shards carry: the study, which shard, and how its
// runs' folders are written (study_identity() leaves the last two out)
Json part_description(const Study& study, const Shard& shard, const SweepArgs& args) {
  Json d = study.description();
  if (shard.count > 1) d["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  d["run_outputs"] = run_outputs_of(args);
  return d;
}

// The files of a study's journal beside its run folders (the end's outputs are removed when the
// end fails: anything else there is not swarmbox's)
bool is_journal_file(const std::string& name) {
  return name == "study.json" || name == "sweep.csv" || name == "sweep_timing.csv" || name == kFolderMarker;
}

// A run folder of the journal as its run left it: its marker complete, every file it lists there
// (none a link), nothing else, its summary readable. Else the run runs again.
bool run_folder_whole(const fs::path& folder) {
  const auto marker = read_folder_marker(folder);
  if (!marker || !marker->complete || !unmarked_entries(folder).empty()) return false;
  std::error_code ec;
  for (const std::string& name : marker->files) {
    const fs::file_status status = fs::symlink_status(folder / name, ec);
    if (ec || fs::is_symlink(status) || !fs::exists(status)) return false;
  }
  try {
    read_run_header(folder);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

// What a journal holds that swarmbox did not write: the resume would list it as the study's, and
// the next run into the study would delete it
std::vector<std::string> foreign_in_journal(const fs::path& partial) {
  std::vector<std::string> foreign;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(partial, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_symlink(ec)) {
      foreign.push_back(name);
    } else if (entry.is_directory(ec)) {
      const auto marker = read_folder_marker(entry.path());
      if (!marker) {
        foreign.push_back(name + "/");
      } else if (marker->complete) {
        for (const std::string& inner : unmarked_entries(entry.path())) foreign.push_back(name + "/" + inner);
      }  // else a run's temporary folder, cut short: the run is done again
    } else if (!is_journal_file(name) && !(name.front() == '.' && fs::path(name).extension() == ".lock")) {
      foreign.push_back(name);
    }
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

// A shard's folder: its rows and the study, for `swarmbox merge` to join.
void write_shard(const Study& study, const std::vector<StudyRow>& rows, const Json& description,
                 const Shard& shard, const fs::path& folder) {
  write_file_atomically(folder / "sweep.csv", study_csv(study, rows));
  write_file_atomically(folder / "sweep_timing.csv", study_timing_csv(rows));
  write_file_atomically(folder / "study.json", description.dump(2) + "\n");
  if (!study.base().yaml.empty()) write_file_atomically(folder / "world.yaml", study.base().yaml);
  Json summary{{"shard",
                {{"index", shard.index},
                 {"count", shard.count},
                 {"runs", rows.size()},
                 {"of", study.size()},
                 {"join_with", "swarmbox merge"}}}};
  write_file_atomically(folder / "summary.json", summary.dump(2) + "\n");
}

int worker(const SweepArgs& args, const MpiSession& mpi) {
  // the study first, while rank 0 validates it: the two loads overlap
  std::unique_ptr<Study> study;
  std::string failure;
  try {
    study = std::make_unique<Study>(study_of(args, false));  // rank 0 gives the notes
  } catch (const std::exception& e) {
    failure = e.what();
  }
  std::string folder;
  mpi.broadcast(folder);
  if (folder == kNoStudy) return kOk;  // rank 0 says why, and exits with the status
  try {
    if (!study) throw std::runtime_error(failure);
    ExecutorOptions options;
    options.run = run_options(args, folder);
    run_over_ranks(mpi, *study, {}, options);
    return kOk;
  } catch (const RunCancelled&) {
    return interrupted_status();
  } catch (const StudyFailure&) {
    return kFailure;  // rank 0 was told, and says why
  } catch (const std::exception& e) {
    std::cerr << "error on rank " << mpi.rank() << ": " << e.what() << "\n";
    mpi.abort(kFailure);  // rank 0 waits for this rank: the job cannot go on
  }
}

}  // namespace

int sweep_command(const SweepArgs& args) {
  const InterruptGuard interrupts;
  const MpiSession mpi;
  if (mpi.rank() != 0) return worker(args, mpi);

  std::unique_ptr<Study> study;
  std::unique_ptr<OutputTransaction> out;
  std::vector<StudyRow> done;
  std::vector<std::size_t> todo;
  Shard shard;
  const fs::path target = args.out.empty() ? fs::path("renders") / fs::path(args.world).stem() : fs::path(args.out);
  Json unfinished_description;  // study.json of its journal and of a shard
  bool already_whole = false;
  const int started = with_exit_status([&] {
    study = std::make_unique<Study>(study_of(args));
    study->validate();  // every grid point, before anything runs: a bad value costs nothing
    shard = parse_shard(args.shard);
    run_options(args, fs::path());  // --size, --dpi, --font-scale refused before any folder is made
    unfinished_description = part_description(*study, shard, args);
    const Json& unfinished = unfinished_description;
    if (args.resume && !fs::exists(fs::path(target.string() + ".partial")) && fs::exists(target / "study.json")) {
      const Json there = Json::parse(read_text_file(target / "study.json", kMaxWorldFileBytes * 2, "the study's description"),
                                     nullptr, false);
      if (study_identity(there) == study_identity(unfinished)) {
        // this study, finished: as this shard, with these outputs, or refused (never run afresh over it)
        const Json mine = Json{{"shard", unfinished.value("shard", Json())}, {"run_outputs", unfinished["run_outputs"]}};
        Json theirs = Json{{"shard", there.value("shard", Json())}, {"run_outputs", there.value("run_outputs", Json())}};
        if (theirs["run_outputs"].is_null()) theirs["run_outputs"] = mine["run_outputs"];  // a whole study's: not kept
        if (canonical_description(theirs) != canonical_description(mine))
          throw std::invalid_argument(target.string() + " holds this study, finished, with other options (" +
                                      description_difference(theirs, mine) +
                                      "): --resume with the options that wrote it, or give another --out");
        if (fs::exists(target / "sweep.csv") &&
            read_study_rows(*study, target / "sweep.csv").size() ==
                (study->size() - shard.index + shard.count - 1) / shard.count) {  // the runs of this shard
          already_whole = true;
          return static_cast<int>(kOk);
        }
      }
    }
    out = std::make_unique<OutputTransaction>(target, OutputClaim{OutputKind::study, inputs_of(args)},
                                              Resumable{args.resume});
    const fs::path partial = out->folder();
    // the unfinished study's own description names its shard and its runs' outputs: a shard
    // resumes only as itself, a journal only with the options that started it
    if (out->resumed()) {
      // the journal belongs to the study its study.json describes: without one it belongs to none
      const fs::path description = partial / "study.json";
      if (!fs::is_regular_file(description))
        throw std::invalid_argument(partial.string() +
                                    " has no study.json, so its runs cannot be tied to this study: restore it, or "
                                    "remove " + partial.string() + " to start afresh");
      const Json there = Json::parse(read_text_file(description, kMaxWorldFileBytes * 2, "the study's description"),
                                     nullptr, false);
      if (there.is_discarded() || !there.is_object())
        throw std::invalid_argument(description.string() +
                                    " is not JSON (cut short?), so the journal beside it cannot be tied to this "
                                    "study: remove " + partial.string() + " to start afresh");
      Json there_as_given = there;
      if (there.is_object() && !there.contains("run_outputs"))  // a journal of swarmbox 0.2: they were not kept
        there_as_given["run_outputs"] = unfinished["run_outputs"];
      const Json& there_full = there_as_given;
      if (study_identity(there) != study_identity(unfinished))
        throw std::invalid_argument(partial.string() + " holds another study (its world, --set, keys, values or seeds "
                                    "differ: " + description_difference(study_identity(there), study_identity(unfinished)) +
                                    "): resume with the command that started it, or remove it");
      if (canonical_description(there_full) != canonical_description(unfinished))
        throw std::invalid_argument(partial.string() + " holds this study's runs, started with other options (" +
                                    description_difference(there_full, unfinished) +
                                    "): --resume with the options that started it, so that every run is written alike");
      if (const auto foreign = foreign_in_journal(partial); !foreign.empty()) {
        std::string names;
        for (std::size_t k = 0; k < foreign.size() && k < 3; ++k) names += (k ? ", " : "") + foreign[k];
        if (foreign.size() > 3) names += ", and " + std::to_string(foreign.size() - 3) + " more";
        throw std::invalid_argument(partial.string() + " holds files swarmbox did not write (" + names +
                                    "): the finished study would list them as its own; move them out, then --resume");
      }
      done = read_study_folder(*study, partial);
      // a run whose folder is gone from the journal, or not as its run left it, runs again (not a
      // failure after every other run)
      const auto lost = std::remove_if(done.begin(), done.end(), [&](const StudyRow& row) {
        const fs::path folder = partial / study->run(row.index).folder;
        // a run that ran has its folder (unless the study keeps none): a row without one runs again
        if (!row.has_folder && (args.summary_only || !row.error.empty())) return false;
        if (row.has_folder && run_folder_whole(folder)) return false;
        if (!args.quiet)
          std::cerr << "note: run " << row.index << "'s folder " << folder.string()
                    << (fs::exists(folder) ? " is not as its run left it" : " is missing") << ": it runs again\n";
        return true;
      });
      if (lost != done.end()) {
        done.erase(lost, done.end());
        // the journal without them: their new rows are then the only ones (a row kept beside a
        // different one would make the next --resume refuse the journal)
        std::vector<StudyRow> kept = done;
        std::sort(kept.begin(), kept.end(), [](const StudyRow& a, const StudyRow& b) { return a.index < b.index; });
        write_file_atomically(partial / "sweep.csv", study_csv(*study, kept));
        write_file_atomically(partial / "sweep_timing.csv", study_timing_csv(kept));
      }
      if (!args.quiet) std::cerr << "resuming: " << done.size() << " runs already done\n";
    } else {
      if (args.resume && !args.quiet) std::cerr << "note: nothing to resume in " << partial.string() << ": starting the study\n";
      write_file_atomically(partial / "study.json", unfinished.dump(2) + "\n");
      write_file_atomically(partial / "sweep.csv", study->csv_header() + "\n");
      write_file_atomically(partial / "sweep_timing.csv", "run,rank,wall_s\n");
    }
    std::set<std::size_t> finished;
    for (const StudyRow& row : done) finished.insert(row.index);
    for (std::size_t i = shard.index; i < study->size(); i += shard.count)
      if (!finished.count(i)) todo.push_back(i);
    return static_cast<int>(kOk);
  });
  std::string folder = started == kOk && out ? out->folder().string() : kNoStudy;
  mpi.broadcast(folder);
  if (already_whole) {
    std::cout << target.string() << " already holds this whole study: nothing to resume\n";
    return kOk;
  }
  if (started != kOk) return started;

  if (mpi.active() && args.jobs > 1 && !args.quiet)
    std::cerr << "note: under mpirun each rank runs one run at a time; -j " << args.jobs << " is for one machine\n";
  Progress progress(args.quiet);
  return with_exit_status([&] {
    const std::size_t total = todo.size() + done.size();
    std::size_t finished = done.size();
    std::ofstream journal(out->folder() / "sweep.csv", std::ios::app),
        timing(out->folder() / "sweep_timing.csv", std::ios::app);
    ExecutorOptions options;
    options.run = run_options(args, out->folder());
    const fs::path journal_file = out->folder() / "sweep.csv";
    if (!journal || !timing) throw StudyFailure("cannot append to " + journal_file.string() + ": " + std::strerror(errno));
    options.on_row = [&](const StudyRow& row) {
      errno = 0;
      journal << study->csv_line(row) << '\n' << std::flush;
      timing << row.index << ',' << row.rank << ',' << std::setprecision(17) << row.wall_seconds << '\n' << std::flush;
      if (!journal || !timing)  // a row not journaled would be run again by --resume: stop here
        throw StudyFailure("cannot journal run " + std::to_string(row.index) + " in " + journal_file.string() + ": " +
                           (errno ? std::strerror(errno) : "write failed"));
      ++finished;
      progress.progress("runs", finished, total);
    };
    std::vector<StudyRow> rows;
    try {
      if (mpi.active() || args.jobs <= 1) {
        rows = run_over_ranks(mpi, *study, todo, options);
      } else {
        const PythonReleased python;  // the threads' Python laws take the GIL; this thread only waits
        rows = run_in_threads(*study, todo, options, static_cast<std::size_t>(args.jobs));
      }
    } catch (const RunCancelled&) {
      progress.clear();
      std::cerr << "interrupted after " << finished << " of " << total << " runs; they are kept in "
                << out->folder().string() << ": the same command with --resume goes on\n";
      throw;
    } catch (const StudyFailure& e) {
      progress.clear();
      std::cerr << "error: " << e.what() << "\nthe study stopped after " << finished << " of " << total
                << " runs; they are kept in " << out->folder().string()
                << ": once the cause is fixed, the same command with --resume goes on\n";
      return static_cast<int>(kFailure);
    }
    progress.clear();
    journal.close();
    timing.close();
    rows.insert(rows.end(), done.begin(), done.end());
    std::sort(rows.begin(), rows.end(), [](const StudyRow& a, const StudyRow& b) { return a.index < b.index; });

    std::size_t failed = 0;
    for (const StudyRow& row : rows) failed += row.error.empty() ? 0 : 1;
    std::vector<fs::path> written;
    if (shard.count > 1) {
      write_shard(*study, rows, unfinished_description, shard, out->folder());
    } else {
      StudyOutputOptions outputs;
      std::tie(outputs.width, outputs.height) = parse_size(args.size, args.dpi);
      outputs.dpi = args.dpi;
      outputs.font_scale = args.font_scale;
      outputs.svg = args.svg;
      outputs.pdf = args.pdf;
      // what a stopped end wrote goes (the journal and the runs stay): a --resume finds only the journal
      const auto remove_end_outputs = [&] {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(out->folder(), ec))
          if (!entry.is_directory(ec) && !is_journal_file(entry.path().filename().string())) fs::remove(entry.path(), ec);
      };
      try {
        written = write_study_outputs(*study, rows, out->folder(), outputs, CancelFlag(InterruptGuard::flag()));
      } catch (const RunCancelled&) {
        remove_end_outputs();
        throw;
      } catch (const std::exception& e) {
        remove_end_outputs();
        std::cerr << "error: cannot write the study's files in " << out->folder().string() << ": " << e.what()
                  << "\nevery run is kept there: once the cause is fixed, the same command with --resume writes them\n";
        return static_cast<int>(kFailure);
      }
      if (!args.quiet) {
        print_table(study_table(*study, grid_statistics(*study, rows)));
        if (const std::string note = study_table_note(*study); !note.empty()) std::cout << note << "\n";
      }
    }
    out->commit();

    if (failed > 0) std::cerr << failed << " of " << rows.size() << " runs failed: their errors are in sweep.csv\n";
    // a study none of whose runs ran measured nothing: not a success, whatever it wrote
    const bool none_ran = failed > 0 && failed == rows.size();
    if (args.quiet) {
      // errors only
    } else if (shard.count > 1) {
      std::cout << "shard " << shard.index << "/" << shard.count << ": " << rows.size() << " of " << study->size()
                << " runs in " << out->target().string() << "/ (join the shards with swarmbox merge)\n";
    } else {
      if (!args.summary_only && rows.size() <= 50)
        for (const StudyRow& row : rows)
          if (row.has_folder) std::cout << "wrote " << (out->target() / study->run(row.index).folder).string() << "/\n";
      for (const fs::path& f : written) std::cout << "wrote " << (out->target() / f.filename()).string() << "\n";
    }
    if (none_ran) std::cerr << "error: every run of the study failed (the first: " << rows.front().error << ")\n";
    return static_cast<int>(none_ran ? kFailure : kOk);
  });
}

}  // namespace swarmbox::cli

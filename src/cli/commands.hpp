#pragma once
// What each subcommand does once its arguments are parsed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "swarmbox/world_files/world_loader.hpp"

namespace swarmbox::cli {

/// How every command reads its world: the file, --set overrides, and --plugin libraries whose
/// controllers the world may name.
struct WorldArgs {
  std::string world;
  std::vector<std::string> sets;
  std::vector<std::string> plugins;
  std::string max_memory;  ///< e.g. "8G"; empty: what the system has available
};

struct RunArgs : WorldArgs {
  std::string out;         ///< empty: renders/<world file stem>/
  std::int64_t every = 0;  ///< 0: every step, unless that passes kMaxCsvRows (then the smallest K that does not)
  bool quiet = false;
  bool fail_on_collision = false;
  std::string format = "csv";  ///< trajectory formats: csv, hdf5 or csv,hdf5
  bool plots = true;           ///< trajectories.png, positions.png, ...
  bool svg = false;            ///< each figure also as NAME.svg
  bool pdf = false;            ///< each figure also as NAME.pdf
  bool unwrap_angles = false;  ///< figures plot headings unwrapped
  bool frames = false;         ///< frames/frame_NNNNNN.png
  bool video = false;          ///< video.mp4
  double fps = 30.0;
  double speed = 1.0;  ///< simulated seconds per video second
  std::string size = "1280x720";
  double dpi = 100.0;         ///< the figures' resolution
  double font_scale = 1.0;    ///< text and lines this much larger
};

struct CheckArgs : WorldArgs {};

struct GraphArgs : WorldArgs {
  bool json = false;
};

struct SweepArgs : WorldArgs {
  std::vector<std::string> vary;    ///< KEY=V1,V2,... each; empty: the world's own sweep
  std::vector<std::string> labels;  ///< "a,b,..." naming the k-th key's values; empty: sweep labels, or the values
  std::string seeds;                ///< FIRST:LAST or S1,S2,...; empty: the world's sweep.seeds, or its own seed
  std::string shard;                ///< "I/N": runs I, I+N, I+2N, ... only; empty: all
  bool summary_only = false;        ///< no per-run folders
  bool resume = false;              ///< go on with DIR.partial
  std::string out;
  std::string size = "1280x720";
  double dpi = 100.0, font_scale = 1.0;  ///< the figures' (OutputOptions)
  bool svg = false;
  bool pdf = false;
  bool quiet = false;
  int jobs = 1;  ///< runs at once on this machine (threads); under mpirun each rank runs one
};

struct MergeArgs {
  std::vector<std::string> folders;  ///< shard (or partial study) folders
  std::string out;
  std::string size = "1280x720";
  double dpi = 100.0, font_scale = 1.0;  ///< the figures' (OutputOptions)
  bool svg = false;
  bool pdf = false;
  std::vector<std::string> plugins;
  bool quiet = false;  ///< errors only
};

struct CompareArgs {
  std::vector<std::string> runs;  ///< run folders
  std::string out;
  std::string labels;  ///< "a,b,c"; empty: the folders' names
  std::string size = "1280x720";
  double dpi = 100.0, font_scale = 1.0;  ///< the figures' (OutputOptions)
  bool svg = false;
  bool pdf = false;
  std::vector<std::string> plugins;
  bool quiet = false;  ///< errors only
};

struct ReportArgs {
  std::vector<std::string> folders;  ///< run and sweep output folders, in the report's order
  std::string out;                   ///< FILE.pdf, FILE.html, or a folder (the lab's file name in it)
  std::string config;                ///< report.yaml; empty: one beside the folders, or a world's report:
  std::vector<std::string> plugins;
  bool quiet = false;
};

struct TestArgs {
  std::vector<std::string> paths;  ///< world files and folders (searched recursively)
  std::vector<std::string> sets;   ///< --set, applied to every world
  std::vector<std::string> plugins;
  std::string max_memory;
  int jobs = 0;             ///< parallel scenarios; 0: the machine's cores
  std::string pattern;      ///< -k: only worlds whose file or name contains it
  std::string junit;        ///< --junit FILE
  std::string out;          ///< --out DIR: each failing scenario's outputs
  bool video_on_failure = false;
  bool quiet = false;       ///< only the failures and the totals
};

/// Runs a command body and turns what it throws into the documented exit status, with the
/// message on stderr (cli.hpp lists the statuses).
int with_exit_status(const std::function<int()>& body);

/// The files the command reads (the world, the plugins): its output folder may hold none of them.
std::vector<std::filesystem::path> inputs_of(const WorldArgs& args);
/// Loads the plugins, then the world with its overrides.
World load(const WorldArgs& args);
/// The overrides of the --set options.
std::vector<Override> overrides(const WorldArgs& args);
/// Refuses a world that names no controller: a command has nobody to ask for the controls.
void require_controller(const World& world, const WorldArgs& args);

int run_command(const RunArgs& args);
int sweep_command(const SweepArgs& args);
int graph_command(const GraphArgs& args);
int check_command(const CheckArgs& args);
int compare_command(const CompareArgs& args);
int merge_command(const MergeArgs& args);
int test_command(const TestArgs& args);
int report_command(const ReportArgs& args);

}  // namespace swarmbox::cli

#pragma once
// A run's outputs as one transaction: everything is written into a private temporary folder beside
// the target and swapped in whole at the end, so the target always holds exactly one complete run —
// the previous one or the new one. A lock beside the target keeps a second writer out, and the
// temporary folders a killed run left behind are removed by the next run into that target.
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmbox {

/// Another process is writing the same output folder.
class OutputFolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A study's transaction: its folder, <target>.partial, is kept when the study stops before the
/// end, so that `--resume` can go on from it.
struct Resumable {
  bool resume = false;  ///< go on in an existing <target>.partial (otherwise one is refused)
};

/// What a command writes, and what it reads: the one rule for every output folder. A command writes
/// only into a folder that is absent, empty, or holds output of its own kind (a run replaces a run,
/// a study a study, a comparison a comparison); never into a folder that is one of its inputs,
/// holds one, or lies inside an input folder; never into a study's folder or one of its runs.
enum class OutputKind { run, study, comparison, test_report };

struct OutputClaim {
  OutputKind kind = OutputKind::run;
  std::vector<std::filesystem::path> inputs;  ///< files and folders the command reads
  bool inside_own_study = false;              ///< a study's run, written into the study's own folder
};

/// The file that makes a folder swarmbox's: written into every output folder, listing (once the
/// folder is complete) every file and folder swarmbox wrote there. Only a folder with a complete
/// marker is replaced, and only when it holds nothing the marker does not list.
inline constexpr char kFolderMarker[] = ".swarmbox-folder";

struct FolderMarker {
  OutputKind kind = OutputKind::run;
  bool complete = false;           ///< false while a run writes it (a killed run's temporary folder)
  std::vector<std::string> files;  ///< relative, '/'-separated, sorted; the marker itself left out
};

/// The folder's marker, when it holds a valid one (its names plain and relative: no "/..." or "..").
std::optional<FolderMarker> read_folder_marker(const std::filesystem::path& folder);

/// What a folder holds that its complete marker does not list (everything, without one): the
/// files swarmbox did not write there.
std::vector<std::string> unmarked_entries(const std::filesystem::path& folder);

/// A command's output that is one file among the user's (test --junit FILE, report --out FILE): the
/// folder rule for a single file, checked before any work is done.
struct OutputFileClaim {
  std::string what;                                    ///< "a JUnit report", for messages
  std::vector<std::filesystem::path> inputs;           ///< files and folders the command reads
  std::vector<std::filesystem::path> own_folders;      ///< the command's own --out (swapped in whole)
  std::function<bool(const std::filesystem::path&)> replaceable;  ///< an existing file of this kind
};

/// Refuses (std::invalid_argument, naming `option` and the file) a file in a folder that does not
/// exist, a symbolic link, one of the command's inputs, a file inside one of its own folders or
/// inside any swarmbox output folder (the next command into that folder replaces it whole), and an
/// existing file that `replaceable` does not take as this kind of output.
void check_output_file(const std::filesystem::path& file, const OutputFileClaim& claim, const std::string& option);

/// A run's claim: its world file (when it came from one) is its input.
OutputClaim run_claim(const std::string& world_file);

/// What an existing folder holds, as the rule sees it: "" (absent or empty), "a run", "a study",
/// "a comparison", or a description of files that are not swarmbox output.
std::string describe_output_folder(const std::filesystem::path& folder);

class OutputTransaction {
 public:
  /// Locks the target (OutputFolderBusy when another run holds it), removes stale temporary
  /// folders, and opens a temporary folder to write into. Refuses (std::invalid_argument) a target
  /// that is not a folder, a dangling link, or one the claim's rule forbids (OutputClaim: another
  /// kind's output, someone's files, an input of the command).
  explicit OutputTransaction(std::filesystem::path target, OutputClaim claim = {});
  /// The same, writing into <target>.partial, kept when not committed. Without `resume` an existing
  /// one is refused (std::invalid_argument: it holds an unfinished study).
  OutputTransaction(std::filesystem::path target, OutputClaim claim, Resumable mode);
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  /// Removes the temporary folder unless committed (or resumable); releases the lock.
  ~OutputTransaction();

  /// Where the outputs go until commit().
  const std::filesystem::path& folder() const { return temporary_; }
  /// Where they end up.
  const std::filesystem::path& target() const { return target_; }
  /// The temporary folders of earlier, interrupted runs that were removed.
  const std::vector<std::filesystem::path>& stale_removed() const { return stale_; }

  /// Puts the written folder in the target's place, atomically where the file system allows.
  void commit();
  bool committed() const { return committed_; }
  /// A resumable transaction found its folder there already (from an earlier, unfinished study).
  bool resumed() const { return resumed_; }

 private:
  OutputTransaction(std::filesystem::path target, const OutputClaim& claim, std::optional<Resumable> resumable);
  // after the lock: stale folders removed, the target checked, the temporary folder opened
  void lock_and_open(const std::filesystem::path& parent, const OutputClaim& claim,
                     const std::optional<Resumable>& resumable);
  void open_temporary(const std::filesystem::path& parent, const std::string& name, const OutputClaim& claim,
                      const std::optional<Resumable>& resumable);
  OutputKind kind_;
  std::filesystem::path target_, absolute_target_, temporary_, lock_path_;
  std::vector<std::filesystem::path> stale_;
  int lock_ = -1;
  bool committed_ = false, resumable_ = false, resumed_ = false, made_temporary_ = false;
};

}  // namespace swarmbox

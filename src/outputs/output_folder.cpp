#include "swarmbox/outputs/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

std::string reason(int error) {
  return std::strerror(error);
}

// "renders/x/" and "renders/x" name the same folder
fs::path normalized(fs::path p) {
  p = p.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.empty()) p = ".";
  return p;
}

const char* kind_name(OutputKind kind) {
  switch (kind) {
    case OutputKind::run:
      return "a run";
    case OutputKind::study:
      return "a study";
    case OutputKind::comparison:
      return "a comparison";
    case OutputKind::test_report:
      return "a test report";
  }
  return "?";
}

const char* kind_key(OutputKind kind) {
  switch (kind) {
    case OutputKind::run:
      return "run";
    case OutputKind::study:
      return "study";
    case OutputKind::comparison:
      return "comparison";
    case OutputKind::test_report:
      return "test_report";
  }
  return "?";
}

// Every entry under `folder` (files and folders, links not followed), relative to it, sorted; the
// marker itself left out.
std::vector<std::string> entries_below(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::none, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().lexically_relative(folder).generic_string();
    if (name != kFolderMarker) names.push_back(name);
  }
  if (ec) throw std::runtime_error("cannot list " + folder.string() + ": " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<FolderMarker> marker_of(const fs::path& folder);

// What a folder swarmbox filled holds of its own: every entry, except that inside a subfolder with a
// complete marker (a run's folder in a study) only what that marker lists counts, and nothing
// below a link. A file a user added there (or a shard brought along) is never listed, so never
// removed by the next run: it stops it instead.
std::vector<std::string> owned_entries(const fs::path& folder) {
  std::vector<std::string> names;
  std::map<fs::path, std::optional<FolderMarker>> markers;  // each subfolder's, read once
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::none, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path path = it->path();
    const std::string name = path.lexically_relative(folder).generic_string();
    if (name == kFolderMarker) continue;
    // the nearest marked folder above this entry, below `folder`, decides
    bool listed = true;
    for (fs::path up = path.parent_path(); up != folder && up.has_relative_path() && up != up.parent_path();
         up = up.parent_path()) {
      auto cached = markers.find(up);
      if (cached == markers.end()) cached = markers.emplace(up, marker_of(up)).first;
      if (const auto& sub = cached->second; sub && sub->complete) {
        const std::string inner = path.lexically_relative(up).generic_string();
        listed = inner == kFolderMarker || std::binary_search(sub->files.begin(), sub->files.end(), inner);
        break;
      }
    }
    if (listed) names.push_back(name);
    else if (it->is_directory(ec) && !it->is_symlink(ec)) it.disable_recursion_pending();
  }
  if (ec) throw std::runtime_error("cannot list " + folder.string() + ": " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

void write_marker(const fs::path& folder, OutputKind kind, bool complete, const std::vector<std::string>& files) {
  nlohmann::ordered_json marker{{"swarmbox_folder", 1}, {"kind", kind_key(kind)}, {"complete", complete}};
  if (complete) marker["files"] = files;
  const fs::path file = folder / kFolderMarker;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << marker.dump(1) << "\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string() + ": " + reason(errno));
}

// "a/b.png": relative, '/'-separated, no empty, "." or ".." part
bool plain_relative(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.back() == '/') return false;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string part = name.substr(start, end - start);
    if (part.empty() || part == "." || part == ".." || part.find('\0') != std::string::npos) return false;
    start = end + 1;
  }
  return true;
}

// Whether a path below `folder` passes through a symbolic link on its way (its last part aside):
// removing it would remove a file somewhere else
bool through_link(const fs::path& folder, const std::string& name) {
  std::error_code ec;
  fs::path p = folder;
  const fs::path relative(name);
  for (auto part = relative.begin(); part != relative.end(); ++part) {
    if (std::next(part) == relative.end()) break;
    p /= *part;
    if (fs::is_symlink(fs::symlink_status(p, ec)) || ec) return true;
  }
  return false;
}

// The marker of a folder, when it holds one swarmbox wrote (a regular file, not a link, that parses)
std::optional<FolderMarker> marker_of(const fs::path& folder) {
  const fs::path file = folder / kFolderMarker;
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(file, ec);
  if (ec || !fs::is_regular_file(status)) return std::nullopt;
  const auto size = fs::file_size(file, ec);
  if (ec || size > (std::uintmax_t{256} << 20)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || j.value("swarmbox_folder", 0) != 1 || !j.contains("kind") || !j["kind"].is_string())
    return std::nullopt;
  FolderMarker m;
  const std::string kind = j["kind"];
  bool known = false;
  for (OutputKind k : {OutputKind::run, OutputKind::study, OutputKind::comparison, OutputKind::test_report})
    if (kind == kind_key(k)) m.kind = k, known = true;
  if (!known) return std::nullopt;
  m.complete = j.value("complete", false);
  if (m.complete) {
    if (!j.contains("files") || !j["files"].is_array()) return std::nullopt;
    for (const auto& f : j["files"]) {
      // a name below the folder, as swarmbox writes them: never absolute, never through "..",
      // so a forged marker cannot make a run delete anything outside its folder
      if (!f.is_string() || !plain_relative(f.get<std::string>())) return std::nullopt;
      m.files.push_back(f);
    }
  }
  return m;
}

// The entries of a marked folder that its marker does not list: files someone else put there
std::vector<std::string> foreign_entries(const fs::path& folder, const FolderMarker& marker) {
  const std::set<std::string> ours(marker.files.begin(), marker.files.end());
  std::vector<std::string> foreign;
  for (const std::string& name : entries_below(folder))
    if (!ours.count(name)) foreign.push_back(name);
  return foreign;
}

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size() && k < 3; ++k) text += (k ? ", " : "") + names[k];
  if (names.size() > 3) text += ", and " + std::to_string(names.size() - 3) + " more";
  return text;
}

// Removes from a folder swarmbox wrote only what its marker lists (deepest first), then the folder
// when nothing else is left; returns whether it is gone.
bool remove_owned(const fs::path& folder, const FolderMarker& marker) {
  std::error_code ec;
  std::vector<std::string> files = marker.files;
  std::sort(files.rbegin(), files.rend());  // "a/b" before "a"
  for (const std::string& name : files) {
    if (through_link(folder, name)) continue;  // a folder of ours replaced by a link: what it points at is not ours
    const fs::path p = folder / name;
    const fs::file_status status = fs::symlink_status(p, ec);
    if (fs::is_directory(status)) {
      if (fs::is_empty(p, ec)) fs::remove(p, ec);
    } else if (fs::exists(status)) {
      fs::remove(p, ec);
    }
  }
  fs::remove(folder / kFolderMarker, ec);
  if (fs::is_empty(folder, ec)) fs::remove(folder, ec);
  return !fs::exists(folder, ec);
}

// a killed run's temporary folder for this target: ".NAME.tmp-PID", marked as unfinished
bool stale_temporary(const fs::directory_entry& entry, const std::string& prefix) {
  const std::string name = entry.path().filename().string();
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  if (!std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()), name.end(),
                   [](unsigned char c) { return std::isdigit(c); }))
    return false;
  std::error_code ec;
  if (!fs::is_directory(entry.symlink_status(ec))) return false;
  const auto marker = marker_of(entry.path());
  return marker && !marker->complete;
}

// "a run replaces only a run's folder"
std::string replaces_only(OutputKind kind) {
  const std::string name = kind_name(kind);
  return name + " replaces only " + name + "'s folder";
}

// the same path however it is spelled (links, "..", relative): for comparing inputs with outputs
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

bool within(const fs::path& inner, const fs::path& outer) {  // inner is outer or lies below it
  auto i = inner.begin();
  for (const fs::path& part : outer) {
    if (part.empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != part) return false;
    ++i;
  }
  return true;
}

// A folder holding study.json above the target (the target being one of its runs, or deeper)
std::optional<fs::path> enclosing_study(const fs::path& target) {
  std::error_code ec;
  for (fs::path p = target.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
    if (fs::is_regular_file(p / "study.json", ec)) return p;
    else if (const auto m = marker_of(p); m && m->kind == OutputKind::study) return p;
  return std::nullopt;
}

void check_claim(const fs::path& target, const OutputClaim& claim) {
  const fs::path out = resolved(target);
  for (const fs::path& input : claim.inputs) {
    const fs::path in = resolved(input);
    std::error_code ec;
    if (in == out)
      throw std::invalid_argument(target.string() + " is one of this command's inputs (" + input.string() +
                                  "): writing there would replace it; choose another --out");
    if (within(in, out))
      throw std::invalid_argument(target.string() + " holds one of this command's inputs (" + input.string() +
                                  "): writing there would replace it; choose another --out");
    if (fs::is_directory(in, ec) && within(out, in))
      throw std::invalid_argument(target.string() + " lies inside " + input.string() +
                                  ", one of this command's inputs: writing there would change it; choose another --out");
  }
  if (!claim.inside_own_study) {
    if (const auto study = enclosing_study(out))
      throw std::invalid_argument(target.string() + " lies inside the study in " + study->string() +
                                  " (it holds study.json): writing there would change the study; choose another --out");
    // any other folder swarmbox wrote: the next command into it replaces it whole, and refuses the
    // folder it does not list
    for (fs::path p = out.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (const auto m = marker_of(p); m && m->complete)
        throw std::invalid_argument(target.string() + " lies inside " + kind_name(m->kind) + "'s folder " + p.string() +
                                    ", which the next command into it replaces whole; choose another --out");
  }
  const std::string held = describe_output_folder(target);
  if (held.empty()) return;
  if (held == kind_name(claim.kind)) {
    if (const auto foreign = foreign_entries(target, *marker_of(target)); !foreign.empty())
      throw std::invalid_argument(target.string() + " holds " + held + " and files swarmbox did not write there (" +
                                  listed(foreign) + "): replacing the folder would delete them; move them out, or "
                                  "choose another --out");
    return;
  }
  if (held.rfind("a ", 0) == 0 || held.rfind("an ", 0) == 0)
    throw std::invalid_argument(target.string() + " holds " + held + "; " + replaces_only(claim.kind) +
                                ": choose a new or empty folder");
  throw std::invalid_argument(target.string() + " holds " + held +
                              "; swarmbox replaces its output folder whole: choose a new or empty folder");
}

// the rows an unfinished study journaled (its sweep.csv's lines past the header)
std::size_t journaled_rows(const fs::path& partial) {
  std::ifstream in(partial / "sweep.csv", std::ios::binary);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines > 1 ? lines - 1 : 0;
}

std::string pid_in(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string("?");
}

}  // namespace

OutputClaim run_claim(const std::string& world_file) {
  OutputClaim claim;
  if (std::error_code ec; !world_file.empty() && fs::is_regular_file(world_file, ec)) claim.inputs.push_back(world_file);
  return claim;
}

std::string describe_output_folder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec) || fs::is_empty(folder, ec)) return "";
  const std::string name = normalized(folder).filename().string();
  const bool partial = name.size() > 8 && name.compare(name.size() - 8, 8, ".partial") == 0;
  const auto marker = marker_of(folder);
  if (partial && (marker ? marker->kind == OutputKind::study : fs::is_regular_file(folder / "study.json", ec)))
    return "an unfinished study's journal (its --resume goes on from it)";
  if (marker && marker->complete) return kind_name(marker->kind);
  // a swarmbox folder is one with its marker: a summary.json alone is anyone's file
  std::vector<std::string> first;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    first.push_back(entry.path().filename().string());
    if (first.size() == 2) break;
  }
  std::sort(first.begin(), first.end());
  return "files that swarmbox did not mark as its output (" + first.front() + (first.size() > 1 ? ", ..." : "") +
         "; a swarmbox folder holds " + kFolderMarker + ")";
}

std::optional<FolderMarker> read_folder_marker(const fs::path& folder) { return marker_of(folder); }

std::vector<std::string> unmarked_entries(const fs::path& folder) {
  const auto marker = marker_of(folder);
  if (!marker || !marker->complete) return entries_below(folder);
  return foreign_entries(folder, *marker);
}

void check_output_file(const fs::path& file, const OutputFileClaim& claim, const std::string& option) {
  const std::string shown = option + " " + file.string();
  const std::string leaf = file.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..") throw std::invalid_argument(shown + ": name a file, not a folder");
  const fs::path out = resolved(file);
  for (const fs::path& own : claim.own_folders)
    if (within(out, resolved(own)))
      throw std::invalid_argument(shown + " lies inside " + own.string() +
                                  ", this command's --out, which is put in place whole at the end: choose a name "
                                  "outside it");
  std::error_code ec;
  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw std::invalid_argument(shown + ": the folder " + parent.string() + " does not exist; make it first");
  const fs::file_status status = fs::symlink_status(file, ec);
  if (fs::is_symlink(status))
    throw std::invalid_argument(shown + " is a symbolic link: swarmbox writes a file of its own and follows no link "
                                        "it did not make; remove the link or choose another name");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw std::invalid_argument(shown + " exists and is not a file: choose another name");
  for (const fs::path& input : claim.inputs)
    if (resolved(input) == out)
      throw std::invalid_argument(shown + " is one of this command's inputs (" + input.string() +
                                  "): writing there would replace it; choose another name");
  for (fs::path p = out.parent_path(); !p.empty(); p = p.parent_path()) {
    const auto marker = marker_of(p);
    // folders swarmbox wrote before it marked them: their summary.json or study.json says so
    if (marker || fs::is_regular_file(p / "summary.json", ec) || fs::is_regular_file(p / "study.json", ec))
      throw std::invalid_argument(shown + " lies inside " + p.string() + ", " +
                                  (marker ? kind_name(marker->kind) : "a swarmbox output") +
                                  "'s folder: the next command into it replaces it whole; choose a name outside it");
    if (p == p.root_path()) break;
  }
  if (fs::exists(status) && !(claim.replaceable && claim.replaceable(file)))
    throw std::invalid_argument(shown + " exists and is not " + claim.what +
                                " swarmbox wrote: writing there would replace it; remove it or choose another name");
}

OutputTransaction::OutputTransaction(fs::path target, OutputClaim claim)
    : OutputTransaction(std::move(target), claim, std::nullopt) {}

OutputTransaction::OutputTransaction(fs::path target, OutputClaim claim, Resumable mode)
    : OutputTransaction(std::move(target), claim, std::optional<Resumable>(mode)) {}

OutputTransaction::OutputTransaction(fs::path target, const OutputClaim& claim, std::optional<Resumable> resumable)
    : kind_(claim.kind) {
  target_ = normalized(std::move(target));
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(target_, ec);
  if (fs::is_symlink(link)) {
    if (!fs::exists(target_, ec))
      throw std::invalid_argument(target_.string() + " is a symbolic link to nothing (" +
                                  fs::read_symlink(target_, ec).string() + "): remove it or choose another folder");
    target_ = fs::canonical(target_);  // write where the link points, leaving the link itself alone
  }
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw std::invalid_argument(target_.string() + " exists and is not a folder");
  // every path this transaction touches is absolute from here on: a law that changes the working
  // directory mid-run (os.chdir) moves nothing
  absolute_target_ = fs::absolute(target_, ec);
  if (ec) throw std::runtime_error("cannot find the output folder " + target_.string() + ": " + ec.message());
  const fs::path parent = absolute_target_.parent_path();
  // refused before any folder is made: a refused --out a/b/c leaves no a/b behind
  check_claim(target_, claim);
  std::vector<fs::path> made;  // the missing folders above the target, deepest first
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec) && p != p.parent_path(); p = p.parent_path())
    made.push_back(p);
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + target_.string() + ": " + ec.message());
  try {
    lock_and_open(parent, claim, resumable);
  } catch (...) {
    for (const fs::path& p : made) fs::remove(p, ec);  // only while empty: what this run made, nothing else
    throw;
  }
}

void OutputTransaction::lock_and_open(const fs::path& parent, const OutputClaim& claim,
                                      const std::optional<Resumable>& resumable) {
  std::error_code ec;
  const std::string name = target_.filename().string();

  // one writer at a time: an advisory lock on a file beside the target, held until the end and
  // removed then (a run that finds the file it locked unlinked under it tries again). Never through
  // a link, and the pid written only into a file this run made: the lock's name is no way to
  // write over someone's file.
  lock_path_ = parent / ("." + name + ".lock");
  bool made_lock = false;
  for (int attempt = 0;; ++attempt) {
    lock_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    made_lock = lock_ >= 0;
    if (!made_lock && errno == EEXIST) lock_ = ::open(lock_path_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (lock_ < 0 && errno == ELOOP)
      throw std::invalid_argument(lock_path_.string() + " is a symbolic link, where swarmbox keeps the lock of " +
                                  target_.string() + ": it follows no link it did not make; remove it");
    if (lock_ < 0)
      throw std::runtime_error("cannot write into " + parent.string() + " (for the output folder " + target_.string() +
                               "): " + reason(errno));
    struct stat opened {};
    if (::fstat(lock_, &opened) == 0 && !S_ISREG(opened.st_mode)) {
      ::close(lock_);
      lock_ = -1;
      throw std::invalid_argument(lock_path_.string() + ", where swarmbox keeps the lock of " + target_.string() +
                                  ", is not a file: remove it");
    }
    if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = pid_in(lock_);
      ::close(lock_);
      lock_ = -1;
      if (error == EWOULDBLOCK)
        throw OutputFolderBusy("another swarmbox run (pid " + holder + ") is writing " + target_.string() +
                               ": wait for it, or choose another --out");
      throw std::runtime_error("cannot lock " + lock_path_.string() + ": " + reason(error));
    }
    struct stat held {
    }, named{};
    if (::fstat(lock_, &held) == 0 && ::lstat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(lock_);  // its last holder removed it as we opened it
    lock_ = -1;
    if (attempt == 10) throw std::runtime_error("cannot lock " + lock_path_.string() + ": it keeps being replaced");
  }
  const std::string pid = std::to_string(::getpid());
  if (made_lock && ::pwrite(lock_, pid.data(), pid.size(), 0) < 0) {
    // the pid is only for the message another run prints: not worth failing over
  }

  try {
    open_temporary(parent, name, claim, resumable);
  } catch (...) {
    ::unlink(lock_path_.c_str());  // a constructor that throws runs no destructor: let the lock go here
    ::close(lock_);
    lock_ = -1;
    throw;
  }
}

void OutputTransaction::open_temporary(const fs::path& parent, const std::string& name, const OutputClaim& claim,
                                       const std::optional<Resumable>& resumable) {
  std::error_code ec;
  const std::string pid = std::to_string(::getpid());
  // with the lock held, any temporary folder of this target belongs to a run that died
  const std::string prefix = "." + name + ".tmp-";
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    if (!stale_temporary(entry, prefix)) continue;  // only a folder a killed run of this target made
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
    stale_.push_back(entry.path());
  }

  check_claim(target_, claim);
  if (resumable) {
    resumable_ = true;
    temporary_ = parent / (name + ".partial");
    if (fs::is_directory(temporary_, ec) && !resumable->resume && journaled_rows(temporary_) == 0 &&
        marker_of(temporary_)) {
      // a study that stopped before its first run finished: nothing to resume, nothing to lose
      fs::remove_all(temporary_, ec);
      stale_.push_back(temporary_);
    }
    if (fs::is_directory(temporary_, ec)) {
      if (!resumable->resume)
        throw std::invalid_argument(temporary_.string() +
                                    " holds an unfinished study: --resume goes on with it; remove it to start afresh");
      resumed_ = true;
      return;
    }
  } else {
    temporary_ = parent / (prefix + pid);
  }
  if (!fs::create_directory(temporary_, ec) || ec)
    throw std::runtime_error("cannot write into " + parent.string() + " (for the output folder " + target_.string() +
                             "): " + (ec ? ec.message() : std::string("a folder of that name exists")));
  made_temporary_ = true;
  try {
    write_marker(temporary_, claim.kind, false, {});  // unfinished: the next run may clear it if this one dies
  } catch (...) {
    fs::remove_all(temporary_, ec);  // a constructor that throws runs no destructor: a full disk leaves nothing
    throw;
  }
}

OutputTransaction::~OutputTransaction() {
  std::error_code ignored;
  if (!committed_ && !resumable_ && made_temporary_) fs::remove_all(temporary_, ignored);
  if (lock_ >= 0) {
    ::unlink(lock_path_.c_str());  // before releasing it, so nobody locks a file about to vanish
    ::close(lock_);
  }
}

void OutputTransaction::commit() {
  std::error_code ec;
  // what the folder holds, listed in its marker: what a later run may replace, and nothing else
  write_marker(temporary_, kind_, true, owned_entries(temporary_));
  const fs::path& target = absolute_target_;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(temporary_.c_str(), target.c_str()) != 0)
      throw std::runtime_error("cannot rename " + temporary_.string() + " to " + target_.string() + ": " +
                               reason(errno));
    committed_ = true;
    return;
  }
  // what is there must still be what the claim allowed: files added while this ran stop the swap
  const auto old = marker_of(target);
  if (!fs::is_empty(target, ec)) {
    if (!old || !old->complete || old->kind != kind_)
      throw std::runtime_error(target_.string() + " changed while this ran: it no longer holds " + kind_name(kind_) +
                               "; it is as it was, and the new outputs are not kept");
    if (const auto foreign = foreign_entries(target, *old); !foreign.empty())
      throw std::runtime_error("files appeared in " + target_.string() + " while this ran (" + listed(foreign) +
                               "): it is as it was, and the new outputs are not kept; move them out and run again");
  }
  // swap the two folders in one step, then remove the old output (now at the temporary name)
  if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
    const int error = errno;
    if (error != EINVAL && error != ENOSYS)
      throw std::runtime_error("cannot put " + temporary_.string() + " in place of " + target_.string() + ": " +
                               reason(error));
    // a file system without the exchange: two renames, the target briefly absent
    const fs::path previous = temporary_.string() + ".old";
    fs::rename(target, previous);
    fs::rename(temporary_, target);
    fs::rename(previous, temporary_);
  }
  committed_ = true;
  if (!old) {  // it was empty
    fs::remove_all(temporary_, ec);
    return;
  }
  // only what the old output listed goes; anything that slipped in since the check above is kept
  if (!remove_owned(temporary_, *old)) {
    const fs::path kept = absolute_target_.string() + ".kept-" + std::to_string(::getpid());
    fs::rename(temporary_, kept, ec);
    std::cerr << "note: files that appeared in " << target_.string() << " during the swap are kept in "
              << (ec ? temporary_ : kept).string() << "\n";
  }
}

}  // namespace swarmbox

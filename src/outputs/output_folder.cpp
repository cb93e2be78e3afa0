#include "swarmbox/outputs/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <system_error>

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
  if (!claim.inside_own_study)
    if (const auto study = enclosing_study(out))
      throw std::invalid_argument(target.string() + " lies inside the study in " + study->string() +
                                  " (it holds study.json): writing there would change the study; choose another --out");
  const std::string held = describe_output_folder(target);
  if (held.empty() || held == kind_name(claim.kind)) return;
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
  if (name.size() > 8 && name.compare(name.size() - 8, 8, ".partial") == 0 &&
      fs::is_regular_file(folder / "study.json", ec))
    return "an unfinished study's journal (its --resume goes on from it)";
  if (fs::is_regular_file(folder / "study.json", ec)) return "a study";
  if (fs::is_regular_file(folder / "tests.json", ec)) return "a test report";  // swarmbox test --out
  if (fs::is_regular_file(folder / "summary.json", ec)) {
    std::ifstream in(folder / "summary.json");
    std::string head(256, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    // a comparison's summary opens with its key; a run's with the world's name
    return head.find("\"comparison\"") != std::string::npos && head.find("\"comparison\"") < 16 ? "a comparison"
                                                                                              : "a run";
  }
  std::string first;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    first = entry.path().filename().string();
    break;
  }
  return "files that are not a swarmbox run's (" + first + ", ...)";
}

OutputTransaction::OutputTransaction(fs::path target, OutputClaim claim)
    : OutputTransaction(std::move(target), claim, std::nullopt) {}

OutputTransaction::OutputTransaction(fs::path target, OutputClaim claim, Resumable mode)
    : OutputTransaction(std::move(target), claim, std::optional<Resumable>(mode)) {}

OutputTransaction::OutputTransaction(fs::path target, const OutputClaim& claim, std::optional<Resumable> resumable) {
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
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + target_.string() + ": " + ec.message());
  const std::string name = target_.filename().string();

  // one writer at a time: an advisory lock on a file beside the target, held until the end and
  // removed then (a run that finds the file it locked unlinked under it tries again)
  lock_path_ = parent / ("." + name + ".lock");
  for (int attempt = 0;; ++attempt) {
    lock_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_ < 0)
      throw std::runtime_error("cannot write into " + parent.string() + " (for the output folder " + target_.string() +
                               "): " + reason(errno));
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
    if (::fstat(lock_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(lock_);  // its last holder removed it as we opened it
    lock_ = -1;
    if (attempt == 10) throw std::runtime_error("cannot lock " + lock_path_.string() + ": it keeps being replaced");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(lock_, 0) != 0 || ::pwrite(lock_, pid.data(), pid.size(), 0) < 0) {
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
    const std::string entry_name = entry.path().filename().string();
    if (entry_name.rfind(prefix, 0) != 0) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
    stale_.push_back(entry.path());
  }

  check_claim(target_, claim);
  if (resumable) {
    resumable_ = true;
    temporary_ = parent / (name + ".partial");
    if (fs::is_directory(temporary_, ec) && !resumable->resume && journaled_rows(temporary_) == 0) {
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
}

OutputTransaction::~OutputTransaction() {
  std::error_code ignored;
  if (!committed_ && !resumable_ && !temporary_.empty()) fs::remove_all(temporary_, ignored);
  if (lock_ >= 0) {
    ::unlink(lock_path_.c_str());  // before releasing it, so nobody locks a file about to vanish
    ::close(lock_);
  }
}

void OutputTransaction::commit() {
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    // swap the two folders in one step, then remove the old run (now at the temporary name)
    if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      const int error = errno;
      if (error != EINVAL && error != ENOSYS)
        throw std::runtime_error("cannot put " + temporary_.string() + " in place of " + target_.string() + ": " +
                                 reason(error));
      // a file system without the exchange: two renames, the target briefly absent
      const fs::path old = temporary_.string() + ".old";
      fs::rename(target_, old);
      fs::rename(temporary_, target_);
      fs::rename(old, temporary_);
    }
    committed_ = true;
    fs::remove_all(temporary_, ec);
    return;
  }
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + temporary_.string() + " to " + target_.string() + ": " + reason(errno));
  committed_ = true;
}

}  // namespace swarmbox

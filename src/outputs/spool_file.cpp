#include "spool_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

// a system_error: the machine's failure (a full disk), which a study stops for, not a run's
[[noreturn]] void fail(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

// what a failed write names: the scratch space is the user's to fix (TMPDIR), not the output folder
std::string spool_name() {
  std::error_code ec;
  const fs::path folder = fs::temp_directory_path(ec);
  return "the trajectory's temporary file in " + (ec ? std::string("the temporary folder") : folder.string()) +
         " (set TMPDIR for another place)";
}

void write_all(int fd, const char* data, std::size_t size, const std::string& name) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write " + name);
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

// A file without a name in the temporary folder. O_TMPFILE where the file system has it: such a
// file can later be given a name (linkat) instead of being copied; otherwise one made and unlinked.
int open_nameless(bool& linkable) {
  const fs::path folder = fs::temp_directory_path();
  int fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0644);
  linkable = fd >= 0;
  if (linkable) return fd;
  std::string name = (folder / "swarmbox-spool-XXXXXX").string();
  fd = ::mkstemp(name.data());
  if (fd < 0) fail("cannot create a temporary file in " + folder.string());
  ::unlink(name.c_str());  // nameless from now on: it goes when the descriptor does
  return fd;
}

// Everything in `in` from its start into `out` at its start: in the kernel where the file systems
// allow it, through user space otherwise.
void copy_contents(int in_fd, int out, const std::string& name, CancelFlag cancel) {
  std::vector<char> chunk;
  off_t offset = 0;
  // in the kernel, 16 MB at a time (well within a second), where the file systems allow it
  for (off_t in = 0, into = 0;;) {
    cancel.check();
    const ssize_t n = ::copy_file_range(in_fd, &in, out, &into, 16 << 20, 0);
    if (n > 0) continue;
    if (n == 0) break;
    if (errno == EINTR) continue;
    if (errno != EXDEV && errno != ENOSYS && errno != EINVAL && errno != EOPNOTSUPP) fail("cannot write " + name);
    // not supported here: the rest through user space
    offset = in;
    if (::lseek(out, into, SEEK_SET) < 0) fail("cannot write " + name);
    chunk.resize(1 << 20);
    break;
  }
  while (!chunk.empty()) {
    cancel.check();  // a megabyte at a time: well within a second
    const ssize_t n = ::pread(in_fd, chunk.data(), chunk.size(), offset);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot read " + spool_name());
    }
    if (n == 0) break;
    write_all(out, chunk.data(), static_cast<std::size_t>(n), name);
    offset += n;
  }
}

}  // namespace

// A write that fails (the temporary folder full, an I/O error) throws out of the stream, not only
// sets its badbit: the run stops with the reason instead of publishing a short trajectory.
SpoolFile::SpoolFile() {
  buffer_.fd = open_nameless(buffer_.linkable);
  stream_.exceptions(std::ios::badbit | std::ios::failbit);
}

SpoolFile::SpoolFile(int fd) {
  buffer_.fd = fd;
  stream_.exceptions(std::ios::badbit | std::ios::failbit);
}

SpoolFile::~SpoolFile() {
  if (buffer_.fd >= 0) ::close(buffer_.fd);
}

SpoolFile::Buffer::int_type SpoolFile::Buffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
}

std::streamsize SpoolFile::Buffer::xsputn(const char* s, std::streamsize n) {
  if (published && n > 0) {
    // the spool is an output file now: what comes next goes to a copy, the output stays as written
    bool copy_linkable = false;
    const int copy = open_nameless(copy_linkable);
    try {
      copy_contents(fd, copy, spool_name(), {});
      if (::lseek(copy, 0, SEEK_END) < 0) fail("cannot write " + spool_name());
    } catch (...) {
      ::close(copy);
      throw;
    }
    ::close(fd);
    fd = copy, linkable = copy_linkable, published = false;
  }
  write_all(fd, s, static_cast<std::size_t>(n), spool_name());
  return n;
}

void SpoolFile::copy_to(const fs::path& target, CancelFlag cancel) {
  stream_.flush();  // a failed write has thrown by now (the stream's exceptions)
  const fs::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  auto publish = [&] {
    std::error_code ec;
    fs::rename(temporary, target, ec);
    if (!ec) return;
    ::unlink(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + target.string() + ": " + ec.message());
  };
  // On the same file system, the spool itself becomes the file: a name for it, no bytes copied
  // (the first time only: two folders never share one file, and what the run writes next goes to
  // a copy of the spool, see xsputn)
  if (buffer_.linkable && !buffer_.published) {
    cancel.check();
    const std::string self = "/proc/self/fd/" + std::to_string(buffer_.fd);
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temporary.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      buffer_.published = true;
      publish();
      return;
    }
    // another file system, no /proc, a stale temporary: copied, below
  }
  int out = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) fail("cannot write " + target.string());
  try {
    copy_contents(buffer_.fd, out, target.string(), cancel);
    const int closed = ::close(out);
    out = -1;
    if (closed != 0) fail("cannot write " + target.string());
  } catch (...) {
    if (out >= 0) ::close(out);
    ::unlink(temporary.c_str());
    throw;
  }
  publish();
}

}  // namespace swarmbox

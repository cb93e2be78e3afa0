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

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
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

}  // namespace

SpoolFile::SpoolFile() {
  std::string name = (fs::temp_directory_path() / "swarmbox-spool-XXXXXX").string();
  buffer_.fd = ::mkstemp(name.data());
  if (buffer_.fd < 0) fail("cannot create a temporary file in " + fs::temp_directory_path().string());
  ::unlink(name.c_str());  // nameless from now on: it goes when the descriptor does
}

SpoolFile::SpoolFile(int fd) { buffer_.fd = fd; }

SpoolFile::~SpoolFile() {
  if (buffer_.fd >= 0) ::close(buffer_.fd);
}

SpoolFile::Buffer::int_type SpoolFile::Buffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
}

std::streamsize SpoolFile::Buffer::xsputn(const char* s, std::streamsize n) {
  write_all(fd, s, static_cast<std::size_t>(n), "the trajectory spool");
  return n;
}

void SpoolFile::copy_to(const fs::path& target, CancelFlag cancel) {
  const fs::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  int out = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) fail("cannot write " + target.string());
  std::vector<char> chunk;
  off_t offset = 0;
  try {
    // in the kernel, 16 MB at a time (well within a second), where the file systems allow it
    for (off_t in = 0, into = 0;;) {
      cancel.check();
      const ssize_t n = ::copy_file_range(buffer_.fd, &in, out, &into, 16 << 20, 0);
      if (n > 0) continue;
      if (n == 0) break;
      if (errno == EINTR) continue;
      if (errno != EXDEV && errno != ENOSYS && errno != EINVAL && errno != EOPNOTSUPP)
        fail("cannot write " + target.string());
      // not supported here: the rest through user space
      offset = in;
      if (::lseek(out, into, SEEK_SET) < 0) fail("cannot write " + target.string());
      chunk.resize(1 << 20);
      break;
    }
    while (!chunk.empty()) {
      cancel.check();  // a megabyte at a time: well within a second
      const ssize_t n = ::pread(buffer_.fd, chunk.data(), chunk.size(), offset);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail("cannot read the trajectory spool");
      }
      if (n == 0) break;
      write_all(out, chunk.data(), static_cast<std::size_t>(n), target.string());
      offset += n;
    }
    const int closed = ::close(out);
    out = -1;
    if (closed != 0) fail("cannot write " + target.string());
  } catch (...) {
    if (out >= 0) ::close(out);
    ::unlink(temporary.c_str());
    throw;
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    ::unlink(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + target.string() + ": " + ec.message());
  }
}

}  // namespace swarmbox

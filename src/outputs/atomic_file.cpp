#include "swarmbox/outputs/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace swarmbox {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  // a temporary this process makes afresh (never through a link, never someone's file of that name)
  const std::string stem = "." + target_.filename().string() + ".tmp-" + std::to_string(::getpid());
  for (int attempt = 0;; ++attempt) {
    temporary_ = target_.parent_path() / (attempt == 0 ? stem : stem + "-" + std::to_string(attempt));
    const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      break;
    }
    if (errno != EEXIST || attempt == 100)
      throw std::runtime_error("cannot write " + target_.string() + ": " + std::strerror(errno));
  }
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const int error = errno;
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    throw std::runtime_error("cannot write " + target_.string() + ": " + std::strerror(error));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + target_.string() + ": " + std::strerror(errno));
  out_.close();  // what the buffer still held is written now: checked too
  if (out_.fail()) throw std::runtime_error("cannot write " + target_.string() + ": " + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec)
    throw std::runtime_error("cannot rename " + temporary_.string() + " to " + target_.string() + ": " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, const std::string& content) {
  AtomicFile file(target);
  file.stream() << content;
  file.commit();
}

}  // namespace swarmbox

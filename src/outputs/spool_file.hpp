#pragma once
// A temporary file without a name: created in the system's temporary folder and unlinked at once,
// so a killed process leaves nothing behind. A run streams trajectory.csv into one and copies it
// into the output folder when the outputs are written.
#include <filesystem>
#include <ostream>
#include <streambuf>

#include "swarmbox/cancel.hpp"

namespace swarmbox {

class SpoolFile {
 public:
  SpoolFile();
  /// Takes over an open descriptor of a file without a name (trajectory.h5's, as the HDF5 library
  /// writes it), closed with the spool.
  explicit SpoolFile(int fd);
  ~SpoolFile();
  SpoolFile(const SpoolFile&) = delete;
  SpoolFile& operator=(const SpoolFile&) = delete;

  std::ostream& stream() { return stream_; }
  /// Copies everything written so far to `target`, atomically (temporary sibling, then rename);
  /// stops with RunCancelled when the flag is raised.
  void copy_to(const std::filesystem::path& target, CancelFlag cancel = {});

 private:
  // unbuffered: the CSV writer hands over megabyte chunks
  struct Buffer : std::streambuf {
    int fd = -1;
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
  };
  Buffer buffer_;
  std::ostream stream_{&buffer_};
};

}  // namespace swarmbox

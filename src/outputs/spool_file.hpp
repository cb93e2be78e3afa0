#pragma once
// A temporary file without a name: created in the system's temporary folder without one (or
// unlinked at once), so a killed process leaves nothing behind. A run streams trajectory.csv into
// one and, when the outputs are written, names it in the output folder (same file system) or
// copies it there.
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
  /// Puts everything written so far in `target`, atomically (temporary sibling, then rename):
  /// the first time, on the spool's own file system, by giving the spool that name (no copy);
  /// otherwise by copying. Stops with RunCancelled when the flag is raised.
  void copy_to(const std::filesystem::path& target, CancelFlag cancel = {});

 private:
  // unbuffered: the CSV writer hands over megabyte chunks
  struct Buffer : std::streambuf {
    int fd = -1;
    bool linkable = false;   // made with O_TMPFILE: it can be given a name
    bool published = false;  // it has one: an output file, not to be written again
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
  };
  Buffer buffer_;
  std::ostream stream_{&buffer_};
};

}  // namespace swarmbox

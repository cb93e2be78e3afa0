#pragma once
// Outputs are written to a temporary sibling and renamed over the target when complete, so an
// interrupted or failed run never leaves a half-written file behind.
#include <filesystem>
#include <fstream>
#include <string>

namespace swarmbox {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file unless committed

  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames over the target; throws std::runtime_error on any I/O failure.
  void commit();
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes the whole content atomically.
void write_file_atomically(const std::filesystem::path& target, const std::string& content);

}  // namespace swarmbox

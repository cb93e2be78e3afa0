#pragma once
// The one error a malformed world produces: where (file:line:column, or the --set that caused it),
// which key, and what is wrong — e.g. `worlds/a.yaml:12:13: robots[0].radius: must be ≥ 0, got -1`.
#include <stdexcept>
#include <string>

namespace swarmbox {

class WorldError : public std::runtime_error {
 public:
  /// Located in a file: where() reads "file:line:column" (line and column from 1; 0 leaves them out).
  WorldError(std::string file, int line, int column, std::string key_path, std::string problem);
  /// Located by a text of its own, e.g. "--set KEY=VALUE" or a file without a line.
  WorldError(std::string where, std::string key_path, std::string problem);

  const std::string& where() const { return where_; }        ///< "file:line:column" or "--set K=V"
  const std::string& key_path() const { return key_path_; }  ///< e.g. "robots[0].radius"; may be empty
  const std::string& problem() const { return problem_; }
  const std::string& file() const { return file_; }  ///< the world file; empty when not located in one
  int line() const { return line_; }                 ///< from 1; 0 when unknown
  int column() const { return column_; }             ///< from 1; 0 when unknown

 private:
  std::string where_, key_path_, problem_, file_;
  int line_ = 0, column_ = 0;
};

}  // namespace swarmbox

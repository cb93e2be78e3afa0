#pragma once
// The one error a malformed world produces: where (file:line:column, or the --set that caused it),
// which key, and what is wrong — e.g. `worlds/a.yaml:12:13: robots[0].radius: must be ≥ 0, got -1`.
#include <stdexcept>
#include <string>

namespace swarmbox {

class WorldError : public std::runtime_error {
 public:
  WorldError(std::string where, std::string key_path, std::string problem);
  const std::string& where() const { return where_; }        ///< "file:line:column" or "--set K=V"
  const std::string& key_path() const { return key_path_; }  ///< e.g. "robots[0].radius"; may be empty
  const std::string& problem() const { return problem_; }

 private:
  std::string where_, key_path_, problem_;
};

}  // namespace swarmbox

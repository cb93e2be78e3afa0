#pragma once
// Reads and validates a world file (docs/worlds.md). Validation is complete before anything runs:
// unknown keys, wrong types, out-of-range values and impossible set-ups all throw WorldError.
#include <string>
#include <vector>

#include "swarmbox/world_files/world_error.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// One `--set KEY=VALUE`: KEY is a path such as `controller.beta` or `robots[0].heading`, VALUE is
/// YAML (`20`, `euler`, `[3, 4]`).
struct Override {
  std::string key;
  std::string value;
  std::string text() const { return key + "=" + value; }
};

/// Splits "KEY=VALUE"; throws WorldError when there is no '=' or the key is empty.
Override parse_override(const std::string& assignment);

/// Seeds as a study lists them: "FIRST:LAST" (every seed from FIRST to LAST) or "S1,S2,...".
/// Throws std::invalid_argument naming what is wrong.
std::vector<std::uint64_t> parse_seeds(const std::string& text);

/// A world file's text, read with a size limit (kMaxWorldFileBytes): WorldError naming the file
/// when it cannot be read or is larger.
std::string read_world_text(const std::string& path);

/// Loads a world from a file; `overrides` are applied to the YAML before validation.
World load_world(const std::string& path, const std::vector<Override>& overrides = {});

/// Loads a world from YAML text; `source` names it in error messages.
World world_from_yaml(const std::string& yaml, const std::string& source = "<yaml>",
                      const std::vector<Override>& overrides = {});

}  // namespace swarmbox

// libFuzzer target: any bytes as a world file, with the --set overrides its first lines may carry
// ("#set KEY=VALUE"). The loader may refuse them only with a WorldError — a crash, a hang, any other
// exception (what the CLI reports as an internal error) or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "swarmbox/sim/resources.hpp"
#include "swarmbox/world_files/world_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // a world of a few thousand robots at most: generating more is slow, not wrong
  static const bool limited = (swarmbox::set_memory_limit(32e6), true);
  (void)limited;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<swarmbox::Override> overrides;
  std::istringstream lines(text);
  std::string line;
  try {
    while (std::getline(lines, line) && line.rfind("#set ", 0) == 0)
      overrides.push_back(swarmbox::parse_override(line.substr(5)));
    swarmbox::world_from_yaml(text, "fuzz.yaml", overrides);
  } catch (const swarmbox::WorldError&) {
    // the one way to refuse a world
  }
  return 0;
}

// libFuzzer target: the files swarmbox reads back — a run folder for compare (world.yaml,
// summary.json, trajectory.csv, metrics.csv) and a study folder for merge and --resume (study.json,
// sweep.csv, sweep_timing.csv). The input is those files, each after a line "=== NAME". The readers
// may refuse them only with std::invalid_argument or WorldError: a crash, a hang, any other
// exception or a sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "swarmbox/sim/resources.hpp"
#include "swarmbox/study/run_folder.hpp"
#include "swarmbox/study/study_journal.hpp"

namespace fs = std::filesystem;

namespace {

const char* const kFiles[] = {"world.yaml",  "summary.json", "trajectory.csv",  "metrics.csv",
                              "study.json", "sweep.csv",    "sweep_timing.csv"};

// the study the journal is read against: the lab's path graph, 2 gains × 2 seeds
const char* const kWorld = R"(name: Consensus on the path P4
time: {dt: 0.01, duration: 0.05}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
network: {type: graph, named: path}
controller: {type: consensus, gain: 1}
)";

const fs::path& folder() {
  static const fs::path f = [] {
    fs::path p = fs::temp_directory_path() / ("swarmbox-fuzz-readback-" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return f;
}

// the input's sections, written as files of the folder (absent sections: no file)
void lay_out(const std::string& text) {
  for (const char* name : kFiles) fs::remove(folder() / name);
  std::size_t at = text.find("=== ");
  while (at != std::string::npos) {
    const std::size_t name_end = text.find('\n', at);
    if (name_end == std::string::npos) return;
    const std::string name = text.substr(at + 4, name_end - at - 4);
    const std::size_t next = text.find("\n=== ", name_end);
    const std::string body = text.substr(name_end + 1, next == std::string::npos ? std::string::npos : next - name_end);
    for (const char* known : kFiles)
      if (name == known) std::ofstream(folder() / name, std::ios::binary) << body;
    at = next == std::string::npos ? next : next + 1;
  }
}

template <class F>
void refused_cleanly(F&& read) {
  try {
    read();
  } catch (const swarmbox::WorldError&) {
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool limited = (swarmbox::set_memory_limit(32e6), true);
  (void)limited;
  static const swarmbox::Study study = swarmbox::Study::from_description(
      swarmbox::Json{{"world", "fuzz.yaml"},
                     {"world_yaml", kWorld},
                     {"sets", swarmbox::Json::array()},
                     {"axes", {{{"key", "controller.gain"}, {"values", {"0.5", "1"}}, {"labels", swarmbox::Json::array()}}}},
                     {"seeds", {1, 2}}},
      "fuzz/study.json");
  lay_out(std::string(reinterpret_cast<const char*>(data), size));
  refused_cleanly([] { swarmbox::read_run_folder(folder(), 50); });
  refused_cleanly([] { swarmbox::read_study_folder(study, folder()); });
  refused_cleanly([] {
    std::ifstream in(folder() / "study.json");
    const swarmbox::Json d = swarmbox::Json::parse(in, nullptr, false);
    if (d.is_discarded()) return;
    swarmbox::read_study_folder(swarmbox::Study::from_description(d, folder() / "study.json"), folder());
  });
  return 0;
}

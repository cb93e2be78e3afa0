// swarmbox sweep -j N: N runs at once on this machine, and the study's files are the serial
// study's bytes (sweep_timing.csv aside: it records wall times), every run folder included.
#include <doctest/doctest.h>

#include <map>

#include "support.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

// every file under `folder` by its relative path, with its bytes
std::map<std::string, std::string> files_under(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().filename() != "sweep_timing.csv")
      files[entry.path().lexically_relative(folder).string()] = read_text(entry.path());
  return files;
}

Outcome sweep_into(const fs::path& out, const std::string& jobs) {
  return swarmbox_cli({"sweep", world_path("consensus_graph_path.yaml"), "--quiet", "--set", "time.duration=3",
                       "--set", "physics=euler", "--vary", "controller.gain=0.5,1,2", "--seeds", "1:3", "-j", jobs,
                       "--out", out.string()});
}

}  // namespace

TEST_CASE("sweep -j 2 and -j 4 write the serial study's files, byte for byte") {
  ScratchFolder dir("sweep-jobs");
  REQUIRE(sweep_into(dir.path() / "serial", "1").status == cli::kOk);
  const auto serial = files_under(dir.path() / "serial");
  CHECK(serial.size() > 9 * 4);  // nine runs' folders and the study's own files
  CHECK(serial.count("sweep.csv") == 1);
  for (const char* jobs : {"2", "4"}) {
    CAPTURE(jobs);
    const fs::path out = dir.path() / (std::string("j") + jobs);
    const Outcome o = sweep_into(out, jobs);
    REQUIRE(o.status == cli::kOk);
    const auto parallel = files_under(out);
    CHECK(parallel.size() == serial.size());
    for (const auto& [name, bytes] : serial) {
      CAPTURE(name);
      CHECK((parallel.count(name) && parallel.at(name) == bytes));
    }
  }
}

TEST_CASE("sweep -j refuses a count that is not a whole number of at least 1") {
  ScratchFolder dir("sweep-jobs-bad");
  const Outcome o = sweep_into(dir.path() / "out", "0");
  CHECK(o.status == cli::kBadInput);
  CHECK(o.err.find("≥ 1") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path() / "out"));
}

// Big swarms keep summary.json small: per-robot and per-pair detail moves to robots.csv and
// contacts.csv past kSummaryDetailLimit, and nothing is lost on the way.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "support.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/version.hpp"
#include "swarmbox/outputs/summary_detail.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

// 2,000 robots of radius 0.3 m at 5 per m²: thousands of overlapping pairs from the start
constexpr const char* kCrowd = R"(name: crowd
seed: 3
physics: euler
time: {dt: 0.01, duration: 0.02}
robots:
  - model: single_integrator
    radius: 0.3
    count: 2000
    position: {uniform: {min: [0, 0], max: [20, 20]}}
network: {type: radius, rho: 1}
controller: {type: consensus, gain: 0.1}
)";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("past 1,000 robots and pairs the detail goes to robots.csv and contacts.csv") {
  ScratchFolder dir("summary-detail");
  write_text(dir.path() / "crowd.yaml", kCrowd);
  const fs::path out = dir.path() / "out";
  const Outcome run =
      swarmbox_cli({"run", (dir.path() / "crowd.yaml").string(), "--out", out.string(), "--no-plots"});
  REQUIRE(run.status == cli::kOk);
  CHECK(run.out.find("wrote " + (out / "robots.csv").string()) != std::string::npos);
  const std::string summary_text = read_text(out / "summary.json");
  CHECK(summary_text.size() < 40'000);
  const auto summary = nlohmann::json::parse(summary_text);
  CHECK(summary["robots"]["count"] == 2000);
  CHECK(summary["robots"]["file"] == "robots.csv");
  CHECK_FALSE(summary["robots"].contains("list"));  // past the cap: the file only

  // robots.csv: a row per robot whose final state is the trajectory's last step
  const auto robots = lines_of(read_text(out / "robots.csv"));
  REQUIRE(robots.size() == 2001);
  CHECK(robots[0] == "robot,model,radius,x0,y0,theta0,v0,vx0,vy0,x,y,theta,v,vx,vy");
  const auto trajectory = lines_of(read_text(out / "trajectory.csv"));
  const std::string last_of_robot_7 = trajectory[trajectory.size() - 2000 + 7];  // step 2, robot 7
  std::istringstream row(robots[8]), traj(last_of_robot_7);
  std::vector<std::string> r, t;
  for (std::string cell; std::getline(row, cell, ',');) r.push_back(cell);
  for (std::string cell; std::getline(traj, cell, ',');) t.push_back(cell);
  REQUIRE(r.size() == 15);
  CHECK(r[0] == "7");
  CHECK(r[9] == t[3]);   // x
  CHECK(r[10] == t[4]);  // y

  // contacts.csv: every pair; the summary the closest 100 and the count
  const auto contacts = lines_of(read_text(out / "contacts.csv"));
  const std::size_t pairs = summary["collisions"]["pair_count"];
  CHECK(pairs > kSummaryDetailLimit);
  CHECK(contacts.size() == pairs + 1);
  REQUIRE(summary["collisions"]["pairs"].size() == kSummaryListed);
  double worst_listed = -1e9, deepest_overall = 0.0;
  for (const auto& p : summary["collisions"]["pairs"])
    worst_listed = std::max(worst_listed, p["min_clearance"].get<double>());
  for (std::size_t k = 1; k < contacts.size(); ++k)
    deepest_overall = std::min(deepest_overall, std::stod(contacts[k].substr(contacts[k].rfind(',') + 1)));
  CHECK(summary["collisions"]["pairs"][0]["min_clearance"].get<double>() >= deepest_overall);
  std::size_t deeper_than_listed = 0;
  for (std::size_t k = 1; k < contacts.size(); ++k)
    deeper_than_listed += std::stod(contacts[k].substr(contacts[k].rfind(',') + 1)) <= worst_listed;
  CHECK(deeper_than_listed >= kSummaryListed);  // the listed ones are the closest
  CHECK(deeper_than_listed <= kSummaryListed + 5);
}

TEST_CASE("small runs list every robot and pair in summary.json too, in the same shape as big ones") {
  ScratchFolder dir("summary-small");
  const fs::path out = dir.path() / "out";
  REQUIRE(swarmbox_cli({"run", world_path("consensus_all_to_all_5.yaml"), "--out", out.string(), "-q", "--no-plots"})
              .status == cli::kOk);
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK(summary["robots"]["count"] == 5);
  CHECK(summary["robots"]["file"] == "robots.csv");
  CHECK(summary["robots"]["list"].size() == 5);
  CHECK(summary["schema_version"] == kSummarySchemaVersion);
  CHECK(summary["swarmbox_version"] == SWARMBOX_VERSION_STRING);
  CHECK(lines_of(read_text(out / "robots.csv")).size() == 6);
  CHECK(!fs::exists(out / "contacts.csv"));
}

// report.html: what the page holds (from the run's own files) and, in headless Chromium, that it
// renders: every image loads and the video has a duration.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <regex>

#include "support.hpp"
#include "swarmbox/outputs/report_html.hpp"
#include "swarmbox/outputs/verdicts.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> wrote_files(const std::string& out, const std::string& extension) {
  std::vector<std::string> names;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("wrote ", 0) == 0 && fs::path(line.substr(6)).extension() == extension)
      names.push_back(fs::path(line.substr(6)).filename().string());
  return names;
}

std::string html_escaped(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else if (c == '\'')
      out += "&#39;";
    else
      out += c;
  }
  return out;
}

// Every src= and href= in the page.
std::vector<std::string> references(const std::string& page) {
  std::vector<std::string> refs;
  const std::regex attribute(R"re((?:src|href)="([^"]*)")re");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), attribute); it != std::sregex_iterator(); ++it)
    refs.push_back((*it)[1].str());
  return refs;
}

std::string find_chromium() {
  if (const char* chosen = std::getenv("SWARMBOX_CHROMIUM")) return fs::exists(chosen) ? chosen : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
      if (fs::exists(fs::path(dir) / name)) return (fs::path(dir) / name).string();
  return "";
}

std::string run_and_read(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  std::string out;
  std::array<char, 4096> buffer{};
  while (const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) out.append(buffer.data(), n);
  return out;
}

// Appended to a copy of the page (the shipped page has no script): after load, and once the video
// has decoded its first frame (loadeddata) or failed, writes what it found into the DOM for
// --dump-dom to read back.
constexpr const char* kCheckScript = R"js(<script>
(function () {
  function finish(video) {
    var broken = [];
    for (var i = 0; i < document.images.length; ++i) {
      var img = document.images[i];
      if (!(img.complete && img.naturalWidth > 0)) broken.push(img.getAttribute('src'));
    }
    var out = document.createElement('pre');
    out.id = 'swarmbox-check';
    out.textContent = 'images=' + document.images.length + ' broken=[' + broken.join(',') + '] video=' + video + ' end';
    document.body.appendChild(out);
  }
  window.addEventListener('load', function () {
    var v = document.querySelector('video');
    if (!v) return finish('none frame=0x0');
    function done() {
      if (v.error) finish('error:' + v.error.code + ':' + v.error.message.replace(/\s/g, '_') + ' frame=0x0');
      else finish(String(v.duration) + ' frame=' + v.videoWidth + 'x' + v.videoHeight);
    }
    if (v.readyState >= 2 || v.error) done();
    else { v.addEventListener('loadeddata', done); v.addEventListener('error', done); }
  });
})();
</script>
)js";

// Loads the run folder's report.html, with the check appended, in headless Chromium; returns the
// check's line ("images=N broken=[...] video=SECONDS frame=WxH end").
std::string rendered_check(const std::string& chromium, const fs::path& folder, const fs::path& profile) {
  std::string page = read_text(folder / "report.html");
  const std::size_t end = page.rfind("</body>");
  REQUIRE(end != std::string::npos);
  page.insert(end, kCheckScript);
  write_text(folder / "report_check.html", page);
  const std::string command = "timeout 120 '" + chromium +
                              "' --headless --no-sandbox --disable-gpu --allow-file-access-from-files "
                              "--no-first-run --mute-audio --user-data-dir='" +
                              profile.string() + "' --virtual-time-budget=20000 --dump-dom 'file://" +
                              fs::absolute(folder / "report_check.html").string() + "' 2>/dev/null";
  const std::string dom = run_and_read(command);
  fs::remove(folder / "report_check.html");
  const std::smatch found = [&] {
    std::smatch m;
    std::regex_search(dom, m, std::regex(R"re(<pre id="swarmbox-check">([^<]*)</pre>)re"));
    return m;
  }();
  if (found.empty()) {
    MESSAGE("Chromium's DOM dump (" << dom.size() << " bytes) has no check result; its tail: "
                                    << dom.substr(dom.size() > 400 ? dom.size() - 400 : 0));
    return "";
  }
  return found[1].str();
}

}  // namespace

TEST_CASE("report.html holds the run's world, verdicts, warnings, summary and every figure, all by relative links") {
  ScratchFolder scratch("report-page");
  const std::string out = scratch / "run";
  const Outcome run = swarmbox_cli({"run", world_path("consensus_graph_star.yaml"), "--out", out, "--set",
                                    "time.duration=2", "--set", "name=Star <S4> & \"friends\""});
  REQUIRE_MESSAGE(run.status == 0, run.err);
  CHECK(run.out.find("wrote " + (fs::path(out) / "report.html").string() + "\n") != std::string::npos);
  const std::string page = read_text(fs::path(out) / "report.html");
  REQUIRE(!page.empty());

  // the title and the world, escaped
  CHECK(page.find("<h1>Star &lt;S4&gt; &amp; &quot;friends&quot;</h1>") != std::string::npos);
  const std::string yaml = read_text(fs::path(out) / "world.yaml");
  CHECK(page.find("<pre>" + html_escaped(yaml) + "</pre>") != std::string::npos);
  // every verdict line the CLI printed, in its order
  const World world = lab_world("consensus_graph_star.yaml", {parse_override("time.duration=2")});
  std::size_t at = 0;
  std::istringstream printed(run.out);
  int verdicts = 0;
  for (std::string line; std::getline(printed, line);) {
    if (line.rfind("wrote ", 0) == 0) continue;
    at = page.find("<li>" + html_escaped(line) + "</li>", at);
    CHECK_MESSAGE(at != std::string::npos, line);
    ++verdicts;
  }
  CHECK(verdicts == 2);  // collisions, consensus
  CHECK(page.find("No warnings.") != std::string::npos);
  // every figure written, as an <img>, and the summary as tables
  const std::vector<std::string> figures = wrote_files(run.out, ".png");
  REQUIRE(figures.size() >= 3);
  for (const std::string& f : figures) CHECK(page.find("<img src=\"" + f + "\"") != std::string::npos);
  CHECK(page.find("<video") == std::string::npos);  // none was asked for
  CHECK(page.find("<td>physics</td><td>euler</td>") != std::string::npos);
  CHECK(page.find("<h3>Consensus</h3>") != std::string::npos);
  CHECK(page.find("<table class=\"matrix\">") != std::string::npos);  // the star's 4×4 Laplacian
  // self-contained: no script, every link relative and to a file that exists
  CHECK(page.find("<script") == std::string::npos);
  for (const std::string& ref : references(page)) {
    CHECK_MESSAGE(ref.find("//") == std::string::npos, ref);
    CHECK_MESSAGE(ref.find(':') == std::string::npos, ref);
    CHECK_MESSAGE(fs::exists(fs::path(out) / ref), ref);
  }
}

TEST_CASE("report.html shows a run's warnings and keeps big arrays out of its tables") {
  World world = lab_world("consensus_graph_star.yaml", {parse_override("time.duration=1")});
  RunResult result = simulate(world, {});
  result.warnings.push_back("a <made-up> warning");
  Json summary = Json::object();
  summary["physics"] = "euler";
  summary["series"] = Json::array();
  for (int i = 0; i < 500; ++i) summary["series"].push_back(i * 0.5);
  summary["block"] = Json{{"point", {1.5, -2.0}}, {"never", nullptr}, {"reached", true}, {"nested", {{"k", 3}}}};
  const std::string page = run_report_html(world, result, summary, OutputsWritten{});
  CHECK(page.find("<li>a &lt;made-up&gt; warning</li>") != std::string::npos);
  CHECK(page.find("500 values (in summary.json)") != std::string::npos);
  CHECK(page.find("249.5") == std::string::npos);
  CHECK(page.find("<td>point</td><td>[1.5, -2]</td>") != std::string::npos);
  CHECK(page.find("<td>never</td><td>—</td>") != std::string::npos);
  CHECK(page.find("<td>reached</td><td>yes</td>") != std::string::npos);
  CHECK(page.find("<td>nested.k</td><td>3</td>") != std::string::npos);
  CHECK(page.find("<section id=\"figures\">") == std::string::npos);  // no figures, no empty section
}

TEST_CASE("a sweep's report.html links every run's own report.html and shows the table and figures") {
  SweepReport r;
  r.title = "Consensus on four graphs";
  r.subtitle = "sweep of network.named";
  r.world_yaml = "name: x # <tag>\n";
  r.header = {"value", "rate"};
  r.rows = {{"path", "0.586"}, {"star", "n/a & never"}};
  r.figures = {"sweep.png", "sweep.svg", "compare_trajectories.png"};
  r.runs = {{"path", "0_path", "consensus: all meet"}, {"a<b", "1_a_b/", ""}};
  const std::string page = sweep_report_html(r);
  CHECK(page.find("<h1>Consensus on four graphs</h1>") != std::string::npos);
  CHECK(page.find("<td>n/a &amp; never</td>") != std::string::npos);
  CHECK(page.find("<img src=\"sweep.png\"") != std::string::npos);
  CHECK(page.find("<a href=\"sweep.svg\">sweep.svg</a>") != std::string::npos);  // the SVG twin, linked
  CHECK(page.find("<img src=\"sweep.svg\"") == std::string::npos);
  CHECK(page.find("<img src=\"compare_trajectories.png\"") != std::string::npos);
  CHECK(page.find("<a href=\"0_path/report.html\">path</a>") != std::string::npos);
  CHECK(page.find("consensus: all meet") != std::string::npos);
  CHECK(page.find("<a href=\"1_a_b/report.html\">a&lt;b</a>") != std::string::npos);
  CHECK(page.find("<pre>name: x # &lt;tag&gt;\n</pre>") != std::string::npos);
  CHECK(page.find("<script") == std::string::npos);
}

TEST_CASE("report.html renders in headless Chromium: every image loads and the video has a duration") {
  const std::string chromium = find_chromium();
  REQUIRE_MESSAGE(!chromium.empty(),
                  "headless Chromium not found (chromium, chromium-browser or google-chrome on PATH, or "
                  "SWARMBOX_CHROMIUM): install Debian's chromium package (scripts/setup.sh does)");
  ScratchFolder scratch("report-chromium");
  const fs::path out = scratch.path() / "run";
  const Outcome run =
      swarmbox_cli({"run", world_path("consensus_graph_star.yaml"), "--out", out.string(), "--set", "time.duration=3",
                    "--video", "--frames", "--fps", "10", "--size", "640x360"});
  REQUIRE_MESSAGE(run.status == 0, run.err);
  const std::size_t figures = wrote_files(run.out, ".png").size();
  REQUIRE(figures >= 3);

  const std::string check = rendered_check(chromium, out, scratch.path() / "profile");
  INFO("Chromium's check: ", check);
  std::smatch m;
  REQUIRE(
      std::regex_match(check, m, std::regex(R"(images=(\d+) broken=\[([^\]]*)\] video=(\S+) frame=(\d+)x(\d+) end)")));
  CHECK(std::stoul(m[1].str()) == figures);
  CHECK(m[2].str().empty());
  const std::string video = m[3].str();
  REQUIRE_MESSAGE(video.rfind("error", 0) != 0, "Chromium cannot play video.mp4: " << video);
  const double seconds = std::strtod(video.c_str(), nullptr);
  CHECK(std::isfinite(seconds));
  // frame j shows t = j/fps, so 3 s at 10 fps are 31 frames: 3.1 s of video
  const std::smatch frames = [&] {
    std::smatch f;
    std::regex_search(run.out, f, std::regex(R"(wrote (\d+) frames in)"));
    return f;
  }();
  REQUIRE(!frames.empty());
  CHECK(seconds == doctest::Approx(std::stod(frames[1].str()) / 10.0).epsilon(0.01));
  CHECK(m[4].str() == "640");  // its first frame decoded: Debian's Chromium plays our H.264
  CHECK(m[5].str() == "360");

  // and the check does fail: a figure gone is named as broken
  const std::string gone = wrote_files(run.out, ".png").front();
  fs::remove(out / gone);
  const std::string after = rendered_check(chromium, out, scratch.path() / "profile");
  CHECK(after.find("broken=[" + gone) != std::string::npos);
}

#include "swarmbox/report/pdf_print.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

std::string tail_of(const fs::path& log, std::size_t lines) {
  std::ifstream in(log);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);)
    if (line.find("dbus") == std::string::npos) all.push_back(line);  // a headless machine has no session bus
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += "\n  " + all[i];
  return out;
}

// A file: URL, the characters a URL gives meaning to percent-encoded (a TMPDIR with '#' or '%').
std::string file_url(const fs::path& file) {
  static const char* hex = "0123456789ABCDEF";
  std::string url = "file://";
  for (unsigned char c : file.string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      url += static_cast<char>(c);
    } else {
      url += '%';
      url += hex[c >> 4];
      url += hex[c & 15];
    }
  }
  return url;
}

// A PDF opens with "%PDF-" and ends with "%%EOF" (and perhaps an end of line)
bool whole_pdf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[5] = {};
  in.read(head, 5);
  if (!in || std::string(head, 5) != "%PDF-") return false;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 32);
  std::string end(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(end.data(), tail);
  return in && end.find("%%EOF") != std::string::npos;
}

}  // namespace

std::string find_chromium() {
  if (const char* chosen = std::getenv("SWARMBOX_CHROMIUM"); chosen && *chosen) return fs::exists(chosen) ? chosen : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
      if (!dir.empty() && access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
  return "";
}

void print_pdf(const std::string& chromium, const fs::path& html, const fs::path& pdf, const fs::path& scratch,
               double timeout_s, CancelFlag cancel) {
  const fs::path log = scratch / "chromium.log";
  std::vector<std::string> args{chromium,
                                "--headless",
                                "--no-sandbox",  // root in CI containers has no user namespace for the sandbox
                                "--disable-gpu",
                                "--no-first-run",
                                "--mute-audio",
                                "--no-pdf-header-footer",  // the page's own footer, not the file's path
                                "--user-data-dir=" + (scratch / "profile").string(),
                                "--print-to-pdf=" + pdf.string(),
                                file_url(fs::absolute(html))};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start Chromium to print the PDF: fork failed");
  if (pid == 0) {
    setpgid(0, 0);  // its own group: a timeout stops Chromium's helpers too
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (cancel.raised()) {  // a signal: Chromium's whole group goes with the command
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      throw RunCancelled();
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      throw std::runtime_error("Chromium did not print the PDF within " + std::to_string(static_cast<int>(timeout_s)) +
                               " s" + tail_of(log, 5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(-pid, SIGKILL);  // helpers it left behind
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(pdf, ec) || fs::file_size(pdf, ec) == 0)
    throw std::runtime_error(std::string("Chromium (") + chromium + ") did not print the PDF" +
                             (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")" : "") +
                             tail_of(log, 5));
  if (!whole_pdf(pdf))
    throw std::runtime_error(std::string("Chromium (") + chromium + ") wrote something that is not a whole PDF (no %PDF- "
                             "header or no %%EOF at its end)" + tail_of(log, 5));
}

}  // namespace swarmbox

#pragma once
// The browser tests' harness: headless Chromium opens a page from disk, writes a screenshot and
// the DOM after the page ran, and reports what reached the console.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace strata::viewer::test {

/// Chromium's program: $STRATA_CHROMIUM, else the first of chromium, chromium-browser and
/// google-chrome on the PATH; nullopt when there is none.
inline std::optional<std::string> find_chromium() {
  if (const char* e = std::getenv("STRATA_CHROMIUM"); e && *e) return std::string(e);
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::vector<std::string> folders;
  for (std::string d; std::getline(dirs, d, ':');) folders.push_back(d);
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    for (const std::string& d : folders) {
      const std::filesystem::path p = std::filesystem::path(d) / name;
      if (!d.empty() && std::filesystem::exists(p)) return p.string();
    }
  }
  return std::nullopt;
}

struct PageRun {
  int exit_code = -1;
  std::string dom;                   ///< The DOM after the page ran (--dump-dom).
  std::vector<std::string> console;  ///< Console messages of the page, one per line.
  std::string screenshot;            ///< Path of the PNG.
  /// The value of attribute `name` of the <html> element, "" when absent.
  std::string attribute(const std::string& name) const {
    const std::string key = " " + name + "=\"";
    const std::size_t end_of_tag = dom.find('>', dom.find("<html"));
    const std::size_t at = dom.find(key);
    if (at == std::string::npos || at > end_of_tag) return {};
    const std::size_t a = at + key.size();
    return dom.substr(a, dom.find('"', a) - a);
  }
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Opens `page` (a file, with an optional "#fragment") in a fresh profile at width x height and
/// waits `budget_ms` of virtual time. Console lines are those Chromium logs as CONSOLE, except
/// the driver's note that a read-back stalled, which the screenshot itself causes.
inline PageRun open_page(const std::string& chromium, const std::string& page,
                         const std::string& png, int width = 640, int height = 480,
                         int budget_ms = 1000) {
  const std::filesystem::path work = std::filesystem::path(png).replace_extension("");
  const std::string profile = work.string() + "_profile", out = work.string() + "_dom.html",
                    err = work.string() + "_stderr.txt";
  std::filesystem::remove_all(profile);
  const std::string cmd =
      "'" + chromium + "' --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader " +
      "--disable-quic --no-first-run --disable-background-networking --disable-component-update " +
      "--disable-sync --user-data-dir='" + profile + "' --enable-logging=stderr --v=0 " +
      "--window-size=" + std::to_string(width) + "," + std::to_string(height) +
      " --virtual-time-budget=" + std::to_string(budget_ms) + " --screenshot='" + png +
      "' --dump-dom 'file://" + page + "' >'" + out + "' 2>'" + err + "'";
  PageRun r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.dom = read_text(out);
  r.screenshot = png;
  std::stringstream lines(read_text(err));
  for (std::string line; std::getline(lines, line);) {
    if (line.find(":CONSOLE") != std::string::npos &&
        line.find("GPU stall due to ReadPixels") == std::string::npos)
      r.console.push_back(line);
  }
  std::filesystem::remove_all(profile);
  return r;
}

/// Several pages at once (each its own browser), in the order given.
inline std::vector<PageRun> open_pages(
    const std::string& chromium, const std::vector<std::pair<std::string, std::string>>& pages,
    int width = 640, int height = 480) {
  std::vector<PageRun> runs(pages.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < pages.size(); ++i) {
    threads.emplace_back(
        [&, i] { runs[i] = open_page(chromium, pages[i].first, pages[i].second, width, height); });
  }
  for (std::thread& t : threads) t.join();
  return runs;
}

}  // namespace strata::viewer::test

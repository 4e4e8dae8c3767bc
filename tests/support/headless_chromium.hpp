#pragma once
/// Opens a page as a reader would, in headless Chromium (Debian's `chromium`): the DOM after
/// its scripts ran, every line it wrote to the console (an uncaught error, a failed image, a
/// console.error: the project's pages write none) and a screenshot.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "render/io/png_io.hpp"
#include "tests/support/scratch_dir.hpp"

namespace kinsim::testing {

/// The chromium executable on PATH, or "" when the machine has none.
inline std::string chromium_binary() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / "chromium";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

struct ShownPage {
  int code = -1;                     ///< chromium's exit status
  std::string dom;                   ///< the document after its scripts ran
  std::vector<std::string> console;  ///< the page's console messages, one per line
  std::filesystem::path screenshot;  ///< 1200 x 900 PNG
};

/// One headless run on `page` (an absolute path; `fragment`, URL-encoded, after a '#'), its
/// files in `work`.
inline ShownPage show_in_chromium(const std::filesystem::path& page,
                                  const std::filesystem::path& work,
                                  const std::string& fragment = "") {
  ShownPage shown;
  shown.screenshot = work / "screenshot.png";
  const std::filesystem::path dom = work / "dom.html", log = work / "chromium.log";
  const std::string cmd = "timeout 60 " + chromium_binary() +
                          " --headless=new --no-sandbox --disable-gpu --enable-logging=stderr"
                          " --v=0 --no-first-run --user-data-dir=" +
                          (work / "profile").string() +
                          " --window-size=1200,900 --screenshot=" + shown.screenshot.string() +
                          " --dump-dom 'file://" + page.string() +
                          (fragment.empty() ? "" : "#" + fragment) + "' >" + dom.string() + " 2>" +
                          log.string();
  const int status = std::system(cmd.c_str());
  shown.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  shown.dom = slurp(dom);
  std::stringstream lines(slurp(log));
  for (std::string line; std::getline(lines, line);)
    if (line.find(":CONSOLE") != std::string::npos) shown.console.push_back(line);
  return shown;
}

/// How many distinct colours a PNG holds (a blank page has one or two).
inline std::size_t distinct_colours(const std::filesystem::path& png) {
  const PngImage image = read_png(png);
  std::set<std::tuple<int, int, int>> colours;
  const int c = image.channels;
  for (std::size_t i = 0; i + 2 < image.samples.size(); i += static_cast<std::size_t>(c))
    colours.emplace(image.samples[i], c >= 3 ? image.samples[i + 1] : image.samples[i],
                    c >= 3 ? image.samples[i + 2] : image.samples[i]);
  return colours.size();
}

/// How many times `text` occurs in `s`.
inline std::size_t occurrences(const std::string& s, const std::string& text) {
  std::size_t n = 0;
  for (std::size_t p = s.find(text); p != std::string::npos; p = s.find(text, p + text.size())) ++n;
  return n;
}

}  // namespace kinsim::testing

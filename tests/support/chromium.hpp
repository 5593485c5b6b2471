#pragma once
// Opens an HTML page in headless Chromium (Debian: chromium) with a probe that reports, once the
// page has loaded, how many of its images are shown, how many script errors occurred, and the time
// from navigation start to the end of the load event.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/scratch_dir.hpp"

namespace robosmc::test {

inline constexpr const char* kChromium = "/usr/bin/chromium";

struct ChromiumResult {
  int exit_status = -1;
  long images = -1, shown = -1, errors = -1;  // -1: the probe did not report
  double load_ms = -1.0;
  std::string log;  // Chromium's stderr (console messages among it)
};

/// Writes `html` with the probe to `dir`/probe.html and opens it (at most 90 s).
inline ChromiumResult open_in_chromium(const std::string& html, const std::filesystem::path& dir) {
  std::string probed = html;
  probed.insert(probed.find("<head>") + 6,
                "<script>window.robosmcErrors=0;window.addEventListener('error',"
                "()=>{window.robosmcErrors++;});</script>");
  probed.insert(probed.rfind("</body>"),
                "<script>window.addEventListener('load',()=>{const all=[...document.images];"
                "const shown=all.filter(i=>i.complete&&i.naturalWidth>0&&"
                "i.getBoundingClientRect().height>0).length;"
                "const t=performance.getEntriesByType('navigation')[0];"
                "const p=document.createElement('p');p.id='robosmc-check';p.textContent="
                "'figures '+shown+' of '+all.length+' errors '+window.robosmcErrors+' load '+"
                "Math.round(t.loadEventStart);document.body.appendChild(p);});</script>");
  std::ofstream(dir / "probe.html") << probed;
  const std::string command =
      std::string("timeout 90 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --enable-logging=stderr --v=0 --user-data-dir='" +
      (dir / "profile").string() + "' --dump-dom 'file://" + (dir / "probe.html").string() +
      "' >'" + (dir / "dom.html").string() + "' 2>'" + (dir / "chromium.log").string() + "'";
  ChromiumResult r;
  r.exit_status = std::system(command.c_str());
  r.log = read_file(dir / "chromium.log");
  const std::string dom = read_file(dir / "dom.html");
  std::smatch m;
  if (std::regex_search(
          dom, m,
          std::regex("robosmc-check\">figures (\\d+) of (\\d+) errors (\\d+) load (\\d+)<"))) {
    r.shown = std::stol(m[1]);
    r.images = std::stol(m[2]);
    r.errors = std::stol(m[3]);
    r.load_ms = std::stod(m[4]);
  }
  return r;
}

}  // namespace robosmc::test

// Renders a page of report.cpp (report.html, comparison.html) in headless Chromium and reads back its
// machine-readable render status, <pre id="ped-status">: {"charts": [{"title", "points"}...], "errors": [...]}.
//   if (!ped::test::have_chromium()) GTEST_SKIP() << ped::test::kNoChromium;
//   const auto r = ped::test::render_in_chromium(page, tmp / "profile");
//   ASSERT_TRUE(r.error.empty()) << r.error;
//   EXPECT_TRUE(r.status["errors"].empty());
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace ped::test {

inline constexpr const char* kChromium = "/usr/bin/chromium";
inline constexpr const char* kNoChromium =
    "/usr/bin/chromium is not installed (Debian's chromium renders the page; apps/quickstart.sh installs it)";

inline bool have_chromium() { return std::filesystem::exists(kChromium); }

/// Chart.js, inlined into every page (report.h write_report's default path).
inline constexpr const char* kChartJs = "/usr/share/javascript/chart.js/chart.min.js";
inline constexpr const char* kNoChartJs =
    "/usr/share/javascript/chart.js/chart.min.js is not installed (Debian's libjs-chart.js; apps/quickstart.sh installs it)";
inline bool have_chartjs() { return std::filesystem::exists(kChartJs); }

struct RenderStatus {
  nlohmann::json status;  ///< the parsed ped-status (when error is empty)
  std::string error;      ///< why no status could be read ("" when it was)
  std::string dom;        ///< the page's DOM after the scripts ran (--dump-dom)
};

namespace chromium_detail {

inline std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string capture(const std::string& cmd) {
  std::array<char, 4096> buf{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return out;
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p.get())) out += buf.data();
  return out;
}

/// The text of a serialised DOM text node: &lt; &gt; &amp; &nbsp; back to characters (quotes are not escaped).
inline std::string unescaped(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == '&') {
      bool done = false;
      for (const auto& [ent, ch] : {std::pair<const char*, const char*>{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"},
                                    {"&nbsp;", "\xC2\xA0"}}) {
        const std::string e = ent;
        if (s.compare(i, e.size(), e) == 0) {
          o += ch;
          i += e.size();
          done = true;
          break;
        }
      }
      if (done) continue;
    }
    o += s[i++];
  }
  return o;
}

}  // namespace chromium_detail

/// Loads `page` (a local file) in headless Chromium with its own profile folder `profile_dir`, lets its scripts
/// run (5 s of virtual time, at most 120 s of wall time) and parses the ped-status element of the resulting DOM.
inline RenderStatus render_in_chromium(const std::string& page, const std::string& profile_dir) {
  using namespace chromium_detail;
  RenderStatus r;
  std::string cmd = "timeout 120 ";
  cmd += kChromium;
  cmd += " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --user-data-dir=";
  cmd += shell_quoted(profile_dir);
  cmd += " --virtual-time-budget=5000 --dump-dom ";
  cmd += shell_quoted("file://" + std::filesystem::absolute(page).string());
  cmd += " 2>/dev/null";
  r.dom = capture(cmd);
  const std::string open = "<pre id=\"ped-status\" hidden=\"\">";
  const auto a = r.dom.find(open);
  if (a == std::string::npos) {
    r.error = "no render status in the page's DOM (" + std::to_string(r.dom.size()) + " bytes of DOM from chromium)";
    return r;
  }
  const auto b = r.dom.find("</pre>", a);
  if (b == std::string::npos) {
    r.error = "the render status element is not closed";
    return r;
  }
  const std::string body = unescaped(r.dom.substr(a + open.size(), b - a - open.size()));
  try {
    r.status = nlohmann::json::parse(body);
  } catch (const nlohmann::json::exception& e) {
    r.error = std::string("the render status is not JSON (") + e.what() + "): " + body.substr(0, 200);
    return r;
  }
  if (!r.status.is_object() || !r.status.contains("charts") || !r.status.contains("errors"))
    r.error = "the render status has no charts and errors: " + body.substr(0, 200);
  return r;
}

}  // namespace ped::test

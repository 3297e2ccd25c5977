// results/<suite>/index.html in a real browser: Debian's chromium, headless, opens the page of a
// rendered run from disk, filters it to the failures and opens a rendered failure. The page must
// run without a console message, load every file it names, count the failures as episodes.csv
// does, and show the episode's frames, video and contact sheet; its screenshot must not be blank.
//
// By default the test renders its own small run (tests/testdata/suites/report_page.yaml). With
// FURROW_REPORT_RESULTS=DIR it tests that results folder instead (a rendered quick run), and with
// FURROW_SCREENSHOT=FILE it keeps the screenshot (the README's docs/images/report_page.png).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "furrow/episode/episode_row.h"
#include "furrow/io/process.h"
#include "furrow/sim/episode_render.h"
#include "furrow/sim/render.h"
#include "test_util.h"

namespace furrow {
namespace {

using testing::read_file;
namespace fs = std::filesystem;

/// A screenshot whose grey level varies less than this is blank [(8-bit level)^2]: a page of
/// text and pictures varies by thousands, a white page by 0.
constexpr double kNotBlank = 200.0;
/// The most a page may take to load and run its script, in the browser's virtual time [ms].
constexpr int kVirtualTimeMs = 10000;
constexpr double kBrowserTimeout = 120.0;  // [s] of wall time for one browser run

struct Page {
  bool ran = false;
  std::string dom, log;
};

class ReportPage : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!io::program_installed("chromium")) {
      // CI installs it (./furrow test): there, its absence is a failure, not a skip
      if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") FAIL() << "chromium is not installed";
      GTEST_SKIP() << "chromium is not installed (./furrow test installs it)";
    }
    if (const char* given = std::getenv("FURROW_REPORT_RESULTS")) {
      results_ = fs::absolute(given).string();
    } else {
      results_ = dir_.file("results");
      const auto run = testing::run_furrow("run " + std::string(FURROW_TESTDATA_DIR) +
                                           "/suites/report_page.yaml --jobs 2 --out " + results_);
      ASSERT_EQ(run.exit_code, 0) << run.output;
    }
    ASSERT_TRUE(fs::exists(results_ + "/index.html"));
  }

  /// chromium on `url_suffix` ("#outcome=failure") of the page: its DOM after the script ran, or
  /// (`screenshot`) a PNG of the window.
  Page open(const std::string& url_suffix, const std::string& screenshot = "") const {
    std::vector<std::string> argv = {"chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                     "--user-data-dir=" + dir_.file("profile"), "--enable-logging=stderr", "--v=0",
                                     "--virtual-time-budget=" + std::to_string(kVirtualTimeMs)};
    if (screenshot.empty()) argv.push_back("--dump-dom");
    else argv.insert(argv.end(), {"--screenshot=" + screenshot, "--window-size=1280,1500", "--hide-scrollbars"});
    argv.push_back("file://" + results_ + "/index.html" + url_suffix);
    io::ProcessOptions options;
    options.timeout_s = kBrowserTimeout;
    const io::ProcessResult r = io::run_process(argv, "", options);
    return {r.started && r.exit_code == 0, r.out, r.err};
  }

  /// The rows of episodes.csv.
  std::vector<episode::EpisodeRow> rows() const {
    std::istringstream csv(read_file(results_ + "/episodes.csv"));
    std::string line;
    std::getline(csv, line);
    std::vector<episode::EpisodeRow> out;
    while (std::getline(csv, line)) {
      if (!line.empty()) out.push_back(episode::parse_row(line, "episodes.csv"));
    }
    return out;
  }

  /// The first failed episode the page can show rendered, from the page's own data: its id (-1
  /// if none) and its folder under the results.
  struct Rendered {
    int id = -1;
    std::string dir;
  };
  Rendered first_rendered_failure() const {
    const std::string html = read_file(results_ + "/index.html");
    const std::string open = "<script type=\"application/json\" id=\"furrow-data\">";
    const size_t a = html.find(open);
    const size_t b = html.find("</script>", a);
    if (a == std::string::npos || b == std::string::npos) return {};
    const nlohmann::json data = nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
    for (const nlohmann::json& row : data.at("rows")) {  // id, ..., success (6), ..., render (10)
      const int render = row.at(10).get<int>();
      if (row.at(6) == 0 && render >= 0) {
        return {row.at(0).get<int>(), results_ + "/" + data.at("renders").at(size_t(render)).at("dir").get<std::string>()};
      }
    }
    return {};
  }

  testing::ScratchDir dir_;
  std::string results_;
};

/// Every line the browser logged from the page's console (an uncaught error among them).
std::string console_lines(const std::string& log) {
  std::string out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find(":CONSOLE") != std::string::npos) out += line + "\n";
  }
  return out;
}

std::string element(const std::string& dom, const std::string& id) {
  const std::regex re("<[a-z0-9]+ [^>]*id=\"" + id + "\"[^>]*>([^<]*)");
  std::smatch m;
  return std::regex_search(dom, m, re) ? m[0].str() + "|" + m[1].str() : "";
}

// one test, in three steps, because its run (rendering) is the expensive part
TEST_F(ReportPage, FiltersShowsAndLinksOnlyWhatExists) {
  SCOPED_TRACE("filtered to the failures, one of them open");
  size_t failures = 0;
  for (const episode::EpisodeRow& r : rows()) failures += !r.success;
  ASSERT_GT(failures, 0u) << "the run has no failure to look at";
  const int id = first_rendered_failure().id;
  ASSERT_GE(id, 0) << "no failed episode was rendered";

  const Page page = open("#outcome=failure&episode=" + std::to_string(id));
  ASSERT_TRUE(page.ran) << page.log;
  EXPECT_EQ(console_lines(page.log), "") << "the page's script printed or threw";
  EXPECT_EQ(element(page.dom, "load-errors"), "<p id=\"load-errors\">|") << "a file the page names did not load";
  EXPECT_NE(element(page.dom, "count").find(">" + std::to_string(failures)), std::string::npos)
      << element(page.dom, "count") << " against " << failures << " failures in episodes.csv";
  size_t shown = 0;
  for (size_t at = page.dom.find("<tr class=\"failure"); at != std::string::npos; at = page.dom.find("<tr class=\"failure", at + 1)) ++shown;
  EXPECT_EQ(shown, failures);
  EXPECT_EQ(page.dom.find("<tr class=\"success"), std::string::npos) << "a success is shown under outcome=failure";

  // the episode's viewer is open with its frames, its video and its contact sheet
  EXPECT_NE(page.dom.find("<div id=\"viewer\">"), std::string::npos) << "the viewer is hidden";
  EXPECT_NE(element(page.dom, "viewer-title").find("episode " + std::to_string(id) + ":"), std::string::npos);
  EXPECT_NE(element(page.dom, "viewer-why").find("FAILED"), std::string::npos);
  EXPECT_TRUE(std::regex_search(page.dom, std::regex("id=\"scrubber-frame\"[^>]*src=\"[^\"]*/frame_0000.png\"|src=\"[^\"]*/frame_0000.png\"[^>]*id=\"scrubber-frame\"")))
      << "no first frame in the scrubber";
  EXPECT_TRUE(std::regex_search(page.dom, std::regex("<video[^>]*src=\"[^\"]*/episode.mp4\"")) ||
              !io::program_installed("ffmpeg"))
      << "no video";
  EXPECT_TRUE(std::regex_search(page.dom, std::regex("src=\"[^\"]*/contact_sheet.png\"")));

  SCOPED_TRACE("a screenshot");
  const char* keep = std::getenv("FURROW_SCREENSHOT");
  const std::string png = keep ? fs::absolute(keep).string() : dir_.file("page.png");
  const Page shot_page = open("#outcome=failure&episode=" + std::to_string(id), png);
  ASSERT_TRUE(shot_page.ran) << shot_page.log;
  const sim::RgbImage shot = sim::read_png(png);
  EXPECT_EQ(shot.width, 1280);
  EXPECT_GT(sim::grey_variance(shot), kNotBlank);

  SCOPED_TRACE("a file gone");
  if (std::getenv("FURROW_REPORT_RESULTS")) return;  // never changes a results folder it was given
  const Rendered failure = first_rendered_failure();
  const std::string url = "#episode=" + std::to_string(failure.id);
  ASSERT_TRUE(fs::remove(failure.dir + "/contact_sheet.png"));
  const Page missing = open(url);
  ASSERT_TRUE(missing.ran) << missing.log;
  EXPECT_NE(element(missing.dom, "load-errors").find("contact_sheet.png"), std::string::npos)
      << "the page did not say that the contact sheet is missing";

  const auto report = testing::run_furrow("report " + results_);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const Page again = open(url);
  ASSERT_TRUE(again.ran) << again.log;
  EXPECT_EQ(element(again.dom, "load-errors"), "<p id=\"load-errors\">|");
  EXPECT_EQ(again.dom.find("contact_sheet.png\""), std::string::npos) << "the new page still links the sheet";
  EXPECT_NE(again.dom.find("/frame_0000.png"), std::string::npos) << "the frames are still there";
}

}  // namespace
}  // namespace furrow

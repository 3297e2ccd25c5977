// results/<suite>/index.html: report.md as HTML, and every episode in a table that filters, with
// the rendered ones viewable (contact sheet, frame scrubber, video). Static: one file, its
// script and style inside (web/), that works opened from disk; it links only files that exist.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "furrow/io/files.h"
#include "furrow/io/html.h"
#include "furrow/render/episode_renderer.h"
#include "report_assets.h"
#include "suite_results.h"

namespace furrow::suite::detail {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

/// What of a rendered episode's folder exists, as the page's script reads it ("renders").
/// `render.json` (written by the renderer) adds the camera, the frame rate and whether the plan
/// was animated; a folder without one (an older render) still shows what it holds.
json rendered_episode(const fs::path& dir, const std::string& link) {
  std::error_code ec;
  const auto has = [&](const std::string& name) { return fs::is_regular_file(dir / name, ec); };
  int frames = 0;
  char name[32];
  for (;; ++frames) {
    std::snprintf(name, sizeof name, "frame_%04d.png", frames);
    if (!has(name)) break;
  }
  json v = {{"dir", link}, {"frames", frames}, {"sheet", has("contact_sheet.png")}, {"mp4", has("episode.mp4")},
            {"fps", 10.0}, {"camera", "front"}, {"animated", false}};
  if (has("render.json")) {
    const json meta = json::parse(io::read_text((dir / "render.json").string()), nullptr, false);
    if (meta.is_object()) {
      if (meta.contains("fps") && meta["fps"].is_number() && meta["fps"].get<double>() > 0) v["fps"] = meta["fps"];
      if (meta.contains("camera") && meta["camera"].is_string()) v["camera"] = meta["camera"];
      if (meta.contains("animated") && meta["animated"].is_boolean()) v["animated"] = meta["animated"];
    }
  }
  return v;
}

/// The page's data: the episodes (as episodes.csv, in its order: "id" is `furrow render
/// --episode`'s) and the rendered ones found under renders_dir.
json page_data(const SuiteSpec& suite, const std::vector<Row>& rows, const std::string& out,
               const std::string& renders_dir) {
  json d;
  d["suite"] = suite.name;
  d["default_seed"] = io::kDefaultDemoSeed;
  d["columns"] = {"id", "session", "task", "method", "seed", "target", "success", "reason", "detail", "npe", "render"};
  d["rows"] = json::array();
  d["renders"] = json::array();
  std::map<std::string, int> render_of;  // episode folder -> index in "renders", -1 if none
  const fs::path root = fs::path(out);
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    int render = -1;
    if (!renders_dir.empty()) {
      // session 3's episodes have their own folder (render_selected)
      const std::string group = r.session == 3 ? "harvesting_plant" : r.task;
      const std::string dir =
          render::episode_dir(renders_dir, group, method_of(r, suite), r.target_id, r.demo_seed);
      const auto found = render_of.find(dir);
      if (found != render_of.end()) {
        render = found->second;
      } else {
        const std::string link = fs::path(dir).lexically_relative(root).generic_string();
        std::error_code ec;
        if (io::is_relative_link(link) && fs::is_directory(dir, ec)) {
          const json v = rendered_episode(dir, link);
          if (v["frames"].get<int>() > 0 || v["sheet"].get<bool>() || v["mp4"].get<bool>()) {
            render = static_cast<int>(d["renders"].size());
            d["renders"].push_back(v);
          }
        }
        render_of[dir] = render;
      }
    }
    d["rows"].push_back({i, r.session, r.task, label_of(r), r.demo_seed, r.target_id, r.success ? 1 : 0, r.reason,
                         r.detail, std::isfinite(r.npe) ? json(r.npe) : json(), render});
  }
  return d;
}

std::string select(const std::string& id, const std::string& label) {
  return "<label>" + label + " <select id=\"filter-" + id + "\"></select></label>\n";
}

}  // namespace

std::string report_html(const SuiteSpec& suite, const std::vector<Row>& rows, const std::string& report_md,
                        const std::string& out, const std::string& renders_dir) {
  const json data = page_data(suite, rows, out, renders_dir);
  const std::string name = io::html_escape(suite.name);
  std::ostringstream h;
  h << "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>furrow: " << name << "</title>\n<style>\n" << kReportCss << "</style>\n</head>\n<body>\n"
    << "<h1>furrow results: suite <code>" << name << "</code></h1>\n"
    << "<nav><a href=\"#episodes\">Episodes</a><a href=\"#report\">Report</a><a href=\"report.md\">report.md</a>"
    << "<a href=\"episodes.csv\">episodes.csv</a><a href=\"summary.json\">summary.json</a></nav>\n"
    << "<p id=\"load-errors\"></p>\n"
    << "<section id=\"episodes\">\n<h2>Episodes</h2>\n"
    << "<p class=\"muted\">Filter the episodes; click one to see it. An episode with <b>view</b> was rendered "
       "(<code>furrow run --render</code>, or <code>furrow render --results DIR --episode ID</code> and then "
       "<code>furrow report DIR</code>): its contact sheet, a frame scrubber (the arrow keys step) and its "
       "video.</p>\n<div class=\"filters\">\n"
    << select("task", "task") << select("method", "method") << select("seed", "seed") << select("outcome", "outcome")
    << select("reason", "reason")
    << "<label><input type=\"checkbox\" id=\"filter-rendered\"> rendered only</label>\n"
    << "<span><b id=\"count\">0</b> of " << rows.size() << " episodes<span id=\"count-note\"></span></span>\n</div>\n"
    << "<div class=\"scroll\"><table id=\"episode-table\"><thead><tr><th>id</th><th>session</th><th>task</th>"
       "<th>method</th><th>seed</th><th>target</th><th>outcome</th><th>reason</th><th>detail</th><th>NPE</th>"
       "<th>render</th></tr></thead>\n<tbody id=\"episode-rows\"></tbody></table></div>\n"
    << "<div id=\"viewer\" hidden>\n<h3 id=\"viewer-title\"></h3>\n<p class=\"why\" id=\"viewer-why\"></p>\n"
    << "<p class=\"muted\" id=\"viewer-none\">Not rendered: <code>furrow render --results . --episode ID</code> "
       "draws it, then <code>furrow report .</code> adds it here.</p>\n"
    << "<div id=\"viewer-media\">\n<p class=\"muted\" id=\"viewer-camera\"></p>\n<div class=\"media\">\n"
    << "<figure id=\"scrubber\"><img id=\"scrubber-frame\" alt=\"frame\">\n<div class=\"scrub\"><button "
       "id=\"play\">play</button><input type=\"range\" id=\"scrub-range\" min=\"0\" max=\"0\" value=\"0\">"
       "<span id=\"scrub-time\"></span></div>\n<figcaption>frames</figcaption></figure>\n"
    << "<figure><video id=\"video\" controls preload=\"metadata\"></video><figcaption>video</figcaption></figure>\n"
    << "</div>\n<figure id=\"sheet\"><img id=\"sheet-img\" alt=\"contact sheet\"><figcaption>contact sheet: "
       "keyframes, the segment boundaries and the failure among them. Blue: the plan (red outside the white "
       "workspace box); orange: the demonstration at the target; yellow: the target; red spheres: "
       "contacts.</figcaption></figure>\n</div>\n</div>\n</section>\n"
    << "<section id=\"report\">\n" << io::markdown_to_html(report_md) << "</section>\n"
    << "<script type=\"application/json\" id=\"furrow-data\">" << io::json_for_script(data.dump(-1, ' ', false, json::error_handler_t::replace)) << "</script>\n"
    << "<script>\n" << kReportJs << "</script>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace furrow::suite::detail

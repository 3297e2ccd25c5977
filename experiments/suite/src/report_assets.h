#pragma once
// The script and style of results/<suite>/index.html, embedded at build time from
// experiments/suite/web/ (report_assets.cc.in; the page is one file that works from disk).

namespace furrow::suite::detail {
extern const char* const kReportJs;
extern const char* const kReportCss;
}  // namespace furrow::suite::detail

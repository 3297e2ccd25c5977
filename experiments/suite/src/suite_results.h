#pragma once
// Internal to the suite runner (suite.cc): the results written from a whole journal
// (suite_results.cc: episodes.csv, summary.json) and what is drawn from them
// (suite_report.cc: report.md and plots/).

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "furrow/episode/episode_row.h"
#include "furrow/suite/suite.h"

namespace furrow::suite::detail {

/// A row of episodes.csv.
using Row = episode::EpisodeRow;

/// Its method's label: "conventional-db/9", "proposed-2+guard", an external method's name, ...
std::string label_of(const Row& r);

/// Every row of the suite from its whole journal (index -> row), with session 2's
/// conventional-db rows derived from session 1's at M_i; and summary.json's content.
struct Results {
  std::vector<Row> rows;
  nlohmann::json summary;
  std::vector<std::string> plots;  ///< the plots written (write_plots), relative to the results folder
};
Results summarize(const SuiteSpec& suite, const std::map<long, std::string>& journal);

/// Eq. 7 per hand-path move of each task's middle demonstration (first demonstrator seed): per
/// position DoF its displacement |g - y0|, its range a and a / |g - y0| (summary.json "eq7").
nlohmann::json amplification(const SuiteSpec& suite);

/// report.md: furrow's figures beside the paper's, with the plots it links (names in `plots`)
/// and the renders' index (a path relative to the report; "" if none).
std::string report_markdown(const SuiteSpec& suite, const nlohmann::json& summary,
                            const std::vector<std::string>& plots, const std::string& renders_index);

/// results/<suite>/index.html: report.md (`report_md`) as HTML and every row in a table that
/// filters, with the episodes rendered under `renders_dir` ("" for none) viewable. `out` is the
/// folder the page is written into; a render folder outside it is not linked.
std::string report_html(const SuiteSpec& suite, const std::vector<Row>& rows, const std::string& report_md,
                        const std::string& out, const std::string& renders_dir);

/// The paper's Figs. 8-11 for these results, drawn with gnuplot into out/plots/. Returns the
/// files written (relative to `out`). A plot gnuplot cannot draw is a warning, not an error.
std::vector<std::string> write_plots(const SuiteSpec& suite, const Results& results, const std::string& out);

}  // namespace furrow::suite::detail

#pragma once
// Internal to the suite runner (suite.cc): the results written from a whole journal
// (suite_results.cc: episodes.csv, summary.json) and what is drawn from them
// (suite_report.cc: report.md and plots/).

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "furrow/experiments/suite.h"

namespace furrow::suite::detail {

/// A parsed row of episodes.csv (the fields the summary and the plots need).
struct Row {
  std::string text;  ///< the row as written
  int session = 0, db_size = 0, target = 0;
  std::string task, method;
  bool guard = false, success = false, paper_success = false;
  std::uint64_t seed = 0;
  std::string reason;
  double npe = 0.0, hli = 0.0;
  double exec_key_position_error = 0.0, exec_key_orientation_error = 0.0;
  double max_joint_speed_ratio = 0.0;  ///< NaN when not executed
  std::string contact;                 ///< the first collision's pair, "" if none
  /// "conventional-db/9", "proposed-2+guard", ...
  std::string label() const;
};

/// A row of episodes.csv (csv_header()'s columns). \throws furrow::Error naming `source`.
Row parse_row(const std::string& text, const std::string& source);

/// Every row of the suite from its whole journal (index -> row), with session 2's
/// conventional-db rows derived from session 1's at M_i; and summary.json's content.
struct Results {
  std::vector<Row> rows;
  nlohmann::json summary;
};
Results summarize(const SuiteSpec& suite, const std::map<long, std::string>& journal);

/// Eq. 7 per hand-path move of each task's middle demonstration (first demonstrator seed): per
/// position DoF its displacement |g - y0|, its range a and a / |g - y0| (summary.json "eq7").
nlohmann::json amplification(const SuiteSpec& suite);

/// The method of a row, with the guard setting: the suite's entry it came from (an external
/// method's row names it by its name), or the built-in method and database size it gives.
episode::MethodSpec spec_of(const Row& r, const SuiteSpec& suite);

/// report.md: furrow's figures beside the paper's, with the plots it links (names in `plots`)
/// and the renders' index (a path relative to the report; "" if none).
std::string report_markdown(const SuiteSpec& suite, const nlohmann::json& summary,
                            const std::vector<std::string>& plots, const std::string& renders_index);

/// The paper's Figs. 8-11 for these results, drawn with gnuplot into out/plots/. Returns the
/// files written (relative to `out`). A plot gnuplot cannot draw is a warning, not an error.
std::vector<std::string> write_plots(const SuiteSpec& suite, const Results& results, const std::string& out);

}  // namespace furrow::suite::detail

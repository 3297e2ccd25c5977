// The episodes.csv schema (episode_row.h): the file's columns, a lossless round trip, and errors
// that name the column and the value.
#include "furrow/episode/episode_row.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "furrow/io/csv.h"
#include "furrow/planner/error.h"

namespace furrow::episode {
namespace {

/// A row whose every field differs from its default, with values that a short format would
/// round (1/3), a seed past 2^63, a negative number and NaN.
EpisodeRow unusual_row() {
  EpisodeRow r;
  r.session = 3;
  r.task = "harvesting";
  r.method = "my-method";
  r.db_size = 9;
  r.workspace_guard = true;
  r.demo_seed = (std::uint64_t{1} << 63) + 5;
  r.target_id = 24;
  r.target_x = 1.0 / 3.0;
  r.target_y = -0.42;
  r.target_z = 1e-300;
  r.success = true;
  r.paper_success = true;
  r.reason = "method-error";
  r.npe = 0.1 + 0.2;
  r.hli = 12345.678;
  r.key_position_error = 2.5e-7;
  r.key_orientation_error = std::nextafter(1.0, 2.0);
  r.exec_key_position_error = NAN;
  r.exec_key_orientation_error = 0.0;
  r.max_workspace_violation = 0.03;
  r.max_tracking_error = 0.02;
  r.n_collisions = 7;
  r.extrapolated = true;
  r.n_warnings = 2;
  r.max_joint_speed_ratio = 0.75;
  r.contact = "held:fruit_0/crate_wall";
  r.detail = csv_text("exited with status 1: ValueError: x, y\n");
  return r;
}

/// Equal field by field, NaN equal to NaN.
void expect_same(const EpisodeRow& a, const EpisodeRow& b) {
  const auto same = [](double x, double y) { return (std::isnan(x) && std::isnan(y)) || x == y; };
  EXPECT_EQ(a.session, b.session);
  EXPECT_EQ(a.task, b.task);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.db_size, b.db_size);
  EXPECT_EQ(a.workspace_guard, b.workspace_guard);
  EXPECT_EQ(a.demo_seed, b.demo_seed);
  EXPECT_EQ(a.target_id, b.target_id);
  for (auto m : {&EpisodeRow::target_x, &EpisodeRow::target_y, &EpisodeRow::target_z, &EpisodeRow::npe,
                 &EpisodeRow::hli, &EpisodeRow::key_position_error, &EpisodeRow::key_orientation_error,
                 &EpisodeRow::exec_key_position_error, &EpisodeRow::exec_key_orientation_error,
                 &EpisodeRow::max_workspace_violation, &EpisodeRow::max_tracking_error,
                 &EpisodeRow::max_joint_speed_ratio}) {
    EXPECT_TRUE(same(a.*m, b.*m)) << a.*m << " vs " << b.*m;
  }
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.paper_success, b.paper_success);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.n_collisions, b.n_collisions);
  EXPECT_EQ(a.extrapolated, b.extrapolated);
  EXPECT_EQ(a.n_warnings, b.n_warnings);
  EXPECT_EQ(a.contact, b.contact);
  EXPECT_EQ(a.detail, b.detail);
}

std::string error_of(const std::string& line) {
  try {
    parse_row(line, "episodes.csv:5");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(EpisodeRow, TheHeaderIsTheFileFormatOfDocsAndScripts) {
  // the published column order: scripts and spreadsheets read these names
  EXPECT_EQ(csv_header(),
            "session,task,method,db_size,workspace_guard,demo_seed,target_id,target_x,target_y,target_z,"
            "success,paper_success,reason,npe,hli,key_position_error,key_orientation_error,"
            "exec_key_position_error,exec_key_orientation_error,max_workspace_violation,max_tracking_error,"
            "n_collisions,extrapolated,n_warnings,max_joint_speed_ratio,contact,detail");
}

TEST(EpisodeRow, FormattingThenParsingGivesTheRowBackExactly) {
  const EpisodeRow row = unusual_row();
  const std::string line = format_row(row);
  EXPECT_EQ(io::split(line, ',').size(), io::split(csv_header(), ',').size());
  expect_same(parse_row(line, "x"), row);
  EXPECT_EQ(format_row(parse_row(line, "x")), line);
  // a row of a success (empty reason and contact: the line ends in a comma) too
  const EpisodeRow plain;
  expect_same(parse_row(format_row(plain), "x"), plain);
}

TEST(EpisodeRow, EachBadCellNamesItsColumnAndValue) {
  const std::vector<std::string> names = io::split(csv_header(), ',');
  const std::vector<std::string> good = io::split(format_row(unusual_row()), ',');
  int checked = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "task" || names[i] == "method" || names[i] == "reason" || names[i] == "contact" ||
        names[i] == "detail") {
      continue;  // text
    }
    std::vector<std::string> cells = good;
    cells[i] = "1x";
    const std::string e = error_of(io::join(cells, ","));
    EXPECT_NE(e.find("episodes.csv:5: column '" + names[i] + "': '1x' is not"), std::string::npos) << e;
    ++checked;
  }
  EXPECT_EQ(checked, 22);  // every column but the 5 text columns
}

/// unusual_row()'s line with the cell of column `name` replaced by `value`.
std::string with_cell(const std::string& name, const std::string& value) {
  const std::vector<std::string> names = io::split(csv_header(), ',');
  std::vector<std::string> cells = io::split(format_row(unusual_row()), ',');
  cells.at(std::size_t(std::find(names.begin(), names.end(), name) - names.begin())) = value;
  return io::join(cells, ",");
}

TEST(EpisodeRow, RefusesWhatItCouldNotHaveWritten) {
  const std::string line = format_row(unusual_row());
  EXPECT_NE(error_of(line + ",extra").find("expected 27 cells (the columns of episodes.csv), got 28"), std::string::npos);
  EXPECT_NE(error_of("2,seeding").find("got 2 in '2,seeding'"), std::string::npos);
  EXPECT_NE(error_of(with_cell("workspace_guard", "2")).find("column 'workspace_guard': '2' is not 0 or 1"), std::string::npos);
  EXPECT_NE(error_of(with_cell("demo_seed", "-1")).find("column 'demo_seed': '-1' is not a non-negative integer"),
            std::string::npos);
  EXPECT_NE(error_of(with_cell("db_size", "9.5")).find("column 'db_size': '9.5' is not an integer"), std::string::npos);
  EXPECT_NE(error_of(with_cell("npe", "")).find("column 'npe': '' is not a number"), std::string::npos);
  EXPECT_EQ(error_of(with_cell("npe", "nan")), "") << "NaN is how a row says 'not measured'";
  EXPECT_EQ(csv_text("a,b\r\n\xc3\xa9"), "a;b\\x0d\\x0a\\xc3\\xa9");
  EXPECT_EQ(csv_text("=HYPERLINK(1)"), "'=HYPERLINK(1)");
  EXPECT_EQ(csv_text("-0.5 m"), "'-0.5 m");
  EpisodeRow comma = unusual_row();
  comma.reason = "a,b";
  EXPECT_THROW(format_row(comma), Error);
}

}  // namespace
}  // namespace furrow::episode

#pragma once
/// \file episode_row.h
/// The schema of a row of episodes.csv (and of journal.csv): every column with its name, type
/// and format. This file alone writes, parses and names the columns; adding one is one line in
/// episode_row.cc's table, one member here, and its test.
///
/// Formats: integers in decimal, flags 0/1, numbers in their shortest exact form (NaN "nan": not
/// measured), text as is (it never holds a comma or a line break: names and reasons as they are,
/// the free text of `detail` through csv_text()).

#include <cmath>
#include <cstdint>
#include <string>

namespace furrow::episode {

struct EpisodeResult;
struct MethodSpec;

/// One episode as episodes.csv holds it.
struct EpisodeRow {
  int session = 0;
  std::string task;
  std::string method;  ///< MethodSpec::column(): the id, or an external method's name
  int db_size = 0;
  bool workspace_guard = false;
  std::uint64_t demo_seed = 0;
  int target_id = 0;
  double target_x = 0.0, target_y = 0.0, target_z = 0.0;  ///< [m]
  bool success = false;
  bool paper_success = false;
  std::string reason;  ///< "" on success
  double npe = 0.0, hli = 0.0;
  double key_position_error = 0.0, key_orientation_error = 0.0;
  double exec_key_position_error = NAN, exec_key_orientation_error = NAN;
  double max_workspace_violation = 0.0;
  double max_tracking_error = 0.0;
  int n_collisions = 0;
  bool extrapolated = false;
  int n_warnings = 0;
  double max_joint_speed_ratio = NAN;
  std::string contact;  ///< the first collision's pair, "" if none
  std::string detail;   ///< what the reason measured: EpisodeResult::detail as csv_text()
};

/// `text` as a cell of text: control and non-ASCII bytes as \xNN (io::printable), commas as
/// ';', and a leading = + - @ quoted with ' (so a spreadsheet never reads it as a formula).
std::string csv_text(const std::string& text);

/// The row of `r`, run as `spec` in `session` on the demonstrations of seed `demo_seed`.
EpisodeRow make_row(int session, const MethodSpec& spec, std::uint64_t demo_seed, const EpisodeResult& r);

/// The header line (the column names, comma-separated, no line break).
std::string csv_header();

/// `row` as one line of episodes.csv (no line break). Formatting then parsing it gives `row`
/// back exactly. \throws furrow::Error if a text cell holds a comma or a line break.
std::string format_row(const EpisodeRow& row);

/// Parses a line of episodes.csv. \throws furrow::Error naming `where`, the column and its value
/// for a wrong number of cells or a cell that is not of its column's type.
EpisodeRow parse_row(const std::string& line, const std::string& where);

}  // namespace furrow::episode

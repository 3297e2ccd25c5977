// The episodes.csv schema: one table of columns, and the writer and the parser it drives.
#include "furrow/episode/episode_row.h"

#include <algorithm>
#include <charconv>
#include <type_traits>
#include <variant>
#include <vector>

#include "furrow/io/csv.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/files.h"
#include "furrow/planner/error.h"

namespace furrow::episode {
namespace {

using Field = std::variant<int EpisodeRow::*, std::uint64_t EpisodeRow::*, bool EpisodeRow::*, double EpisodeRow::*,
                           std::string EpisodeRow::*>;

struct Column {
  const char* name;
  Field field;
};

/// The columns, in file order.
const Column kColumns[] = {
    {"session", &EpisodeRow::session},
    {"task", &EpisodeRow::task},
    {"method", &EpisodeRow::method},
    {"db_size", &EpisodeRow::db_size},
    {"workspace_guard", &EpisodeRow::workspace_guard},
    {"demo_seed", &EpisodeRow::demo_seed},
    {"target_id", &EpisodeRow::target_id},
    {"target_x", &EpisodeRow::target_x},
    {"target_y", &EpisodeRow::target_y},
    {"target_z", &EpisodeRow::target_z},
    {"success", &EpisodeRow::success},
    {"paper_success", &EpisodeRow::paper_success},
    {"reason", &EpisodeRow::reason},
    {"npe", &EpisodeRow::npe},
    {"hli", &EpisodeRow::hli},
    {"key_position_error", &EpisodeRow::key_position_error},
    {"key_orientation_error", &EpisodeRow::key_orientation_error},
    {"exec_key_position_error", &EpisodeRow::exec_key_position_error},
    {"exec_key_orientation_error", &EpisodeRow::exec_key_orientation_error},
    {"max_workspace_violation", &EpisodeRow::max_workspace_violation},
    {"max_tracking_error", &EpisodeRow::max_tracking_error},
    {"n_collisions", &EpisodeRow::n_collisions},
    {"extrapolated", &EpisodeRow::extrapolated},
    {"n_warnings", &EpisodeRow::n_warnings},
    {"max_joint_speed_ratio", &EpisodeRow::max_joint_speed_ratio},
    {"contact", &EpisodeRow::contact},
    {"detail", &EpisodeRow::detail},
};
constexpr std::size_t kNumColumns = std::size(kColumns);

template <typename T>
std::string format_cell(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "1" : "0";
  } else if constexpr (std::is_same_v<T, double>) {
    return io::format_double(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else {
    return std::to_string(v);
  }
}

/// Parses the whole of `cell` into `v`; false if it is not of T's format.
template <typename T>
bool parse_cell(const std::string& cell, T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    if (cell != "0" && cell != "1") return false;
    v = cell == "1";
    return true;
  } else if constexpr (std::is_same_v<T, std::string>) {
    v = cell;
    return cell.find_first_of("\r\n") == std::string::npos;
  } else {
    const char* end = cell.data() + cell.size();
    const auto [ptr, ec] = std::from_chars(cell.data(), end, v);
    return ec == std::errc() && ptr == end && !cell.empty();
  }
}

template <typename T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) return "0 or 1";
  if constexpr (std::is_same_v<T, double>) return "a number";
  if constexpr (std::is_same_v<T, std::uint64_t>) return "a non-negative integer";
  if constexpr (std::is_same_v<T, std::string>) return "text without a line break";
  return "an integer";
}

}  // namespace

EpisodeRow make_row(int session, const MethodSpec& spec, std::uint64_t demo_seed, const EpisodeResult& r) {
  EpisodeRow row;
  row.session = session;
  row.task = r.task;
  row.method = spec.column();
  row.db_size = spec.db_size;
  row.workspace_guard = spec.workspace_guard;
  row.demo_seed = demo_seed;
  row.target_id = r.target_id;
  row.target_x = r.target.x();
  row.target_y = r.target.y();
  row.target_z = r.target.z();
  row.success = r.success;
  row.paper_success = r.paper_success;
  row.reason = r.reason;
  row.npe = r.npe;
  row.hli = r.hli;
  row.key_position_error = r.key_position_error;
  row.key_orientation_error = r.key_orientation_error;
  row.exec_key_position_error = r.exec_key_position_error;
  row.exec_key_orientation_error = r.exec_key_orientation_error;
  row.max_workspace_violation = r.max_workspace_violation;
  row.max_tracking_error = r.max_tracking_error;
  row.n_collisions = r.n_collisions;
  row.extrapolated = r.extrapolated;
  row.n_warnings = r.n_warnings;
  row.max_joint_speed_ratio = r.max_joint_speed_ratio;
  row.contact = r.contact;
  row.detail = csv_text(r.detail);
  return row;
}

std::string csv_text(const std::string& text) {
  std::string out = io::printable(text);
  std::replace(out.begin(), out.end(), ',', ';');
  if (!out.empty() && std::string("=+-@").find(out.front()) != std::string::npos) out.insert(0, "'");
  return out;
}

std::string csv_header() {
  std::vector<std::string> names;
  for (const Column& c : kColumns) names.emplace_back(c.name);
  return io::join(names, ",");
}

std::string format_row(const EpisodeRow& row) {
  std::string out;
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    const std::string cell = std::visit([&](auto member) { return format_cell(row.*member); }, kColumns[i].field);
    if (cell.find_first_of(",\r\n") != std::string::npos) {
      throw Error(std::string("episodes.csv: column '") + kColumns[i].name + "': '" + io::printable(cell) +
                  "' holds a comma or a line break");
    }
    out += (i ? "," : "") + cell;
  }
  return out;
}

EpisodeRow parse_row(const std::string& line, const std::string& where) {
  const std::vector<std::string> cells = io::split(line, ',');
  if (cells.size() != kNumColumns) {
    const std::string shown = io::printable(line.substr(0, 60)) + (line.size() > 60 ? "..." : "");
    throw Error(where + ": expected " + std::to_string(kNumColumns) + " cells (the columns of episodes.csv), got " +
                std::to_string(cells.size()) + " in '" + shown + "'");
  }
  EpisodeRow row;
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    std::visit(
        [&](auto member) {
          using T = std::decay_t<decltype(row.*member)>;
          if (!parse_cell(cells[i], row.*member)) {
            throw Error(where + ": column '" + kColumns[i].name + "': '" + io::printable(cells[i]) + "' is not " +
                        type_name<T>());
          }
        },
        kColumns[i].field);
  }
  return row;
}

}  // namespace furrow::episode

#include "furrow/io/external_method.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <system_error>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/io/process.h"
#include "furrow/planner/error.h"
#include "furrow/sim/demonstrator.h"

namespace furrow::io {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kToolColumns = {"x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr const char* kPlanFile = "PLAN.csv";
constexpr size_t kMaxQuotedHeader = 200;

std::string_view trim_view(std::string_view s) {
  const char* ws = " \t\r\n";
  const size_t a = s.find_first_not_of(ws);
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(ws) - a + 1);
}

/// `value` for a one-line message, at most `max` characters of it.
std::string quoted(const std::string& value, size_t max) {
  const std::string p = printable(value);
  return p.size() <= max ? p : p.substr(0, max) + "...";
}

/// The columns `names` of `traj`, in that order. \throws furrow::Error naming a missing one.
Trajectory select_columns(const Trajectory& traj, const std::vector<std::string>& names,
                          const std::string& what) {
  Trajectory out;
  out.t = traj.t;
  out.names = names;
  out.values.resize(traj.n_samples(), static_cast<Eigen::Index>(names.size()));
  for (size_t j = 0; j < names.size(); ++j) {
    int found = -1;
    for (int c = 0; c < traj.n_columns(); ++c) {
      if (traj.names[static_cast<size_t>(c)] == names[j]) found = c;
    }
    if (found < 0) throw Error(what + ": has no column '" + printable(names[j]) + "'");
    out.values.col(static_cast<Eigen::Index>(j)) = traj.values.col(found);
  }
  return out;
}

nlohmann::ordered_json vec3(const Eigen::Vector3d& v) {
  return nlohmann::ordered_json::array({v.x(), v.y(), v.z()});
}

/// The last non-empty line of `text`, for a message ("" if none).
std::string last_line(const std::string& text) {
  std::string last;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!trim(line).empty()) last = trim(line);
  }
  return last.empty() ? "" : quoted(last, kMaxQuotedStderr);
}

/// `command` with the arguments that name an existing file or folder relative to furrow's
/// working directory made absolute (the program runs elsewhere). A bare command[0] is a PATH
/// lookup and stays as it is.
std::vector<std::string> resolve_paths(const std::vector<std::string>& command) {
  std::vector<std::string> out = command;
  for (size_t i = 0; i < out.size(); ++i) {
    const std::string& a = out[i];
    if (a.empty() || a[0] == '/' || a[0] == '-' || (i == 0 && a.find('/') == std::string::npos))
      continue;
    if (!path_exists(a)) continue;
    std::error_code ec;
    const fs::path abs = fs::absolute(a, ec);
    if (!ec) out[i] = abs.string();
  }
  return out;
}

/// Reads and checks `path` (the program's PLAN.csv, called `file` in messages) into `plan`;
/// returns "" or the error.
std::string read_plan(const std::string& path, const std::string& file, const ExternalRequest& request, ExternalPlan& plan) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT && file == kPlanFile) return "the program exited with status 0 but wrote no " + file;
    if (errno == ENOENT) return file + ": no such file";
    return file + ": cannot be read (" + std::strerror(errno) + ")";
  }
  if (!S_ISREG(st.st_mode)) return file + ": is not a regular file";
  if (static_cast<unsigned long long>(st.st_size) > kMaxPlanBytes) {
    return file + ": " + std::to_string(st.st_size) + " bytes, more than the " +
           std::to_string(kMaxPlanBytes >> 20) + " MiB furrow reads";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return file + ": cannot be read (" + std::strerror(errno) + ")";
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) return file + ": cannot be read (" + std::strerror(errno) + ")";
  const auto at = [&](int line, const std::string& what) {
    return file + ": line " + std::to_string(line) + ": " + what;
  };

  std::vector<std::string> cartesian = {"t"}, joint = {"t"};
  cartesian.insert(cartesian.end(), kToolColumns.begin(), kToolColumns.end());
  joint.insert(joint.end(), request.joint_names.begin(), request.joint_names.end());
  cartesian.emplace_back("segment");
  joint.emplace_back("segment");
  const std::string expected =
      "expected the header '" + join(cartesian, ",") + "' or '" + join(joint, ",") + "'";

  // the lines, trimmed, without copies: the file may hold thousands of samples
  size_t pos = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;  // a UTF-8 byte order mark
  int line_no = 0;
  std::string_view line;
  const auto next_line = [&] {  // the next non-blank line, false at the end
    while (pos < text.size()) {
      size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      line = trim_view(std::string_view(text).substr(pos, end - pos));
      pos = end + 1;
      ++line_no;
      if (!line.empty()) return true;
    }
    return false;
  };

  // header
  if (!next_line()) return file + ": empty file, " + expected;
  std::vector<std::string> header = split(std::string(line), ',');
  for (std::string& h : header) h = trim(h);
  if (header != cartesian && header != joint) {
    return at(line_no, expected + ", got '" + quoted(std::string(line), kMaxQuotedHeader) + "'");
  }
  plan.joint_space = header == joint;
  const size_t n_cols = header.size();

  // rows: numbers
  std::vector<double> data;
  std::vector<int> row_lines;
  std::vector<std::string_view> segment_cells;
  while (next_line()) {
    const size_t cells = static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (cells != n_cols) {
      return at(line_no, "expected " + std::to_string(n_cols) + " cells, got " +
                             std::to_string(cells) + " (ragged row)");
    }
    size_t from = 0;
    for (size_t c = 0; c < n_cols; ++c) {
      const size_t comma = std::min(line.find(',', from), line.size());
      const std::string_view cell = trim_view(line.substr(from, comma - from));
      from = comma + 1;
      double v = 0.0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      const bool whole = !cell.empty() && r.ptr == cell.data() + cell.size();
      if (!whole || r.ec != std::errc() || !std::isfinite(v)) {
        const std::string column = "column '" + printable(header[c]) + "': ", value(cell);
        if (whole && r.ec == std::errc::result_out_of_range) {
          return at(line_no,
                    column + "value " + quoted(value, 40) + " is out of the range of a double");
        }
        if (!whole || r.ec != std::errc())
          return at(line_no, column + "expected a number, got '" + quoted(value, 40) + "'");
        return at(line_no, column + "value is " + quoted(value, 40) + ", expected a finite number");
      }
      data.push_back(v);
      if (c + 1 == n_cols) segment_cells.push_back(cell);
    }
    row_lines.push_back(line_no);
  }
  const int n = static_cast<int>(row_lines.size());
  if (n < kMinPlanSamples) {
    return file + ": expected at least " + std::to_string(kMinPlanSamples) + " samples, got " +
           std::to_string(n);
  }
  const auto cell = [&](int k, size_t c) { return data[static_cast<size_t>(k) * n_cols + c]; };

  // time: the request's step
  for (int k = 1; k < n; ++k) {
    const double step = cell(k, 0) - cell(k - 1, 0);
    if (!(std::abs(step - request.dt) <= kPlanStepRelTol * request.dt)) {
      return at(row_lines[static_cast<size_t>(k)],
                "column 't': step " + format_double(step) + " s (from " +
                    format_double(cell(k - 1, 0)) + " to " + format_double(cell(k, 0)) +
                    ") differs from the request's dt " + format_double(request.dt) + " s");
    }
  }

  // segments: 0 .. n_segments - 1, in order, none skipped
  const int n_seg = static_cast<int>(request.segments.size());
  const auto seg_name = [&](int s) {
    return "segment " + std::to_string(s) + " ('" +
           printable(request.segments[static_cast<size_t>(s)].name) + "')";
  };
  plan.segment_end.assign(static_cast<size_t>(n_seg), -1);
  int previous = -1;
  for (int k = 0; k < n; ++k) {
    const double v = cell(k, n_cols - 1);
    const int line_k = row_lines[static_cast<size_t>(k)];
    if (v != std::floor(v) || v < 0 || v > n_seg - 1) {
      return at(line_k, "column 'segment': expected a segment index 0.." +
                            std::to_string(n_seg - 1) + ", got '" +
                            quoted(std::string(segment_cells[static_cast<size_t>(k)]), 40) + "'");
    }
    const int s = static_cast<int>(v);
    if (s < previous) {
      return at(line_k, "column 'segment': " + std::to_string(s) + " after " +
                            std::to_string(previous) + " (segments must not decrease)");
    }
    if (s > previous + 1) {
      return at(line_k,
                "column 'segment': " + std::to_string(s) +
                    (k == 0 ? " in the first sample" : " after " + std::to_string(previous)) +
                    ", so " + seg_name(previous + 1) + " has no sample");
    }
    plan.segment_end[static_cast<size_t>(s)] = k;
    previous = s;
  }
  if (previous < n_seg - 1) {
    return file + ": the last sample is in segment " + std::to_string(previous) + ", so " +
           seg_name(previous + 1) + " has no sample";
  }

  plan.plan.names.assign(header.begin() + 1, header.end() - 1);
  plan.plan.t.resize(n);
  plan.plan.values.resize(n, static_cast<Eigen::Index>(n_cols - 2));
  for (int k = 0; k < n; ++k) {
    plan.plan.t(k) = cell(k, 0);
    for (size_t c = 1; c + 1 < n_cols; ++c)
      plan.plan.values(k, static_cast<Eigen::Index>(c - 1)) = cell(k, c);
  }
  return "";
}

}  // namespace

std::vector<ExternalDemo> write_demo_files(const std::string& dir,
                                           const std::vector<const sim::Demonstration*>& demos,
                                           const std::vector<std::string>& joint_names) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder (" + ec.message() + ")");
  const fs::path root = fs::absolute(dir, ec);
  if (ec) throw Error(dir + ": cannot resolve the folder (" + ec.message() + ")");
  std::vector<ExternalDemo> out;
  for (size_t i = 0; i < demos.size(); ++i) {
    const sim::Demonstration& d = *demos[i];
    const std::string what = "demonstration " + std::to_string(i) + " (" + d.task + ", target " +
                             std::to_string(d.target_id) + ")";
    ExternalDemo e;
    e.target_id = d.target_id;
    e.target = d.target;
    e.segment_end = d.segment_end;
    e.tool_csv = (root / ("demo-" + std::to_string(i) + "-tool.csv")).string();
    e.joints_csv = (root / ("demo-" + std::to_string(i) + "-joints.csv")).string();
    write_trajectory_csv(e.tool_csv, select_columns(d.tool, kToolColumns, what + " tool"), false);
    write_trajectory_csv(e.joints_csv, select_columns(d.joints, joint_names, what + " joints"),
                         false);
    out.push_back(std::move(e));
  }
  return out;
}

std::string request_json(const ExternalRequest& request) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["protocol"] = "furrow-method/1";
  j["task"] = request.task;
  j["target"] = vec3(request.target);
  j["segments"] = ordered_json::array();
  for (const ExternalSegment& s : request.segments) {
    j["segments"].push_back({{"name", s.name}, {"depends_on_target", s.depends_on_target}});
  }
  j["demos"] = ordered_json::array();
  for (const ExternalDemo& d : request.demos) {
    j["demos"].push_back({{"target_id", d.target_id},
                          {"target", vec3(d.target)},
                          {"tool_csv", d.tool_csv},
                          {"joints_csv", d.joints_csv},
                          {"segment_end", d.segment_end}});
  }
  j["dt"] = request.dt;
  j["joint_names"] = request.joint_names;
  std::vector<std::string> cartesian = {"t"}, joint = {"t"};
  cartesian.insert(cartesian.end(), kToolColumns.begin(), kToolColumns.end());
  joint.insert(joint.end(), request.joint_names.begin(), request.joint_names.end());
  cartesian.emplace_back("segment");
  joint.emplace_back("segment");
  j["plan_columns"] = {{"cartesian", cartesian}, {"joint", joint}};
  return j.dump(2) + "\n";
}

ExternalPlan run_external_method(const std::vector<std::string>& command, double timeout_s,
                                 const ExternalRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(timeout_s > 0.0) || !std::isfinite(timeout_s)) {
    throw Error("external method: timeout_s must be a positive number of seconds, got " +
                format_double(timeout_s));
  }
  if (!(request.dt > 0.0) || !std::isfinite(request.dt)) {
    throw Error("external method: the request's dt must be positive, got " +
                format_double(request.dt));
  }
  if (request.segments.empty()) throw Error("external method: the request has no segments");
  if (request.joint_names.empty()) throw Error("external method: the request has no joint names");
  if (command.empty() || command[0].empty()) throw Error("external method: the command is empty");

  const PrivateTempFolder folder("furrow-method");  // removed at the return, whatever happened
  const std::string request_path = folder.path() + "/REQUEST.json";
  const std::string plan_path = folder.path() + "/" + kPlanFile;
  write_file_atomically(request_path, request_json(request), false);
  std::vector<std::string> argv = resolve_paths(command);
  argv.push_back(request_path);
  argv.push_back(plan_path);
  ProcessOptions options;
  options.cwd = folder.path();
  options.timeout_s = timeout_s;
  const ProcessResult r = run_process(argv, "", options);

  ExternalPlan result;
  const std::string program = "'" + quoted(command[0], 100) + "'";
  std::string error;
  if (!r.started) {
    error = "could not start " + program + " (" + std::strerror(r.spawn_error) + ")";
  } else if (r.timed_out) {
    error = program + " ran past its timeout of " + format_double(timeout_s) + " s and was killed";
  } else if (r.signal != 0) {
    const char* name = ::sigabbrev_np(r.signal);
    error = program + " was killed by signal " + std::to_string(r.signal) +
            (name ? std::string(" (SIG") + name + ")" : "");
  } else if (r.exit_code != 0) {
    error = program + " exited with status " + std::to_string(r.exit_code);
  } else {
    error = read_plan(plan_path, kPlanFile, request, result);
  }
  if (!error.empty()) {
    result = ExternalPlan{};
    const std::string err_line = last_line(r.err);
    result.error = err_line.empty() ? error : error + " (stderr: " + err_line + ")";
  } else {
    result.ok = true;
  }
  result.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

ExternalPlan read_plan_csv(const std::string& path, const ExternalRequest& request) {
  ExternalPlan plan;
  const std::string error = read_plan(path, path, request, plan);
  if (!error.empty()) throw Error(error);
  plan.ok = true;
  return plan;
}

void check_external_command(const std::vector<std::string>& command) {
  if (command.empty())
    throw Error("command: expected a program and its arguments, got an empty list");
  const std::string& program = command[0];
  if (program.empty()) throw Error("command: the program's name is empty");
  const std::string p = "'" + printable(program) + "'";
  if (program.find('/') == std::string::npos) {
    if (!program_installed(program)) throw Error("command: " + p + " not found in PATH");
    return;
  }
  struct stat st {};
  if (::stat(program.c_str(), &st) != 0)
    throw Error("command: " + p + " not found (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw Error("command: " + p + " is not a regular file");
  if (::access(program.c_str(), X_OK) != 0) {
    throw Error("command: " + p +
                " is not executable (make it so, or name its interpreter first: [python3, " +
                printable(program) + ", ...])");
  }
}

}  // namespace furrow::io

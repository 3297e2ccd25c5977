#include "furrow/io/csv.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "furrow/io/files.h"
#include "furrow/planner/error.h"

namespace furrow::io {
std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const size_t a = s.find_first_not_of(ws);
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(ws) - a + 1);
}

namespace {

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();  // a last field left empty
  return out;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string format_double(double value) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, result.ptr);
}

Trajectory read_trajectory_csv(const std::string& path) {
  std::ifstream in = open_for_reading(path);
  const auto fail = [&](int line, const std::string& what) {
    throw Error(path + ": line " + std::to_string(line) + ": " + what);
  };

  // header
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte order mark
    if (!trim(line).empty()) break;
  }
  if (trim(line).empty()) throw Error(path + ": empty file, expected a header 't,<dof names>'");
  const std::vector<std::string> header = csv_cells(trim(line));
  if (header.front() != "t") {
    fail(line_no, "column 1: expected the header 't', got '" + printable(header.front()) + "'");
  }
  if (header.size() < 2) fail(line_no, "expected at least one DoF column after 't'");
  std::set<std::string> seen;
  for (size_t c = 0; c < header.size(); ++c) {
    if (header[c].empty()) fail(line_no, "column " + std::to_string(c + 1) + " has no name");
    if (!seen.insert(header[c]).second) fail(line_no, "duplicate column '" + printable(header[c]) + "'");
  }

  // rows
  const size_t n_cols = header.size();
  std::vector<double> data;
  std::vector<int> row_lines;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = csv_cells(trim(line));
    if (cells.size() != n_cols) {
      fail(line_no, "expected " + std::to_string(n_cols) + " cells, got " +
                        std::to_string(cells.size()) + " (ragged row)");
    }
    for (size_t c = 0; c < n_cols; ++c) {
      const std::string& cell = cells[c];
      double v = 0.0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      const bool numeric = !cell.empty() && r.ec == std::errc() && r.ptr == cell.data() + cell.size();
      if (!cell.empty() && r.ec == std::errc::result_out_of_range && r.ptr == cell.data() + cell.size()) {
        fail(line_no, "column '" + header[c] + "': value " + cell + " is out of the range of a double");
      }
      if (!numeric) {
        fail(line_no, "column '" + printable(header[c]) + "': expected a number, got '" + printable(cell) + "'");
      }
      if (!std::isfinite(v)) {
        fail(line_no, "column '" + header[c] + "': value is " + cell + ", expected a finite number");
      }
      data.push_back(v);
    }
    row_lines.push_back(line_no);
  }

  const int n = static_cast<int>(row_lines.size());
  if (n < kMinCsvSamples) {
    throw Error(path + ": expected at least " + std::to_string(kMinCsvSamples) +
                " samples, got " + std::to_string(n));
  }
  Trajectory traj;
  traj.names.assign(header.begin() + 1, header.end());
  traj.t.resize(n);
  traj.values.resize(n, static_cast<Eigen::Index>(n_cols - 1));
  for (int k = 0; k < n; ++k) {
    traj.t(k) = data[k * n_cols];
    for (size_t c = 1; c < n_cols; ++c) traj.values(k, static_cast<Eigen::Index>(c - 1)) = data[k * n_cols + c];
  }

  // time: strictly increasing and uniform
  const double step0 = traj.t(1) - traj.t(0);
  for (int k = 1; k < n; ++k) {
    const double step = traj.t(k) - traj.t(k - 1);
    if (!(step > 0.0)) {
      fail(row_lines[k], "column 't': time " + format_double(traj.t(k)) +
                             " is not greater than the previous " + format_double(traj.t(k - 1)));
    }
    if (std::abs(step - step0) > kUniformStepRelTol * step0) {
      fail(row_lines[k], "column 't': step " + format_double(step) + " s differs from the first " +
                             format_double(step0) + " s (samples must be uniformly spaced)");
    }
  }
  return traj;
}

bool path_exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

void write_file_atomically(const std::string& path, const std::string& text, bool sync) {
  refuse_symlink(path);
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  // a new file (O_EXCL), never through a symbolic link: nothing already there is written into
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot write (" + std::strerror(errno) + ")");
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += size_t(n);
  }
  const int error = done < text.size() ? (errno ? errno : ENOSPC) : sync && ::fsync(fd) != 0 ? errno : 0;
  ::close(fd);
  if (error != 0) {
    std::remove(tmp.c_str());
    throw Error(path + ": write failed (" + std::strerror(error) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename the temporary file into place (" + why + ")");
  }
  if (sync) sync_folder(std::filesystem::path(path).parent_path().string());
}

void write_trajectory_csv(const std::string& path, const Trajectory& trajectory, bool sync) {
  std::string text = "t";
  for (const std::string& name : trajectory.names) text += "," + name;
  text += "\n";
  for (int k = 0; k < trajectory.n_samples(); ++k) {
    text += format_double(trajectory.t(k));
    for (int c = 0; c < trajectory.n_columns(); ++c) {
      text += ",";
      text += format_double(trajectory.values(k, c));
    }
    text += "\n";
  }
  write_file_atomically(path, text, sync);
}

}  // namespace furrow::io

#include "furrow/io/demos.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/planner/error.h"

namespace furrow::io {
namespace {

std::string file_stem(const sim::TaskSpec& task, int id) {
  if (!is_valid_name(task.name)) throw Error(task.source + ": task " + name_problem(task.name));
  return task.name + "_" + std::to_string(id);
}

std::vector<sim::Demonstration> record_all(sim::Demonstrator& demonstrator, const sim::TaskSpec& task,
                                           std::uint64_t seed, const std::set<int>& checked,
                                           const std::function<void()>& recorded) {
  std::vector<sim::Demonstration> demos;
  for (int id = 0; id < task.n_targets(); ++id) {
    demos.push_back(demonstrator.record(id, seed, checked.count(id) > 0));
    if (recorded) recorded();
  }
  return demos;
}

}  // namespace

kinematics::Chain load_tiago_chain() {
  return kinematics::Chain::from_urdf_file(std::string(FURROW_MODEL_DIR) + "/tiago/tiago.urdf",
                                           "base_footprint", "gripper_grasping_frame");
}

std::vector<sim::Demonstration> record_task_demos(const sim::TaskSpec& task, const kinematics::Chain& chain,
                                                  std::uint64_t seed, const std::function<void()>& recorded) {
  sim::Demonstrator demonstrator(task, chain);
  return record_all(demonstrator, task, seed, {}, recorded);
}

std::vector<sim::Demonstration> record_task_demos(const sim::TaskSpec& task, const kinematics::Chain& chain,
                                                  std::uint64_t seed, const sim::ModelPtr& scene,
                                                  const std::set<int>& checked,
                                                  const std::function<void()>& recorded) {
  sim::Demonstrator demonstrator(task, chain, scene);
  return record_all(demonstrator, task, seed, checked, recorded);
}

void write_demos(const std::string& dir, const sim::TaskSpec& task,
                 const std::vector<sim::Demonstration>& demos) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder (" + ec.message() + ")");
  std::string index =
      "target_id,target_x,target_y,target_z,joints_file,tool_file,duration_s,segment_ends,"
      "segment_names,events,key_sample,moves\n";
  for (const sim::Demonstration& d : demos) {
    const std::string stem = file_stem(task, d.target_id);
    write_trajectory_csv(path_under(dir, stem + "_joints.csv"), d.joints, false);
    write_trajectory_csv(path_under(dir, stem + "_tool.csv"), d.tool, false);
    std::vector<std::string> ends, events;
    for (int e : d.segment_end) ends.push_back(std::to_string(e));
    for (const sim::DemoEvent& e : d.events) events.push_back(e.name + "@" + std::to_string(e.sample));
    std::vector<std::string> moves;  // kind@last@knot: a hand path (c) or a joint-space move (j)
    for (const sim::DemoMove& m : d.moves) {
      moves.push_back(std::string(m.joint_space ? "j" : "c") + "@" + std::to_string(m.last) + "@" + std::to_string(m.knot));
    }
    index += std::to_string(d.target_id) + "," + format_double(d.target.x()) + "," +
             format_double(d.target.y()) + "," + format_double(d.target.z()) + "," + stem +
             "_joints.csv," + stem + "_tool.csv," + format_double(d.duration()) + "," + join(ends, ";") +
             "," + join(d.segment_names, ";") + "," + join(events, ";") + "," + std::to_string(d.key_sample) + "," + join(moves, ";") +
             "\n";
  }
  sync_file_system(dir);  // the recordings on disk (one sync, not one per file), then their index
  write_file_atomically(path_under(dir, "index.csv"), index);
}

std::vector<sim::Demonstration> read_demos(const std::string& dir, const sim::TaskSpec& task) {
  const std::string path = dir + "/index.csv";
  std::ifstream in = open_for_reading(path);
  const std::vector<std::string> columns = {"target_id", "target_x", "target_y", "target_z",
                                            "joints_file", "tool_file", "duration_s", "segment_ends",
                                            "segment_names", "events", "key_sample", "moves"};
  const std::vector<std::string> tool_columns = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  std::vector<std::string> expected_segments;
  for (const sim::SegmentSpec& seg : task.segments) expected_segments.push_back(seg.name);
  std::string line;
  std::getline(in, line);
  std::vector<sim::Demonstration> demos;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto fail = [&](const std::string& what) {
      throw Error(path + ": line " + std::to_string(line_no) + ": " + what);
    };
    const std::vector<std::string> cells = split(line, ',');
    // files written before events, key_sample and moves existed have 9 cells
    if (cells.size() < 9 || cells.size() > columns.size()) {
      fail("expected 9 to " + std::to_string(columns.size()) + " cells, got " + std::to_string(cells.size()));
    }
    const auto integer = [&](const std::string& cell, const std::string& column) {
      int v = 0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size()) {
        fail("column '" + column + "': expected an integer, got '" + cell + "'");
      }
      return v;
    };
    const auto number = [&](size_t c) {
      const std::string& cell = cells[c];
      double v = 0.0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(v)) {
        fail("column '" + columns[c] + "': expected a finite number, got '" + cell + "'");
      }
      return v;
    };
    sim::Demonstration d;
    d.task = task.name;
    d.target_id = integer(cells[0], columns[0]);
    d.target = Eigen::Vector3d(number(1), number(2), number(3));
    for (const std::string& e : split(cells[7], ';')) d.segment_end.push_back(integer(e, columns[7]));
    d.segment_names = split(cells[8], ';');
    if (d.segment_names != expected_segments) {
      fail("column 'segment_names': segments '" + cells[8] + "' are not those of task '" + task.name + "' (" +
           task.source + ")");
    }
    if (d.segment_end.size() != d.segment_names.size()) {
      fail("column 'segment_ends': expected " + std::to_string(d.segment_names.size()) + " sample indices, got '" +
           cells[7] + "'");
    }
    if (cells.size() > 10) d.key_sample = integer(cells[10], columns[10]);
    if (cells.size() > 11) {
      for (const std::string& m : split(cells[11], ';')) {
        const std::vector<std::string> parts = split(m, '@');
        if (parts.size() != 3 || (parts[0] != "c" && parts[0] != "j")) {
          fail("column 'moves': expected c@LAST@KNOT or j@LAST@KNOT, got '" + m + "'");
        }
        d.moves.push_back({integer(parts[1], "moves"), parts[0] == "j", integer(parts[2], "moves")});
      }
    }
    if (cells.size() > 9) {
      for (const std::string& e : split(cells[9], ';')) {
        const size_t at = e.find('@');
        if (at == std::string::npos || at == 0) fail("column 'events': expected NAME@SAMPLE, got '" + e + "'");
        d.events.push_back({integer(e.substr(at + 1), "events"), 0, e.substr(0, at)});
      }
    }
    for (const size_t c : {size_t{4}, size_t{5}}) {  // files of this folder, never elsewhere
      if (!is_valid_name(cells[c])) fail("column '" + columns[c] + "': " + name_problem(cells[c]));
    }
    d.joints = read_trajectory_csv(dir + "/" + cells[4]);
    d.tool = read_trajectory_csv(dir + "/" + cells[5]);
    const int n = d.tool.n_samples();
    if (d.tool.names != tool_columns) {
      fail(cells[5] + ": expected the columns t,x,y,z,qw,qx,qy,qz of the tool frame");
    }
    if (d.joints.n_columns() != sim::chain_home().size()) {
      fail(cells[4] + ": expected " + std::to_string(sim::chain_home().size()) + " joint columns, got " +
           std::to_string(d.joints.n_columns()));
    }
    if (d.joints.n_samples() != n) {
      fail(cells[4] + " has " + std::to_string(d.joints.n_samples()) + " samples, " + cells[5] + " " +
           std::to_string(n) + ": they must be the same recording");
    }
    // segment ends: increasing, each segment at least one step long, the last at the last sample
    for (size_t s = 0; s < d.segment_end.size(); ++s) {
      const int previous = s == 0 ? 0 : d.segment_end[s - 1];
      if (d.segment_end[s] <= previous) {
        fail("column 'segment_ends': segment " + std::to_string(s) + " ends at sample " +
             std::to_string(d.segment_end[s]) + ", not after " + std::to_string(previous));
      }
    }
    if (d.segment_end.back() != n - 1) {
      fail("column 'segment_ends': the last segment must end at the last sample (" + std::to_string(n - 1) +
           "), got " + std::to_string(d.segment_end.back()));
    }
    for (const sim::DemoEvent& e : d.events) {
      if (e.sample < 0 || e.sample >= n) {
        fail("column 'events': " + e.name + "@" + std::to_string(e.sample) + " is outside samples 0.." +
             std::to_string(n - 1));
      }
    }
    if (d.key_sample < 0 || d.key_sample >= n) {
      fail("column 'key_sample': " + std::to_string(d.key_sample) + " is outside samples 0.." + std::to_string(n - 1));
    }
    // moves: increasing, the last at the last sample, each ending at a pose of its segment
    for (size_t m = 0; m < d.moves.size(); ++m) {
      const sim::DemoMove& move = d.moves[m];
      if (move.last <= (m == 0 ? 0 : d.moves[m - 1].last) || move.last >= n) {
        fail("column 'moves': move " + std::to_string(m) + " ends at sample " + std::to_string(move.last) +
             ", not after the previous move and within 0.." + std::to_string(n - 1));
      }
      size_t s = 0;
      while (s + 1 < d.segment_end.size() && move.last > d.segment_end[s]) ++s;
      const sim::SegmentSpec& seg = task.segments[s];
      const int poses = static_cast<int>(seg.via.size()) + (seg.end.frame == sim::PoseSpec::Frame::kHome ? 0 : 1);
      if (move.knot < -1 || move.knot >= poses) {
        fail("column 'moves': move " + std::to_string(m) + " ends at pose " + std::to_string(move.knot) + " of segment '" +
             seg.name + "', which has " + std::to_string(poses));
      }
    }
    if (!d.moves.empty() && d.moves.back().last != n - 1) {
      fail("column 'moves': the last move must end at the last sample (" + std::to_string(n - 1) + ")");
    }
    demos.push_back(std::move(d));
  }
  return demos;
}

}  // namespace furrow::io

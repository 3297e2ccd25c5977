#include "furrow/experiments/demos.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "furrow/experiments/csv.h"
#include "furrow/planner/error.h"

namespace furrow::io {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ";") + i;
  return s;
}

std::string file_stem(const sim::TaskSpec& task, int id) {
  return task.name + "_" + std::to_string(id);
}

}  // namespace

kinematics::Chain load_tiago_chain() {
  return kinematics::Chain::from_urdf_file(std::string(FURROW_MODEL_DIR) + "/tiago/tiago.urdf",
                                           "base_footprint", "gripper_grasping_frame");
}

std::vector<sim::Demonstration> record_task_demos(const sim::TaskSpec& task,
                                                  const kinematics::Chain& chain,
                                                  std::uint64_t seed) {
  sim::Demonstrator demonstrator(task, chain);
  std::vector<sim::Demonstration> demos;
  for (int id = 0; id < task.n_targets(); ++id) demos.push_back(demonstrator.record(id, seed));
  return demos;
}

void write_demos(const std::string& dir, const sim::TaskSpec& task,
                 const std::vector<sim::Demonstration>& demos) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder (" + ec.message() + ")");
  std::string index =
      "target_id,target_x,target_y,target_z,joints_file,tool_file,duration_s,segment_ends,"
      "segment_names,events,key_sample\n";
  for (const sim::Demonstration& d : demos) {
    const std::string stem = file_stem(task, d.target_id);
    write_trajectory_csv(dir + "/" + stem + "_joints.csv", d.joints);
    write_trajectory_csv(dir + "/" + stem + "_tool.csv", d.tool);
    std::vector<std::string> ends, events;
    for (int e : d.segment_end) ends.push_back(std::to_string(e));
    for (const sim::DemoEvent& e : d.events) events.push_back(e.name + "@" + std::to_string(e.sample));
    index += std::to_string(d.target_id) + "," + format_double(d.target.x()) + "," +
             format_double(d.target.y()) + "," + format_double(d.target.z()) + "," + stem +
             "_joints.csv," + stem + "_tool.csv," + format_double(d.duration()) + "," + join(ends) +
             "," + join(d.segment_names) + "," + join(events) + "," + std::to_string(d.key_sample) + "\n";
  }
  write_file_atomically(dir + "/index.csv", index);
}

std::vector<sim::Demonstration> read_demos(const std::string& dir, const sim::TaskSpec& task) {
  const std::string path = dir + "/index.csv";
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::string line;
  std::getline(in, line);
  std::vector<sim::Demonstration> demos;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    if (cells.size() < 9) {
      throw Error(path + ": line " + std::to_string(line_no) + ": expected 10 cells, got " +
                  std::to_string(cells.size()));
    }
    sim::Demonstration d;
    d.task = task.name;
    try {
      d.target_id = std::stoi(cells[0]);
      d.target = Eigen::Vector3d(std::stod(cells[1]), std::stod(cells[2]), std::stod(cells[3]));
      for (const std::string& e : split(cells[7], ';')) d.segment_end.push_back(std::stoi(e));
    } catch (const std::exception&) {
      throw Error(path + ": line " + std::to_string(line_no) + ": expected numbers in '" + line + "'");
    }
    d.segment_names = split(cells[8], ';');
    std::vector<std::string> expected;
    for (const sim::SegmentSpec& seg : task.segments) expected.push_back(seg.name);
    if (d.segment_names != expected) {
      throw Error(path + ": line " + std::to_string(line_no) + ": segments '" + cells[8] +
                  "' are not those of task '" + task.name + "' (" + task.source + ")");
    }
    if (cells.size() > 10) d.key_sample = std::atoi(cells[10].c_str());
    if (cells.size() > 9) {
      for (const std::string& e : split(cells[9], ';')) {
        const size_t at = e.find('@');
        if (at == std::string::npos) continue;
        d.events.push_back({std::stoi(e.substr(at + 1)), 0, e.substr(0, at)});
      }
    }
    d.joints = read_trajectory_csv(dir + "/" + cells[4]);
    d.tool = read_trajectory_csv(dir + "/" + cells[5]);
    if (d.segment_end.empty() || d.segment_end.back() != d.tool.n_samples() - 1) {
      throw Error(path + ": line " + std::to_string(line_no) + ": segment_ends must end at the last sample (" +
                  std::to_string(d.tool.n_samples() - 1) + ")");
    }
    demos.push_back(std::move(d));
  }
  return demos;
}

}  // namespace furrow::io

#include "furrow/io/task_yaml.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/io/yaml_reader.h"
#include "furrow/planner/error.h"
#include "furrow/sim/goal_types.h"

namespace furrow::io {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxGridSide = 101;  // rows and columns of a target grid (a suite's grid: the same)

sim::Approach parse_approach(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  const std::string a = r.string(n, key);
  if (a == "down") return sim::Approach::kDown;
  if (a == "forward") return sim::Approach::kForward;
  r.fail(n, key, "expected down or forward, got '" + a + "'");
}

sim::PoseSpec read_pose(const YamlReader& r, const YAML::Node& n, const std::string& key,
                        const sim::TaskSpec& task) {
  r.check_keys(n, key, {"home", "pose", "target", "tilt", "event", "approach", "joint_space", "stop", "key", "tool_point"});
  sim::PoseSpec p;
  const int kinds = (n["home"] ? 1 : 0) + (n["pose"] ? 1 : 0) + (n["target"] ? 1 : 0);
  if (kinds != 1) r.fail(n, key, "expected exactly one of 'home: true', 'pose: NAME', 'target: [dx, dy, dz]'");
  if (n["home"]) {
    if (!r.boolean(n["home"], key + ".home")) r.fail(n["home"], key + ".home", "expected true");
    p.frame = sim::PoseSpec::Frame::kHome;
  } else if (n["pose"]) {
    p.frame = sim::PoseSpec::Frame::kFixed;
    p.name = r.string(n["pose"], key + ".pose");
    const auto it = task.poses.find(p.name);
    if (it == task.poses.end()) r.fail(n["pose"], key + ".pose", "no pose named '" + p.name + "' under 'poses'");
    p.position = it->second;
  } else {
    p.frame = sim::PoseSpec::Frame::kTarget;
    p.position = r.vec3(n["target"], key + ".target");
  }
  if (n["tilt"]) p.tilt = r.number(n["tilt"], key + ".tilt");
  if (n["joint_space"]) p.joint_space = r.boolean(n["joint_space"], key + ".joint_space");
  if (n["stop"]) p.stop = r.boolean(n["stop"], key + ".stop");
  if (n["key"]) p.key = r.boolean(n["key"], key + ".key");
  if (n["tool_point"]) p.tool_point = r.vec3(n["tool_point"], key + ".tool_point");
  if (n["approach"]) {
    p.has_approach = true;
    p.approach = parse_approach(r, n["approach"], key + ".approach");
  }
  if (n["event"]) {
    p.event = r.string(n["event"], key + ".event");
    if (p.event != "grasp" && p.event != "release" && p.event != "detach") {
      r.fail(n["event"], key + ".event", "expected grasp, release or detach, got '" + p.event + "'");
    }
  }
  return p;
}

double positive(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  const double v = r.number(n, key);
  if (!(v > 0.0)) r.fail(n, key, "expected a positive number, got '" + n.Scalar() + "'");
  return v;
}

double non_negative(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  const double v = r.number(n, key);
  if (v < 0.0) r.fail(n, key, "expected a number >= 0, got '" + n.Scalar() + "'");
  return v;
}

/// {min: [x, y, z], max: [x, y, z]} with max > min on every axis.
sim::Box read_box(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  r.check_keys(n, key, {"min", "max"});
  sim::Box box;
  box.min = r.vec3(r.child(n, key, "min"), key + ".min");
  box.max = r.vec3(r.child(n, key, "max"), key + ".max");
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box.max(axis) > box.min(axis))) {
      r.fail(n, key, std::string("max must exceed min on every axis, got ") + "xyz"[axis] + ": min " +
                         format_double(box.min(axis)) + ", max " + format_double(box.max(axis)));
    }
  }
  return box;
}

/// {type: NAME, PARAMETER: VALUE, ...}: a registered goal type with exactly its parameters.
sim::GoalSpec read_goal(const YamlReader& r, const YAML::Node& n, const sim::TaskSpec& task) {
  const std::string key = "goal";
  if (!n.IsMap()) r.fail(n, key, "expected a map {type: NAME, ...}");
  sim::GoalSpec goal;
  const YAML::Node type = r.child(n, key, "type");
  goal.type = r.string(type, "goal.type");
  const sim::GoalType* registered = sim::find_goal_type(goal.type);
  if (!registered) {
    std::string list;
    for (const sim::GoalType& g : sim::goal_types()) list += (list.empty() ? "" : ", ") + g.name;
    r.fail(type, "goal.type", "unknown goal type '" + printable(goal.type) + "' (expected one of " + list + ")");
  }
  std::set<std::string> allowed{"type"};
  for (const sim::GoalParam& p : registered->params) allowed.insert(p.name);
  r.check_keys(n, key, allowed);
  for (const sim::GoalParam& p : registered->params) {
    const YAML::Node v = r.child(n, key, p.name);
    const std::string at = join_key(key, p.name);
    switch (p.kind) {
      case sim::GoalParam::Kind::kNumber: goal.numbers[p.name] = positive(r, v, at); break;
      case sim::GoalParam::Kind::kBox: goal.boxes[p.name] = read_box(r, v, at); break;
      case sim::GoalParam::Kind::kSegment: {
        const std::string segment = r.string(v, at);
        const bool known = std::any_of(task.segments.begin(), task.segments.end(),
                                       [&](const sim::SegmentSpec& s) { return s.name == segment; });
        if (!known) r.fail(v, at, "no segment named '" + printable(segment) + "' under 'segments'");
        goal.segments[p.name] = segment;
        break;
      }
    }
  }
  return goal;
}

void read_demonstrator(const YamlReader& r, const YAML::Node& n, sim::DemonstratorParams& d) {
  const std::string key = "demonstrator";
  r.check_keys(n, key, {"rate_hz", "fitts_a_s", "fitts_b_s_per_bit", "fitts_width_m", "clearance_m",
                        "clearance_per_m", "via_jitter_m", "duration_jitter", "encoder_noise_arm_rad",
                        "encoder_noise_torso_m", "yaw_offset_rad"});
  const auto get = [&](const char* name, double& out, bool strictly_positive) {
    const YAML::Node v = r.child(n, key, name);
    out = strictly_positive ? positive(r, v, join_key(key, name)) : non_negative(r, v, join_key(key, name));
  };
  get("rate_hz", d.rate_hz, true);
  get("fitts_a_s", d.fitts_a, false);
  get("fitts_b_s_per_bit", d.fitts_b, true);
  get("fitts_width_m", d.fitts_width, true);
  get("clearance_m", d.clearance, false);
  get("clearance_per_m", d.clearance_per_metre, false);
  get("via_jitter_m", d.via_jitter, false);
  get("duration_jitter", d.duration_jitter, false);
  get("encoder_noise_arm_rad", d.encoder_noise_arm, false);
  get("encoder_noise_torso_m", d.encoder_noise_torso, false);
  if (n["yaw_offset_rad"]) d.yaw_offset = r.number(n["yaw_offset_rad"], "demonstrator.yaw_offset_rad");
  if (d.duration_jitter >= 0.3) {
    r.fail(n["duration_jitter"], "demonstrator.duration_jitter", "expected < 0.3 (durations must stay positive)");
  }
}

}  // namespace

std::vector<std::string> task_names() { return {"harvesting", "digging", "seeding", "irrigation"}; }

sim::TaskSpec load_task(const std::string& path) {
  const YamlReader r(path);
  const YAML::Node& root = r.root();
  r.check_keys(root, "", {"task", "scene", "grid", "boundary_targets", "middle_target", "workspace",
                          "tolerances", "approach", "poses", "segments", "intended_contacts", "goal", "demonstrator", "fit"});
  sim::TaskSpec t;
  t.source = path;
  t.name = r.name(r.child(root, "", "task"), "task");
  // the scene: under models/ ("scenes/NAME.xml") or beside the task file, and nowhere else
  t.scene = r.string(r.child(root, "", "scene"), "scene");
  const std::string models = FURROW_MODEL_DIR;
  const std::string folder = fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path().string();
  const std::string in_models = (fs::path(models) / t.scene).string(), beside = (fs::path(folder) / t.scene).string();
  if (path_exists(in_models) && resolves_inside(in_models, models)) {
    t.scene = in_models;
  } else if (path_exists(beside) && resolves_inside(beside, folder)) {
    t.scene = beside;
  } else if (path_exists(in_models) || path_exists(beside)) {
    r.fail(root["scene"], "scene", "'" + printable(t.scene) + "' leaves models/ and the task file's folder");
  } else {
    r.fail(root["scene"], "scene", "no such file '" + printable(in_models) + "'");
  }
  model_files(t.scene);  // what the scene includes stays inside too

  // grid
  const YAML::Node grid = r.child(root, "", "grid");
  r.check_keys(grid, "grid", {"origin", "row_step", "column_step", "rows", "columns"});
  t.grid_origin = r.vec3(r.child(grid, "grid", "origin"), "grid.origin");
  t.row_step = r.vec3(r.child(grid, "grid", "row_step"), "grid.row_step");
  t.column_step = r.vec3(r.child(grid, "grid", "column_step"), "grid.column_step");
  t.rows = r.integer(r.child(grid, "grid", "rows"), "grid.rows");
  t.columns = r.integer(r.child(grid, "grid", "columns"), "grid.columns");
  if (t.rows < 1 || t.columns < 1) {
    r.fail(grid, "grid", "expected at least 1 row and 1 column (an empty grid), got rows " +
                             std::to_string(t.rows) + ", columns " + std::to_string(t.columns));
  }
  // bounded so that rows * columns (the target ids) cannot overflow
  for (const auto& [name, value] : {std::pair<const char*, int>{"rows", t.rows}, {"columns", t.columns}}) {
    if (value > kMaxGridSide) {
      r.fail(grid[name], std::string("grid.") + name,
             "expected at most " + std::to_string(kMaxGridSide) + ", got " + std::to_string(value));
    }
  }
  if (t.rows * t.columns > 1 && (t.row_step.norm() == 0.0 && t.rows > 1)) {
    r.fail(grid["row_step"], "grid.row_step", "is zero: every row would sit on the same targets");
  }
  if (t.columns > 1 && t.column_step.norm() == 0.0) {
    r.fail(grid["column_step"], "grid.column_step", "is zero: every column would sit on the same targets");
  }
  const auto target_id = [&](const YAML::Node& n, const std::string& key) {
    const int id = r.integer(n, key);
    if (id < 0 || id >= t.n_targets()) {
      r.fail(n, key, "expected a target id in 0.." + std::to_string(t.n_targets() - 1) + ", got " + n.Scalar());
    }
    return id;
  };
  const YAML::Node boundary = r.child(root, "", "boundary_targets");
  if (!boundary.IsSequence() || boundary.size() != 2) {
    r.fail(boundary, "boundary_targets", "expected two target ids [first, second]");
  }
  t.boundary_targets[0] = target_id(boundary[0], "boundary_targets[0]");
  t.boundary_targets[1] = target_id(boundary[1], "boundary_targets[1]");
  if (t.boundary_targets[0] == t.boundary_targets[1]) {
    r.fail(boundary, "boundary_targets",
           "the two boundary targets must differ, got " + std::to_string(t.boundary_targets[0]) + " twice");
  }
  t.middle_target = target_id(r.child(root, "", "middle_target"), "middle_target");

  // workspace and tolerances
  t.workspace = read_box(r, r.child(root, "", "workspace"), "workspace");
  const YAML::Node tol = r.child(root, "", "tolerances");
  r.check_keys(tol, "tolerances", {"position_m", "orientation_rad"});
  t.position_tolerance = positive(r, r.child(tol, "tolerances", "position_m"), "tolerances.position_m");
  t.orientation_tolerance = positive(r, r.child(tol, "tolerances", "orientation_rad"), "tolerances.orientation_rad");
  t.approach = parse_approach(r, r.child(root, "", "approach"), "approach");

  // fixed poses, then segments that refer to them
  if (root["poses"]) {
    const YAML::Node poses = root["poses"];
    if (!poses.IsMap()) r.fail(poses, "poses", "expected a map of NAME: [x, y, z]");
    for (const auto& kv : poses) {
      const std::string name = kv.first.Scalar();
      t.poses[name] = r.vec3(kv.second, "poses." + name);
    }
  }
  const YAML::Node segments = r.child(root, "", "segments");
  if (!segments.IsSequence() || segments.size() == 0) {
    r.fail(segments, "segments", "expected a non-empty list of segments");
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    const YAML::Node s = segments[i];
    const std::string key = "segments[" + std::to_string(i) + "]";
    r.check_keys(s, key, {"name", "via", "to", "lift"});
    sim::SegmentSpec seg;
    seg.name = r.name(r.child(s, key, "name"), key + ".name");  // a cell of the demos' index.csv
    if (s["via"]) {
      if (!s["via"].IsSequence()) r.fail(s["via"], key + ".via", "expected a list of poses");
      for (size_t v = 0; v < s["via"].size(); ++v) {
        seg.via.push_back(read_pose(r, s["via"][v], key + ".via[" + std::to_string(v) + "]", t));
      }
    }
    seg.end = read_pose(r, r.child(s, key, "to"), key + ".to", t);
    if (s["lift"]) seg.lift = r.boolean(s["lift"], key + ".lift");
    if (seg.end.frame == sim::PoseSpec::Frame::kHome && seg.via.empty() && seg.lift) {
      r.fail(s, key, "a segment that ends at home folds the arm back in joint space after its via "
                     "points: 'lift' needs at least one via point");
    }
    t.segments.push_back(std::move(seg));
  }
  int keys = 0;
  for (const sim::SegmentSpec& seg : t.segments) {
    for (const sim::PoseSpec& v : seg.via) keys += v.key;
    keys += seg.end.key;
  }
  if (keys != 1) r.fail(segments, "segments", "expected exactly one pose marked 'key: true', got " + std::to_string(keys));
  if (const YAML::Node contacts = root["intended_contacts"]) {
    if (!contacts.IsSequence()) r.fail(contacts, "intended_contacts", "expected a list of {object: NAME, geom: NAME}");
    for (size_t i = 0; i < contacts.size(); ++i) {
      const std::string key = "intended_contacts[" + std::to_string(i) + "]";
      r.check_keys(contacts[i], key, {"object", "geom"});
      t.intended_contacts.push_back({r.string(r.child(contacts[i], key, "object"), key + ".object"),
                                     r.string(r.child(contacts[i], key, "geom"), key + ".geom")});
    }
  }
  read_demonstrator(r, r.child(root, "", "demonstrator"), t.demonstrator);
  t.goal = read_goal(r, r.child(root, "", "goal"), t);
  if (root["fit"]) t.fit = read_fit(r, root["fit"], "fit");
  return t;
}

dmp::FitMethod read_fit(const YamlReader& r, const YAML::Node& node, const std::string& key) {
  const std::string name = r.string(node, key);
  try {
    return dmp::parse_fit_method(name);
  } catch (const Error&) {
    r.fail(node, key, "expected lwr or ls, got '" + printable(name) + "'");
  }
}

sim::TaskSpec load_task_by_name(const std::string& name_or_path) {
  // a name first: a file or folder of that name where furrow runs (demos written to ./seeding)
  // never stands in for the task
  const std::string named = std::string(FURROW_MODEL_DIR) + "/tasks/" + name_or_path + ".yaml";
  if (name_or_path.find('/') == std::string::npos && io::path_exists(named)) return load_task(named);
  if (io::path_exists(name_or_path)) return load_task(name_or_path);
  std::string list;
  for (const std::string& n : task_names()) list += (list.empty() ? "" : ", ") + n;
  throw Error("task '" + name_or_path + "': no such file and no models/tasks/" + name_or_path +
              ".yaml (expected one of " + list + ")");
}

}  // namespace furrow::io

// Task goals: the shipped task files name their goal types, every registered goal type reads back
// from YAML with its parameters, and an unknown type, a missing or extra parameter, or a scene
// without the goal's landmarks is an error that names it.
#include <furrow/sim/executor.h>
#include <furrow/sim/goal_types.h>
#include <furrow/sim/model.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "furrow/io/task_yaml.h"

namespace furrow::sim {
namespace {

namespace fs = std::filesystem;

/// What each number parameter is written as in the round trip.
constexpr double kNumber = 0.05;
/// The round trip's box.
const Box kBox{Eigen::Vector3d(-0.1, -0.2, 0.3), Eigen::Vector3d(0.1, 0.2, 0.4)};
/// The round trip's segment (one of seeding.yaml's).
const char* const kSegment = "seed_placing";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// models/tasks/seeding.yaml with its goal replaced by `goal` (one YAML line), written to a
/// scratch file; returns its path.
std::string seeding_with_goal(const std::string& name, const std::string& goal) {
  std::istringstream in(read(std::string(FURROW_MODEL_DIR) + "/tasks/seeding.yaml"));
  std::string text, line;
  bool in_goal = false;
  while (std::getline(in, line)) {
    if (line.rfind("goal:", 0) == 0) in_goal = true;
    else if (in_goal && !line.empty() && line[0] != ' ') in_goal = false;
    if (!in_goal) text += line + "\n";
  }
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("furrow-goals-test-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] { fs::remove_all(fs::temp_directory_path() / ("furrow-goals-test-" + std::to_string(::getpid()))); });
    return d;
  }();
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << text << goal << "\n";
  return path;
}

/// The error message of loading `path` ("" if it loads).
std::string load_error(const std::string& path) {
  try {
    io::load_task(path);
  } catch (const furrow::Error& e) {
    return e.what();
  }
  return "";
}

/// A goal line with every parameter of `type` at the round trip's values.
std::string goal_line(const GoalType& type) {
  std::ostringstream out;
  out << "goal: {type: " << type.name;
  for (const GoalParam& p : type.params) {
    out << ", " << p.name << ": ";
    switch (p.kind) {
      case GoalParam::Kind::kNumber: out << kNumber; break;
      case GoalParam::Kind::kBox: out << "{min: [-0.1, -0.2, 0.3], max: [0.1, 0.2, 0.4]}"; break;
      case GoalParam::Kind::kSegment: out << kSegment; break;
    }
  }
  out << "}";
  return out.str();
}

TEST(Goals, ShippedTasksNameTheirGoalTypes) {
  const std::map<std::string, std::string> expected = {{"digging", "dig_and_put_back"},
                                                       {"seeding", "seed_in_hole"},
                                                       {"irrigation", "pour_and_put_back"},
                                                       {"harvesting", "fruit_in_crate"}};
  for (const std::string& name : io::task_names()) {
    const TaskSpec task = io::load_task_by_name(name);
    EXPECT_EQ(task.goal.type, expected.at(name)) << name;
    EXPECT_NE(find_goal_type(task.goal.type), nullptr) << name;
    EXPECT_EQ(goal_object_at_target(task.goal), name == "seeding") << name;
  }
}

TEST(Goals, EveryRegisteredTypeReadsBackFromYaml) {
  ASSERT_EQ(goal_types().size(), 4u);
  for (const GoalType& type : goal_types()) {
    const TaskSpec task = io::load_task(seeding_with_goal(type.name, goal_line(type)));
    EXPECT_EQ(task.goal.type, type.name);
    for (const GoalParam& p : type.params) {
      switch (p.kind) {
        case GoalParam::Kind::kNumber: EXPECT_EQ(task.goal.numbers.at(p.name), kNumber) << p.name; break;
        case GoalParam::Kind::kBox:
          EXPECT_EQ(task.goal.boxes.at(p.name).min, kBox.min) << p.name;
          EXPECT_EQ(task.goal.boxes.at(p.name).max, kBox.max) << p.name;
          break;
        case GoalParam::Kind::kSegment: EXPECT_EQ(task.goal.segments.at(p.name), kSegment) << p.name; break;
      }
    }
    EXPECT_EQ(task.goal.numbers.size() + task.goal.boxes.size() + task.goal.segments.size(), type.params.size());
  }
}

TEST(Goals, BadGoalsAreErrorsNamingTheFileTheKeyAndTheValue) {
  const std::string unknown = seeding_with_goal("unknown", "goal: {type: weeding}");
  const std::string e1 = load_error(unknown);
  EXPECT_NE(e1.find(unknown), std::string::npos) << e1;
  EXPECT_NE(e1.find("key 'goal.type'"), std::string::npos) << e1;
  EXPECT_NE(e1.find("unknown goal type 'weeding'"), std::string::npos) << e1;

  const std::string e2 = load_error(seeding_with_goal("missing", "goal: {type: seed_in_hole, max_z_m: 0.53}"));
  EXPECT_NE(e2.find("key 'goal.below_soil_m'"), std::string::npos) << e2;
  EXPECT_NE(e2.find("missing"), std::string::npos) << e2;

  const std::string e3 = load_error(
      seeding_with_goal("extra", "goal: {type: seed_in_hole, max_z_m: 0.53, below_soil_m: 0.01, colour: red}"));
  EXPECT_NE(e3.find("key 'goal.colour'"), std::string::npos) << e3;
  EXPECT_NE(e3.find("unknown key"), std::string::npos) << e3;

  const std::string e4 = load_error(seeding_with_goal(
      "segment", "goal: {type: dig_and_put_back, segment: digging, put_back_m: 0.05, below_cup_floor_m: 0.005}"));
  EXPECT_NE(e4.find("key 'goal.segment'"), std::string::npos) << e4;
  EXPECT_NE(e4.find("no segment named 'digging'"), std::string::npos) << e4;

  const std::string e5 = load_error(seeding_with_goal("negative", "goal: {type: seed_in_hole, max_z_m: 0.53, below_soil_m: -0.01}"));
  EXPECT_NE(e5.find("key 'goal.below_soil_m'"), std::string::npos) << e5;
  EXPECT_NE(e5.find("'-0.01'"), std::string::npos) << e5;
}

TEST(Goals, TheExecutorRefusesAGoalItCannotJudge) {
  const TaskSpec seeding = io::load_task_by_name("seeding");
  const ModelPtr model = load_model(seeding.scene);
  const auto error_of = [&](const TaskSpec& task) -> std::string {
    try {
      Executor executor(task, model);
    } catch (const furrow::Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of(seeding), "");

  TaskSpec unknown = seeding;
  unknown.goal.type = "weeding";
  EXPECT_NE(error_of(unknown).find("unknown goal type 'weeding'"), std::string::npos) << error_of(unknown);

  TaskSpec missing = seeding;
  missing.goal.numbers.erase("max_z_m");
  EXPECT_NE(error_of(missing).find("missing parameter 'max_z_m'"), std::string::npos) << error_of(missing);

  // the seeding scene has no crate
  TaskSpec crate = seeding;
  crate.goal = {"fruit_in_crate", {}, {{"crate_inner", kBox}}, {}};
  const std::string e = error_of(crate);
  EXPECT_NE(e.find("goal 'fruit_in_crate' needs a body 'crate'"), std::string::npos) << e;
  EXPECT_NE(e.find(seeding.scene), std::string::npos) << e;
}

}  // namespace
}  // namespace furrow::sim

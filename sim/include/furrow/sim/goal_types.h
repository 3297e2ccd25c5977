#pragma once
/// \file goal_types.h
/// The goal types a task file may name under `goal: {type: ...}`, and the parameters each one
/// takes (sim/src/goals/registry.cc lists them; each type's measurement is in its own file under
/// sim/src/goals/).

#include <string>
#include <vector>

#include "furrow/sim/task.h"

namespace furrow::sim {

/// One parameter of a goal type.
struct GoalParam {
  enum class Kind {
    kNumber,   ///< a positive number (GoalSpec::numbers)
    kBox,      ///< {min: [x, y, z], max: [x, y, z]} (GoalSpec::boxes)
    kSegment,  ///< the name of one of the task's segments (GoalSpec::segments)
  };
  std::string name;
  Kind kind = Kind::kNumber;
};

/// A registered goal type.
struct GoalType {
  std::string name;
  std::vector<GoalParam> params;  ///< every one of them is required
  bool object_at_target = false;  ///< the task object's goal is the episode's target (the hole)
};

/// Every registered goal type.
const std::vector<GoalType>& goal_types();

/// The goal type named `name`, or nullptr.
const GoalType* find_goal_type(const std::string& name);

/// Whether `goal`'s task object should end at the episode's target (false for an unknown type).
bool goal_object_at_target(const GoalSpec& goal);

}  // namespace furrow::sim

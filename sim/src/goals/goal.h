#pragma once
/// \file goal.h
/// Private to furrow_sim: a task's goal as the executor sees it. A goal finds its landmarks in
/// the scene once, is reset at the start of each episode, observes every physics step, and
/// judges the state the episode ends in. Each goal type is one file in this folder; registry.cc
/// maps the type named in the task file to it (and lists the parameters in goal_types.h).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "../held_objects.h"
#include "furrow/sim/task.h"

namespace furrow::sim {

/// What a goal is told at the start of an episode.
struct GoalEpisode {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< the episode's target [m]
  int task_object = -1;   ///< the free object nearest to the target at the start
  int plan_segments = 0;  ///< segments of the plan (the task's, when they agree)
};

/// The state an episode ends in.
struct GoalEnd {
  const mjData* d;
  int held;                                ///< the object still in the hand, -1: none
  const std::vector<bool>& detached;       ///< per object: came off its stem
  const std::vector<double>& detach_time;  ///< per object: when [s], -1: never
};

/// Whether the goal was met, and what was measured (part of ExecutionResult::goal_detail).
struct GoalVerdict {
  bool met = false;
  std::string detail;
};

/// One task's goal check; one per Executor (it holds per-episode state).
class Goal {
 public:
  virtual ~Goal() = default;
  /// Forget the last episode.
  virtual void reset(const GoalEpisode& episode) = 0;
  /// After each physics step: `segment` is the plan segment at the new time (-1 after the plan).
  /// d's qpos and qvel are the new state's; its poses (xpos, site_xpos) may be older (the executor
  /// refreshes them only where it reads them), so read objects through their qpos (held_objects.h).
  virtual void observe(const mjData* d, int segment) = 0;
  /// The goal at the episode's end.
  virtual GoalVerdict judge(const GoalEnd& end) const = 0;
};

/// The goal of `task` (task.goal) in the scene `m` with its free objects `objects` (which must
/// outlive it). \throws furrow::Error for an unknown type, a missing or extra parameter, or a
/// scene without the goal's landmarks.
std::unique_ptr<Goal> make_goal(const TaskSpec& task, const mjModel* m,
                                const std::vector<detail::FreeObject>& objects);

}  // namespace furrow::sim

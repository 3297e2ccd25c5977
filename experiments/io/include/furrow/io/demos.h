#pragma once
/// \file demos.h
/// Demonstration sets on disk: DIR/index.csv plus, per target, <task>_<id>_joints.csv
/// (t + joint names) and <task>_<id>_tool.csv (t,x,y,z,qw,qx,qy,qz of gripper_grasping_frame in
/// base_footprint). index.csv: target_id, target_x/y/z [m], joints_file, tool_file, duration_s,
/// segment_ends (last sample of each segment, ';'-separated), segment_names, events
/// (name@sample, ';'-separated), key_sample (the sample at the task's key pose), moves (the
/// sub-movements, ';'-separated kind@last@knot: c a hand path, j a joint-space move, its last
/// sample and the segment's pose it ends at, -1 home; sim::DemoMove).

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "furrow/kinematics/chain.h"
#include "furrow/sim/demonstrator.h"
#include "furrow/sim/task.h"

namespace furrow::io {

/// The demonstrator seed used when none is given.
inline constexpr std::uint64_t kDefaultDemoSeed = 1;

/// models/tiago/tiago.urdf from base_footprint to gripper_grasping_frame.
kinematics::Chain load_tiago_chain();

/// Records every target of the task (ids 0 .. n_targets - 1) with the demonstrator seed, each the
/// demonstrator's first take, not checked; `recorded` (if given) is called after each
/// demonstration (progress).
std::vector<sim::Demonstration> record_task_demos(const sim::TaskSpec& task,
                                                  const kinematics::Chain& chain,
                                                  std::uint64_t seed,
                                                  const std::function<void()>& recorded = {});

/// The same, the recordings of the targets `checked` each replayed in `scene` (the task's) and
/// taken again where not clean; a target no take of which is clean is an error naming the task,
/// target, segment and contact (sim::Demonstrator). Every path that runs episodes checks so the
/// recordings it uses (episode::recordings_used), as the suite's check does: a take depends on
/// its own replay only, so every path plans from the same takes.
std::vector<sim::Demonstration> record_task_demos(const sim::TaskSpec& task,
                                                  const kinematics::Chain& chain,
                                                  std::uint64_t seed,
                                                  const sim::ModelPtr& scene,
                                                  const std::set<int>& checked,
                                                  const std::function<void()>& recorded = {});

/// Writes index.csv and the per-target CSVs into `dir` (created if needed). Each file appears
/// atomically; index.csv is written last.
void write_demos(const std::string& dir, const sim::TaskSpec& task,
                 const std::vector<sim::Demonstration>& demos);

/// Reads a demonstration set written by write_demos (or by hand in that format); the tool
/// trajectories are read from the tool files. Errors name the file, line and value.
std::vector<sim::Demonstration> read_demos(const std::string& dir, const sim::TaskSpec& task);

}  // namespace furrow::io

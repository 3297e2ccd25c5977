#pragma once
/// \file external_method.h
/// External generalisation methods: a researcher's program (Python, say) that reads the
/// demonstrations and the new target from REQUEST.json and writes its plan to PLAN.csv. The
/// protocol, for the researchers, is docs/methods.md; this is furrow's side of it, in namespace
/// furrow::io, with no knowledge of episodes (the caller executes and judges the plan as it does
/// a built-in method's).
///
/// The program runs as `command... <dir>/REQUEST.json <dir>/PLAN.csv` from an argv list (no
/// shell), in <dir>, a fresh private temporary folder (mkdtemp under $TMPDIR, else /tmp) that is
/// removed afterwards whatever happened, under a wall-clock timeout that kills its whole process
/// group. A misbehaving program (it cannot be started, fails, hangs, writes no plan or a bad one)
/// is never an exception: the result says why, in one line.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "furrow/planner/trajectory.h"

namespace furrow::sim {
struct Demonstration;
}

namespace furrow::io {

/// Timeout of an external method when the suite gives none [s].
inline constexpr double kDefaultMethodTimeoutS = 30.0;
/// Largest relative deviation of a plan's time step from the request's dt: the same slack as a
/// demonstration file's uniform-step check (a plan written with rounded times passes, a missing
/// or doubled sample does not).
inline constexpr double kPlanStepRelTol = 1e-3;
/// Fewest samples a plan may have.
inline constexpr int kMinPlanSamples = 2;
/// Largest PLAN.csv furrow reads [bytes]: a minute at 100 Hz is about 150 kB.
inline constexpr unsigned long long kMaxPlanBytes = 256ull << 20;
/// Longest stderr line quoted in an error [characters].
inline constexpr size_t kMaxQuotedStderr = 300;

/// A segment of the task, as the program sees it.
struct ExternalSegment {
  std::string name;
  bool depends_on_target = false;  ///< its end (or a via point) is placed relative to the target
};

/// One demonstration the program may use: its files (absolute paths) and where it was recorded.
struct ExternalDemo {
  int target_id = 0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< [m]
  std::string tool_csv;                              ///< t,x,y,z,qw,qx,qy,qz
  std::string joints_csv;        ///< t,<joint names> in the request's joint_names order
  std::vector<int> segment_end;  ///< last sample (row index, 0-based) of each segment
};

/// What REQUEST.json says.
struct ExternalRequest {
  std::string task;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< the episode's target [m]
  std::vector<ExternalSegment> segments;
  std::vector<ExternalDemo> demos;
  double dt = 0.01;                      ///< the plan's required time step [s]
  std::vector<std::string> joint_names;  ///< torso, arm_1..7: the joint-space plan's columns
};

/// Writes each demonstration's tool and joint recordings into `dir` (created if missing) as
/// demo-<i>-tool.csv and demo-<i>-joints.csv, i its index in `demos`, every number in its
/// shortest exact (round-trip) form, and returns the entries for ExternalRequest::demos
/// (absolute paths). Write them once and share them between the episodes that use the same
/// demonstrations. The joints file has the columns `t,<joint_names>` in that order.
/// \throws furrow::Error when a demonstration lacks one of `joint_names` or the folder cannot
/// be written.
std::vector<ExternalDemo> write_demo_files(const std::string& dir,
                                           const std::vector<const sim::Demonstration*>& demos,
                                           const std::vector<std::string>& joint_names);

/// The JSON text of REQUEST.json for `request` (with the `protocol` and `plan_columns` fields).
std::string request_json(const ExternalRequest& request);

/// What the program planned, or why there is no plan.
struct ExternalPlan {
  bool ok = false;
  /// "" on success; else one line: what was wrong, with the value, and
  /// " (stderr: <the program's last non-empty stderr line>)" when it printed any.
  std::string error;
  bool joint_space = false;  ///< the plan's columns are the joint names (else x..qz)
  /// The plan: names x,y,z,qw,qx,qy,qz or the request's joint names; t as the file gave it.
  Trajectory plan;
  std::vector<int> segment_end;  ///< last sample of each segment (one per request segment)
  double ms = 0.0;  ///< wall-clock time of the whole call [ms]: request, program, plan read
};

/// Runs the external method `command` (argv; command[0] looked up in PATH unless it holds a
/// '/') on `request` as described at the top, with `timeout_s` (> 0) as the limit, and reads
/// and checks PLAN.csv: the header `t,x,y,z,qw,qx,qy,qz,segment` or
/// `t,<joint_names in order>,segment`, every cell a finite number, at least kMinPlanSamples
/// rows, every step request.dt within kPlanStepRelTol, and the segment column the integers
/// 0 .. n_segments - 1, non-decreasing, each present.
///
/// Since the program runs in the temporary folder, the arguments that name an existing file or
/// folder relative to furrow's working directory (command[0] with a '/', a script) are passed
/// as absolute paths.
/// \throws furrow::Error for furrow's own failures only: `timeout_s` not > 0, request.dt not
/// > 0, a request without segments or joint names, an empty command, no temporary folder or
/// REQUEST.json could be written.
ExternalPlan run_external_method(const std::vector<std::string>& command, double timeout_s,
                                 const ExternalRequest& request);

/// Reads and checks a plan file of the PLAN.csv format against `request`'s segments, dt and joint
/// names, as run_external_method does (`furrow render --plan`, `furrow episode --plan`).
/// \throws furrow::Error naming the file, line, column and value.
ExternalPlan read_plan_csv(const std::string& path, const ExternalRequest& request);

/// Checks, before anything runs, that `command` can be started: not empty, and command[0] an
/// executable in PATH (a bare name) or an executable regular file (a path with a '/', relative
/// to furrow's working directory).
/// \throws furrow::Error "command: 'xyz' not found in PATH" and the like (exit code 2).
void check_external_command(const std::vector<std::string>& command);

}  // namespace furrow::io

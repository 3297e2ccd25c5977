#pragma once
/// \file episode_runner.h
/// One episode: a method plans the whole task for a target from the demonstrations it is given,
/// the plan is mapped onto the robot, MuJoCo executes it, and the outcome is judged.
///
/// Planning. A task is a sequence of segments (the paper's subtasks), each made of the moves the
/// demonstrator made (sim::DemoMove): hand paths, and joint-space moves (the unfold, a change of
/// grip, the fold). Each move is one DMP, fitted to that move of each demonstration the method
/// uses (with the method's formulation) and generalised to the episode's target by the method's
/// own rule: a hand path per Cartesian DoF plus a quaternion DMP, a joint-space move per joint.
/// A move starts where the plan is (home for the first) and ends at its nominal pose for the
/// target (task YAML, without the demonstrator's jitter); a joint-space move ends in the
/// configuration holding that pose nearest to the method's own blend of its demonstrations'
/// configurations there (generalize::Method::blend). A move whose start and end do not depend on
/// the target keeps its demonstrated amplitude (generalize::Query::fixed).
///
/// Execution, the same for every method (sim/arm_ik.h): hand paths are mapped onto the arm by
/// warm-started IK within the joint limits and within kPathSpeedShare of the joints' velocity
/// limits, the null space leaning toward the task's working posture at the target (a function of
/// the target alone); joint-space moves are executed as planned. The servos get the plan as
/// Tiago's controller passes it on, each joint's step held to its URDF velocity limit
/// (sim::Executor::hold_to_speed_limits): a plan too fast lags, and its execution is judged.
///
/// `replay` executes the target's own recorded joints as they are: the ceiling of every method.
///
/// Success, paper Sec. IV.B.1 and DESIGN.md: the failure order is episode_judge.h's.

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "furrow/io/external_method.h"
#include "furrow/kinematics/chain.h"
#include "furrow/planner/dmp.h"
#include "furrow/planner/generalize.h"
#include "furrow/sim/demonstrator.h"
#include "furrow/sim/engine.h"
#include "furrow/sim/executor.h"
#include "furrow/sim/task.h"

namespace furrow::episode {

/// The id of a method run by a program of the researcher's (io/external_method.h, docs/methods.md).
inline constexpr const char* kExternal = "external";

/// Whether external methods may run in this process (default: no). A suite is data that may come
/// from anywhere, and an external method runs a program it names: only the user's explicit
/// consent (`--allow-external`) lets it run; without it, planning one throws furrow::Error.
void allow_external_methods(bool allowed);
bool external_methods_allowed();

/// A method and its parameters.
struct MethodSpec {
  MethodSpec() = default;
  /// A method by id, with its database size and the guard setting (kernels: the default).
  MethodSpec(std::string id, int db = 0, bool guard = false) : method(std::move(id)), db_size(db), workspace_guard(guard) {}

  std::string method = "proposed-2";  ///< replay, external, or an id of generalize::method_ids()
  int db_size = 0;                    ///< for a method that takes one: demos in its database
  bool workspace_guard = false;       ///< clamp every planned sample into the workspace box
  int n_kernels = 50;                 ///< kernels per DoF
  // external methods only
  std::string name;                   ///< its label in every file
  std::vector<std::string> command;   ///< the program and its first arguments (argv, no shell)
  std::vector<int> demos;             ///< the target ids of the demonstrations it is given
  double timeout_s = 30.0;            ///< longest run per episode [s]
  /// "conventional-db/9", "interp-n/4", "proposed-2", an external method's name (+ "+guard").
  std::string label() const;
  /// Its `method` column in episodes.csv: the id, or an external method's name.
  const std::string& column() const { return method == kExternal ? name : method; }
};

/// Throws furrow::Error for an unknown method, a db_size it cannot use, or an external method
/// whose name is not a valid label, whose command is not found, or whose demos lie off the grid.
void validate(const MethodSpec& spec, const sim::TaskSpec& task);

/// The task's target grid, as the methods pick their demonstrations from it.
generalize::Grid grid_of(const sim::TaskSpec& task);

/// The demonstrations a method plans from, by target id (generalize::Method::demos; an external
/// method's `demos`; replay: none of the database, the target's own recording).
std::vector<int> database_targets(const sim::TaskSpec& task, const MethodSpec& spec);
/// The recordings an episode of `spec` at grid target `target_id` stands on, which every path
/// checks (io::record_task_demos): the target's own (its replay, NPE's reference; none when
/// `target_id` < 0, a target off the grid or a fruit) and those the method plans from.
std::set<int> recordings_used(const sim::TaskSpec& task, const MethodSpec& spec, int target_id);
/// How many demonstrations the method needs recorded (DBT, Eq. 11): replay needs every target's.
int demos_recorded(const sim::TaskSpec& task, const MethodSpec& spec);

/// Whether move `m` of recording `d` starts and ends at poses that do not depend on the target
/// (a fixed pose to a fixed pose: generalize::Query::fixed).
bool move_is_fixed(const sim::TaskSpec& task, const sim::Demonstration& d, size_t m);

/// The id of the method that executes the target's own recording.
inline constexpr const char* kReplay = "replay";

/// A planned task, in Cartesian space and on the robot.
struct TaskPlan {
  Trajectory tool;                  ///< t,x,y,z,qw,qx,qy,qz of the grasp frame at the demos' rate
  /// (n x 8) torso, arm_1..7: the hand paths' IK and the joint-space moves as planned; empty when
  /// the plan was not mapped onto the robot (degenerate)
  Eigen::MatrixXd joints;
  std::vector<int> segment_end;     ///< last sample of each segment
  std::vector<sim::DemoEvent> events;
  int key_sample = 0;
  std::vector<int> demos_used;      ///< target ids
  std::vector<std::string> warnings;
  std::vector<std::string> notes;   ///< the methods' documented fallbacks (generalize.h), per segment
  bool extrapolated = false;
  std::string method_error;         ///< why an external method gave no plan, "" if it gave one
  std::string degenerate;           ///< why a conventional fit is undefined, "" if it is not
  double max_workspace_violation = 0.0;  ///< before the guard [m]
  bool paper_success = false;       ///< every sample inside the workspace box, before the guard
  std::string ik_reason;            ///< "", "ik" or "joint-limit": the arm cannot follow the plan
  std::string ik_detail;            ///< where and why
  int ik_fail_sample = -1;          ///< the sample ik_reason is about (first one), -1 if none
  double ik_ms = 0.0;               ///< time spent mapping the plan onto the robot [ms]
};

/// Everything an episode measured (one row of episodes.csv).
struct EpisodeResult {
  std::string task, method;
  int db_size = 0;
  bool workspace_guard = false;
  int target_id = 0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  bool success = false;
  bool paper_success = false;
  std::string reason;           ///< "" on success, else the first failure (see the file comment)
  std::string detail;           ///< what the reason measured
  double npe = 0.0;             ///< Eq. 9, mean over segments [-]
  double hli = 0.0;             ///< Eq. 10 [m/s^2]
  double key_position_error = 0.0;     ///< plan vs demo at the key pose [m]
  double key_orientation_error = 0.0;  ///< [rad]
  double max_workspace_violation = 0.0;  ///< [m]
  double max_tracking_error = 0.0;       ///< [m]; 0 when not executed
  /// The peak executed joint speed over its URDF velocity limit (the largest over the joints);
  /// NaN when not executed.
  double max_joint_speed_ratio = NAN;
  /// The executed grasp frame at the plan's key sample against the task's nominal key pose at
  /// the target (session 3's "error at grasp"); NaN when not executed that far.
  double exec_key_position_error = NAN;     ///< [m]
  double exec_key_orientation_error = NAN;  ///< [rad]
  int n_collisions = 0;
  /// The first collision as "kind:geom1/geom2" (kind self, scene or held; names kept to
  /// [A-Za-z0-9._-]), "" if none.
  std::string contact;
  bool extrapolated = false;
  int n_warnings = 0;
  double plan_ms = 0.0, ik_ms = 0.0, sim_ms = 0.0, total_ms = 0.0;
  TaskPlan plan;                ///< the plan (not written to episodes.csv)
  sim::ExecutionResult execution;  ///< the run (empty when not executed)
};

/// The outcomes of distinct plans, and the rollouts of recent distinct DMPs and the arm's IK
/// along recent distinct hand paths, shared by runners across threads (thread-safe).
class EpisodeCache;
/// A cache for the runners of one task, scene and demonstration set. `share_rollouts_with`
/// (optional): keep the rollouts and the IK in that cache's memory budget instead (a rollout
/// depends on the DMP alone, the IK on the chain and its inputs, so every task of a suite with
/// one chain can share them).
std::shared_ptr<EpisodeCache> make_episode_cache(const std::shared_ptr<EpisodeCache>& share_rollouts_with = nullptr);

/// A task's demonstrations by target id, shared read-only by the runners of several workers.
using Demonstrations = std::shared_ptr<const std::vector<sim::Demonstration>>;

/// Runs episodes of one task. Caches fitted demonstrations; not thread-safe: one per worker.
class EpisodeRunner {
 public:
  /// `demos`: the task's demonstrations by target id (all of the grid). `model`: the task's
  /// scene, shared read-only and kept by reference: it must outlive the runner, unmoved.
  EpisodeRunner(const sim::TaskSpec& task, const kinematics::Chain& chain,
                std::vector<sim::Demonstration> demos, const sim::ModelPtr& model);
  /// The same, sharing `demos` (not null) with other runners instead of copying them.
  EpisodeRunner(const sim::TaskSpec& task, const kinematics::Chain& chain, Demonstrations demos,
                const sim::ModelPtr& model);
  ~EpisodeRunner();

  /// Plans the task at `target` and maps it onto the robot. With `realised` (tests), every move
  /// starts and ends where that recording started and ended it instead (what remains is the
  /// method's own reproduction error).
  TaskPlan plan(const MethodSpec& spec, const Eigen::Vector3d& target, const sim::Demonstration* realised = nullptr);

  /// A plan given as samples at the demonstrations' rate, a plan file's or an external method's
  /// (io::read_plan_csv): a hand path mapped onto the robot by the same IK rule as every
  /// method's, or joints executed as given; the grasp events and the key pose at the same phase
  /// of each segment as in the recording nearest to `target`.
  TaskPlan plan_from_samples(const io::ExternalPlan& samples, const Eigen::Vector3d& target);
  /// What a plan of the task at `target` must be (io::read_plan_csv): segments, step, joints.
  io::ExternalRequest plan_request(const Eigen::Vector3d& target) const;

  /// Executes and judges a plan already made, as run() does (the plan's workspace and IK
  /// verdicts first): `truth` is the recording at the target (NPE and key errors). `label`
  /// names the method in the result.
  EpisodeResult run_plan(const std::string& label, const TaskPlan& plan, const Eigen::Vector3d& target,
                         int target_id, const sim::Demonstration& truth);

  /// Plans, maps onto the robot, executes and judges the episode at grid target `target_id`.
  EpisodeResult run(const MethodSpec& spec, int target_id);

  /// Look up (and store) every DMP rollout, every hand path the arm's IK follows, every
  /// joint-space end it holds and every plan's outcome in `cache`: a DMP already rolled out (the
  /// same bytes) is not rolled out again, a hand path already followed from the same start in
  /// the same posture is not followed again, and a plan already run (the same bytes
  /// at the same target, e.g. conventional-db choosing the same demo for several database sizes,
  /// or a guard that clamps nothing) is not run again. The results are those without the cache.
  /// Share one cache among the runners of one task, scene and demonstration set only. Cached
  /// outcomes carry no execution trace. Null (the default): everything is computed.
  void share_cache(std::shared_ptr<EpisodeCache> cache);

  /// The same episode at any target position (session 3's fruits on the plant): `target_id`
  /// labels the result, `truth` is the demonstration at that target (NPE and key errors).
  EpisodeResult run_at(const MethodSpec& spec, const Eigen::Vector3d& target, int target_id,
                       const sim::Demonstration& truth);
  /// As run_at(), but nothing, at once, when another runner sharing the cache is executing the
  /// same plan right now (instead of waiting for its outcome): come back to the episode later.
  std::optional<EpisodeResult> try_run_at(const MethodSpec& spec, const Eigen::Vector3d& target, int target_id,
                                          const sim::Demonstration& truth);

  /// Record the executed state every 1/fps of simulated time (EpisodeResult::execution.frames,
  /// for rendering); such episodes are always executed, never taken from the cache.
  /// 0 (the default) records none.
  void record_frames(double fps);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Session 3: the harvesting task on the plant scene (models/scenes/harvesting_plant.xml),
/// planned from the lab's demonstrations, at the plant's five fruits.
inline constexpr int kPlantFruits = 5;
/// `harvesting` with the plant scene.
sim::TaskSpec plant_task(const sim::TaskSpec& harvesting);
/// The positions of the scene's free bodies fruit_0 .. fruit_4 [m]; furrow::Error if one is missing.
std::vector<Eigen::Vector3d> plant_fruits(const sim::ModelPtr& model, const std::string& scene);
/// The demonstrator at each fruit (NPE's reference there), labelled with the fruit's number, not
/// checked (the suite checks those its episodes use on the plant).
std::vector<sim::Demonstration> plant_truth(const sim::TaskSpec& task, const kinematics::Chain& chain,
                                            const std::vector<Eigen::Vector3d>& fruits, std::uint64_t seed);

/// NPE (Eq. 9, mean over segments, each plan segment resampled onto the recording's), HLI
/// (Eq. 10) and the key-pose errors of `plan` against the recording `demo`, into `r`.
void measure(const sim::TaskSpec& task, const TaskPlan& plan, const sim::Demonstration& demo, EpisodeResult& r);

/// The method label of an episode run from a plan file.
inline constexpr const char* kPlanFile = "plan-file";
/// A plan file (`furrow plan --out`: t,x,y,z,qw,qx,qy,qz,segment, or with --joints
/// t,<joint names>,segment) read and checked (io::read_plan_csv), completed by
/// EpisodeRunner::plan_from_samples and judged as every episode (EpisodeRunner::run_plan), at
/// `target` (`target_id` labels it; `truth`: the recording there). `furrow episode --plan` and
/// `furrow render --plan` both run this.
EpisodeResult run_plan_file(EpisodeRunner& runner, const std::string& path, const Eigen::Vector3d& target,
                            int target_id, const sim::Demonstration& truth);

/// One-line summary, and a readable multi-line table of every metric.
std::string format_result_table(const EpisodeResult& r);
/// The result as JSON text (every field of episodes.csv, plus warnings and collisions).
std::string format_result_json(const EpisodeResult& r);

}  // namespace furrow::episode

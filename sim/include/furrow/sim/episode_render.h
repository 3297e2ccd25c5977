#pragma once
/// \file episode_render.h
/// Pictures of one episode: its recorded states (StateFrame) rendered with what explains the
/// outcome drawn into the scene, and a contact sheet of keyframes.
///
/// Overlays (colours fixed, so that every picture reads the same way):
///   planned tool path        3 px blue line (red where the plan is outside the box)
///   demonstrated path        2 px orange line (the recording at the episode's target)
///   target marker            yellow sphere
///   workspace box            white wireframe of GL lines
///   plan leaves the box      red spheres where the planned path crosses the box outward
///   planned tool now         blue sphere at the plan's position at the frame's time
///   contact points           red spheres at the contacts of the episode's collision pairs
///                            (from the collision's time on, at its first contact point)
///   where the object ended   magenta sphere once the plan has ended, and a magenta line to
///                            the target when that is the object's goal (the seed's miss)
///   failing sample           a large red sphere at the planned tool position of the sample where
///                            a plan that was not executed fails (ik, joint-limit: the sample
///                            the arm cannot follow; workspace: the first sample outside the
///                            box), and the text names the sample, its time and the reason
///   text                     task, method, target, time and segment; outcome and its reason
/// Polylines are thinned to one line per kPathStep of path length (GL lines: a capsule costs
/// about 30x more in software GL).
///
/// Determinism: the same frames, overlay, camera and renderer settings give the same pixels on
/// the same machine (software GL; no time or randomness enters).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "furrow/planner/trajectory.h"
#include "furrow/sim/engine.h"
#include "furrow/sim/executor.h"
#include "furrow/sim/render.h"
#include "furrow/sim/task.h"

namespace furrow::sim {

/// Path length per drawn line of a polyline [m].
inline constexpr double kPathStep = 0.01;
/// Keyframes on a contact sheet.
inline constexpr int kMinKeyframes = 8;
inline constexpr int kMaxKeyframes = 12;

/// Everything drawn over an episode's states.
struct EpisodeOverlay {
  Trajectory plan;                       ///< planned tool path t,x,y,z,... (may be empty)
  std::vector<int> segment_end;          ///< last plan sample of each segment
  std::vector<std::string> segment_names;
  Trajectory demo;                       ///< demonstrated tool path at the target (may be empty)
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< [m]
  Box workspace;                         ///< the task's workspace box
  std::vector<ContactEvent> collisions;  ///< the execution's unintended contacts
  std::string title;                     ///< e.g. "digging | proposed-2 | target 12 (0.56, -0.30, 0.50)"
  bool success = false;
  std::string reason;                    ///< "" on success, else the failure reason
  std::string detail;                    ///< what the reason measured
  bool executed = true;                  ///< false: the plan was not run (animated or home pose)
  bool animated = false;                 ///< frames follow the plan's IK (plan_frames), not executed
  int failing_sample = -1;               ///< plan sample where it fails before execution, -1: none
  std::string still_note;                ///< why a not executed episode is a still frame ("": it is not)
  bool has_object_final = false;         ///< draw where the task object ended up
  Eigen::Vector3d object_final = Eigen::Vector3d::Zero();  ///< [m]
  bool object_goal_is_target = false;    ///< also a line from object_final to the target (seeding)
};

/// Frames for an episode that was not executed (workspace, ik, degenerate): the scene's home
/// keyframe every 1/fps over `duration` [s] (at least one frame).
std::vector<StateFrame> home_frames(const ModelPtr& model, double duration, double fps);

/// Frames of a plan that was not executed, animated: the robot's torso and arm_1..7 follow
/// `joints` (n x 8, the IK of the plan, at times `t` [s]) every 1/fps from t(0) up to and
/// including sample `last_sample` (a last frame exactly at its time is added when the 1/fps
/// grid misses it); joints are interpolated linearly between samples. Everything else (fingers,
/// objects) stays at the home keyframe. \throws furrow::Error on sizes that do not match.
std::vector<StateFrame> plan_frames(const ModelPtr& model, const Eigen::VectorXd& t, const Eigen::MatrixXd& joints,
                                    int last_sample, double fps);

/// Camera choice for a collision. Rays are cast with mj_ray over the geoms of the groups shown
/// by default (0, 1, 2), static geoms included. A target is in clear sight of a camera when it
/// lies inside the camera's field of view (kViewMargin of it) and the first geom the ray from
/// the camera hits is
///   - no geom, or a geom within kSightTolerance of the target's distance, or
///   - a geom of one of `allowed_bodies` (the contact's two bodies, the gripper's bodies)
///     within kSightBodyTolerance of it (the surface in front of the point, visual meshes
///     that are larger than the collision primitives).
inline constexpr double kSightTolerance = 0.03;      ///< [m]
inline constexpr double kSightBodyTolerance = 0.15;  ///< [m]
inline constexpr double kViewMargin = 0.9;           ///< fraction of the half field of view
inline constexpr double kFreeCameraDistance = 1.8;   ///< [m] of the generated cameras
inline constexpr double kAspect = 4.0 / 3.0;         ///< of the rendered images (640 x 480)

/// Whether `target` is in clear sight of `view` in state `d` (positions computed; see above).
bool clear_sight(const ModelPtr& model, const mjData* d, const CameraView& view, const Eigen::Vector3d& target,
                 const std::vector<int>& allowed_bodies);

/// The bodies of the gripper: "gripper_link" and its subtree (empty if the model has none).
std::vector<int> gripper_bodies(const ModelPtr& model);

/// The cameras tried for a contact at `contact`, in order: `preferred`, the model's other
/// cameras in id order, then free cameras at kFreeCameraDistance looking at the contact at
/// azimuths 0, 45, .., 315 deg and elevations -20 and -45 deg (all of -20 first).
std::vector<CameraView> camera_candidates(const ModelPtr& model, const Eigen::Vector3d& contact,
                                          const std::string& preferred);

/// The first of camera_candidates from which both the contact point (between geoms `geom1` and
/// `geom2`) and the gripper (the position of body "gripper_link") are in clear sight in state
/// `d`; `preferred` if none is. Deterministic.
CameraView choose_contact_camera(const ModelPtr& model, const mjData* d, const Eigen::Vector3d& contact, int geom1,
                                 int geom2, const std::string& preferred);

/// Renders the frames of one episode. Owns an OffscreenRenderer: one per thread (render.h).
class EpisodeRenderer {
 public:
  /// \throws furrow::Error as OffscreenRenderer (no GL, size beyond the model's offscreen buffer).
  EpisodeRenderer(const ModelPtr& model, int width, int height, RenderQuality quality);
  ~EpisodeRenderer();
  EpisodeRenderer(const EpisodeRenderer&) = delete;
  EpisodeRenderer& operator=(const EpisodeRenderer&) = delete;

  /// Sets the episode to draw: its overlay and its frames (kept by copy). Locates the first
  /// contact point of each collision from the frames around its time.
  void set_episode(const EpisodeOverlay& overlay, const std::vector<StateFrame>& frames);

  int n_frames() const;
  /// Frame `k` (0 .. n_frames - 1), full size, with the whole overlay and text.
  RgbImage frame(int k, const CameraView& camera);

  /// The camera that shows the episode: with a collision, choose_contact_camera at the state of
  /// its first contact point (the first collision's); else `preferred`.
  CameraView choose_camera(const std::string& preferred);

  /// The first contact point of the first collision that set_episode located: its geoms, the
  /// point [m] and the state where it was found (found = false without a collision).
  struct Contact {
    bool found = false;
    int geom1 = -1, geom2 = -1;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    StateFrame state;
  };
  Contact first_contact() const;

  /// The keyframes of the contact sheet (choose_keyframes over the frames).
  std::vector<int> keyframes() const;
  /// Contact sheet: a title strip, then the keyframes as half-size tiles in rows of 4, with
  /// 4 px separators. Tiles show the time and segment; the tile at a failure says so.
  RgbImage contact_sheet(const CameraView& camera);

  OffscreenRenderer& renderer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Indices of keyframes among frames at times `frame_t` [s] (increasing): the first and last
/// frames, the frames nearest each time in `must_t` (segment boundaries, a failure), then the
/// middles of the largest remaining gaps until there are `max_n` (or every frame, if fewer).
/// When `must_t` alone gives more than `max_n`, the evenly spread subset is kept. Sorted, unique.
std::vector<int> choose_keyframes(const std::vector<double>& frame_t, const std::vector<double>& must_t,
                                  int max_n = kMaxKeyframes);

/// Tiles (all the same size) in a grid of `columns`, separated by `separator` px of dark grey;
/// `banner` (optional, any width up to the grid's) above them. \throws furrow::Error on
/// tiles of different sizes.
RgbImage compose_grid(const std::vector<RgbImage>& tiles, int columns, int separator,
                      const RgbImage* banner = nullptr);

/// Variance of the grey level of `image` [(8-bit level)^2]: 0 for a blank image.
double grey_variance(const RgbImage& image);

}  // namespace furrow::sim

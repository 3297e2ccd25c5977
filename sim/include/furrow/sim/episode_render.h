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
  bool executed = true;                  ///< false: frames are the home pose (plan not run)
  bool has_object_final = false;         ///< draw where the task object ended up
  Eigen::Vector3d object_final = Eigen::Vector3d::Zero();  ///< [m]
  bool object_goal_is_target = false;    ///< also a line from object_final to the target (seeding)
};

/// Frames for an episode that was not executed (workspace, ik, degenerate): the scene's home
/// keyframe every 1/fps over `duration` [s] (at least one frame).
std::vector<StateFrame> home_frames(const ModelPtr& model, double duration, double fps);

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
  RgbImage frame(int k, const std::string& camera);

  /// The keyframes of the contact sheet (choose_keyframes over the frames).
  std::vector<int> keyframes() const;
  /// Contact sheet: a title strip, then the keyframes as half-size tiles in rows of 4, with
  /// 4 px separators. Tiles show the time and segment; the tile at a failure says so.
  RgbImage contact_sheet(const std::string& camera);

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

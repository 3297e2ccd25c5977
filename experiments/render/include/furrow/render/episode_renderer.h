#pragma once
/// \file episode_renderer.h
/// Rendered episodes on disk, the render policies of `furrow run --render`, the renders'
/// index.md, and `furrow render`.
///
/// Layout (renders_dir = results/<suite>/renders, where index.html looks):
///   <task>/<method>/<target>/frame_NNNN.png   every 1/fps of simulated time (default 10 fps),
///                                             --render-format png or both (see Sizes)
///   <task>/<method>/<target>/contact_sheet.png 8-12 keyframes incl. the segment boundaries
///   <task>/<method>/<target>/episode.mp4      --render-format mp4 or both, when ffmpeg is
///                                             installed: H.264, yuv420p, +faststart, every
///                                             frame at full size
///   <task>/<method>/<target>/render.json      what was rendered (write_render_json)
///   index.md                                  every rendered episode, by task and method,
///                                             failures first
///
/// --render-format (RenderSettings::format): png (frames and contact sheet), mp4 (contact sheet
/// and episode.mp4, no frame files), both (the default). Without ffmpeg, mp4 keeps the PNG
/// frames instead (a notice says so, once per process): frames are never lost silently.
///
/// Sizes: the frames are full size (RenderSettings width x height, 640 x 480) in the contact
/// sheet and in episode.mp4. The PNG frames (the HTML report's scrubber) are written at half
/// that size (320 x 240, each pixel the mean of a 2 x 2 block, sim::half_size) when
/// RenderSettings::frame_scale is "half" (the default): measured on the quick suite, full-size
/// lossless frames are ~4x the bytes and the paper's sample would not fit 400 MB; the full-size
/// picture of every frame is in the MP4, and the contact sheet keeps full-size detail at the
/// keyframes. frame_scale "full" keeps full-size frames.
///
/// Speed: PNG encoding (zlib level sim::kPngLevel) runs on a writer thread beside the renderer
/// (a bounded queue of kFrameQueue frames), so encoding overlaps rendering; the bytes are the
/// same as written in order (each frame is its own file). episode.mp4 is encoded by ffmpeg
/// (argv only, no shell) from the full-size raw frames, written as they are drawn into
/// `.episode.rgb` in the episode's folder (~0.9 MB a frame on disk, ~220 MB for a 24 s episode
/// at 10 fps; memory holds one frame) and removed when the MP4 is made or fails.
///
/// Camera: RenderSettings::camera forces a camera. Otherwise an episode with a collision is shown
/// from the first camera that sees its first contact point and the gripper (sim::
/// choose_contact_camera: the task's camera "front", the scene's other cameras, then free
/// cameras around the contact); any other episode from the task's camera.
///
/// Episodes that fail before execution (workspace, ik, joint-limit) are animated: the robot
/// follows the IK of the plan up to the failing sample (workspace: the first sample outside the
/// box), which is marked. Episodes without joints (degenerate, method-error) are one still
/// frame at home whose text says why.
/// <method> is the method's label with '/' as '-' ("conventional-db-9+guard"); <target> is the
/// target id, with "-seed<S>" appended for a demonstrator seed other than the default.
///
/// Threads: render_episode and render_result make their own OSMesa context on the calling
/// thread (EpisodeRenderer, about 0.1 s to set up) and destroy it before returning, so any
/// worker thread may call them at once; a caller that renders many episodes of one model on
/// one thread may pass its own EpisodeRenderer (made and used on that thread) to reuse it.
///
/// No GL: rendering failures (OSMesa missing, FURROW_GL=none, a bad camera) never throw out of
/// render_episode / render_result: RenderedEpisode::error holds the message and no_gl() says
/// whether it was the GL. A suite should warn and stop rendering (as --render none).

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/episode/episode_row.h"
#include "furrow/sim/episode_render.h"

namespace CLI {
class App;
}

namespace furrow::render {

struct RenderSettings {
  std::string quality = "fast";  ///< fast | quality (render.h)
  std::string camera = "";       ///< a camera of the scene; "" is the task's (default_camera)
  double fps = 10.0;             ///< frames per second of simulated time
  int width = 640;               ///< [px], up to the model's offwidth
  int height = 480;              ///< [px], up to the model's offheight
  std::string format = "both";   ///< png | mp4 | both (the file comment)
  std::string frame_scale = "half";  ///< half | full: the size of the PNG frames (the file comment)
};

/// The frame queue between the renderer and the PNG writer thread [frames].
inline constexpr int kFrameQueue = 4;

/// --render-format png | mp4 | both.
enum class RenderFormat { kPng, kMp4, kBoth };
/// \throws furrow::Error "--render-format 'x': expected png, mp4 or both".
RenderFormat parse_render_format(const std::string& name);

/// The camera used when RenderSettings::camera is "": "front" for every task (it shows the
/// bed, the arm and the workspace box; "side" and "top" are the other presets of the scenes).
std::string default_camera(const std::string& task);

/// One rendered episode (what index.md lists).
struct RenderedEpisode {
  int session = 2;
  std::string task, method;      ///< method: the label, e.g. "conventional-db/9+guard"
  int target_id = 0;
  std::uint64_t seed = io::kDefaultDemoSeed;
  std::string title;
  bool success = false;
  bool executed = false;         ///< false: the plan failed before execution
  bool animated = false;         ///< not executed, frames follow the plan's IK up to its failure
  std::string reason, detail;    ///< the episode's outcome (episode_runner.h)
  std::string dir;               ///< the episode's folder
  std::string contact_sheet;     ///< path of contact_sheet.png ("" if not written)
  std::string mp4;               ///< path of episode.mp4 ("" if not made)
  std::string camera;            ///< label of the camera used: "front", "free az 135 el -20 ..."
  double fps = 10.0;
  int width = 0, height = 0;     ///< of the full-size frames (contact sheet tiles at half)
  bool frames = false;           ///< frame_NNNN.png kept
  double failing_sample_t = NAN; ///< time of the marked failing sample [s], NaN if none
  std::string render_json;       ///< path of render.json ("" if not written)
  int n_frames = 0;
  std::vector<int> keyframes;    ///< frame indices on the contact sheet
  std::string gl_renderer;       ///< GL_RENDERER of the context used
  std::string error;             ///< "" if rendered, else why not (the episode is still listed)
  bool no_gl() const;            ///< the error is "offscreen rendering unavailable"
};

/// renders_dir/<task>/<method>/<target>[-seed<S>] (see the file comment).
std::string episode_dir(const std::string& renders_dir, const std::string& task, const episode::MethodSpec& spec,
                        int target_id, std::uint64_t seed = io::kDefaultDemoSeed);

/// Renders an episode result that carries frames (EpisodeRunner::record_frames before the run;
/// a result without frames, i.e. not executed, is drawn at the home pose over the plan's
/// duration) into `out_dir` (created; old frame_*.png there are removed). `demo_at_target`: the
/// demonstration at the episode's target (its tool path is drawn). `renderer`: optional, see the
/// file comment; it must be for `model`. Never throws for rendering failures (see `error`).
RenderedEpisode render_result(const episode::EpisodeResult& result, const sim::TaskSpec& task,
                              const sim::ModelPtr& model, const sim::Demonstration& demo_at_target,
                              const std::string& title, const std::string& out_dir, const RenderSettings& settings,
                              sim::EpisodeRenderer* renderer = nullptr);

/// Runs the episode again with frames recorded (runner.record_frames(fps), then run(spec,
/// target_id) for a grid target whose position equals demo_at_target.target, else run_at),
/// resets record_frames(0) and renders it as render_result. The same episode gives the same
/// files (`furrow render` calls this too). `title` "" makes one from the episode.
RenderedEpisode render_episode(episode::EpisodeRunner& runner, const sim::TaskSpec& task, const sim::ModelPtr& model,
                               const episode::MethodSpec& spec, int target_id,
                               const sim::Demonstration& demo_at_target, const std::string& title,
                               const std::string& out_dir, const RenderSettings& settings,
                               sim::EpisodeRenderer* renderer = nullptr);

/// The JSON of render.json (keys in the file comment of write_render_json).
std::string render_json(const RenderedEpisode& e);

/// Writes <e.dir>/render.json atomically (render_result does not: its caller knows the
/// episode's session and seed; the suite's renders and `furrow render` write it): {"title", "task", "method", "session", "target_id",
/// "seed", "success", "reason", "detail", "executed", "animated", "camera", "fps", "n_frames",
/// "width", "height", "frames", "keyframes", "contact_sheet", "mp4", "failing_sample_t"}; file
/// names relative to the episode folder, null for a file that was not made.
void write_render_json(const RenderedEpisode& e);

/// "digging | proposed-2+guard | target 12 (0.560, -0.300, 0.500)".
std::string episode_title(const episode::EpisodeResult& r, const episode::MethodSpec& spec);

/// Writes renders_dir/index.md (atomically): every episode grouped by task and method (in the
/// order they first appear), failures first, each with its outcome, contact sheet and folder.
void write_render_index(const std::string& renders_dir, const std::vector<RenderedEpisode>& episodes,
                        const std::string& suite_name = "");

/// --render none | failures | sample | all.
enum class RenderPolicy { kNone, kFailures, kSample, kAll };
/// \throws furrow::Error naming the bad value.
RenderPolicy parse_render_policy(const std::string& name);

/// Indices (into `rows`, which are in the suite's order) of the episodes to render:
///   none      nothing
///   failures  every failed episode, any session
///   sample    of the runs without the workspace guard (with it, if the suite has none
///             without): in session 2, for each task and method (its database size and guard
///             setting included), the first success and the
///             first failure of each reason (in suite order); every episode of session 3.
///             (Not every failure: the paper suite has ~175 failures of session 2, 44,000
///             frames at 10 fps. One of each kind shows why a method fails; furrow render
///             draws any other.)
///   all       every episode
/// Depends on the rows' order only (not on which episode finished first). Increasing.
std::vector<std::size_t> select_for_render(RenderPolicy policy, const std::vector<episode::EpisodeRow>& rows);


/// `furrow render --plan plan.csv --task T`: a plan written by `furrow plan` (t,x,y,z,qw,qx,qy,
/// qz,segment, or t,<joint names>,segment) run at `target` by episode::run_plan_file, the same
/// pipeline as `furrow episode --plan` and an external method's plan (the demonstrations of the
/// default seed), and rendered into out_dir. \throws furrow::Error on a bad file.
RenderedEpisode render_plan_file(const std::string& plan_csv, const std::string& task_name,
                                 const Eigen::Vector3d& target, int target_id, const std::string& out_dir,
                                 const RenderSettings& settings);

}  // namespace furrow::render

namespace furrow::cli {
/// `furrow render`: re-render one episode from results, or a plan file.
void add_render_command(CLI::App& app);
}  // namespace furrow::cli

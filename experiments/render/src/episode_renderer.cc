// Rendered episodes on disk: frames, contact sheet, MP4, index.md, the render policies, and
// re-rendering from results or a plan file (episode_renderer.h).
#include "furrow/render/episode_renderer.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/io/process.h"
#include "furrow/io/task_yaml.h"
#include "furrow/kinematics/ik.h"
#include "furrow/planner/error.h"
#include "furrow/planner/format.h"
#include "furrow/sim/goal_types.h"
#include "furrow/sim/model.h"
#include "furrow/sim/robot.h"

namespace furrow::render {
namespace fs = std::filesystem;
namespace {

/// x264's speed preset. Measured on a 431-frame harvesting episode at 640 x 480 (CPU time, file):
/// medium (x264's default) 2.9 s, 624 KB; veryfast 1.6 s, 597 KB; ultrafast 1.1 s, 2.0 MB.
constexpr const char* kX264Preset = "veryfast";

std::string frame_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04d.png", k);
  return buf;
}

/// Removes `path` (if not "") when it goes out of scope, whatever happened.
struct RemoveOnExit {
  std::string path;
  ~RemoveOnExit() {
    std::error_code ec;
    if (!path.empty()) fs::remove(path, ec);
  }
};

bool ffmpeg_installed() {
  static const bool installed = io::program_installed("ffmpeg");
  return installed;
}

void notice_no_ffmpeg(bool mp4_only) {
  static std::once_flag once;
  std::call_once(once, [mp4_only] {
    std::fprintf(stderr, "furrow: notice: ffmpeg is not installed: no episode.mp4 (%s)\n",
                 mp4_only ? "--render-format mp4 keeps the PNG frames instead" : "frames and contact sheets only");
  });
}

/// PNG frames written on a thread of their own while the caller renders the next ones: a
/// bounded queue (kFrameQueue) in frame order; the first error stops it and is rethrown by
/// finish(). Every frame goes to its own file, so the bytes do not depend on the timing.
class FrameWriter {
 public:
  FrameWriter(std::string dir, bool half) : dir_(std::move(dir)), half_(half), thread_([this] { loop(); }) {}
  ~FrameWriter() {
    close();
    if (thread_.joinable()) thread_.join();
  }
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void push(int k, sim::RgbImage image) {
    std::unique_lock<std::mutex> lock(mutex_);
    room_.wait(lock, [&] { return queue_.size() < static_cast<std::size_t>(kFrameQueue) || !error_.empty(); });
    if (!error_.empty()) throw Error(error_);
    queue_.emplace_back(k, std::move(image));
    ready_.notify_one();
  }
  void finish() {
    close();
    if (thread_.joinable()) thread_.join();
    if (!error_.empty()) throw Error(error_);
  }

 private:
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    ready_.notify_one();
  }
  void loop() {
    for (;;) {
      std::pair<int, sim::RgbImage> item;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [&] { return !queue_.empty() || closed_; });
        if (queue_.empty()) return;
        item = std::move(queue_.front());
        queue_.pop_front();
        room_.notify_one();
      }
      try {
        sim::write_png((fs::path(dir_) / frame_name(item.first)).string(), half_ ? sim::half_size(item.second) : item.second);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = e.what();
        queue_.clear();
        room_.notify_all();
        return;
      }
    }
  }

  std::string dir_;
  bool half_;
  std::mutex mutex_;
  std::condition_variable ready_, room_;
  std::deque<std::pair<int, sim::RgbImage>> queue_;
  bool closed_ = false;
  std::string error_;
  std::thread thread_;  // last: starts after the rest is made
};

/// The first plan sample outside the workspace box, -1 if none.
int first_outside(const Trajectory& tool, const sim::Box& box) {
  if (tool.values.cols() < 3) return -1;
  for (int k = 0; k < tool.n_samples(); ++k) {
    if (!box.contains(Eigen::Vector3d(tool.values(k, 0), tool.values(k, 1), tool.values(k, 2)))) return k;
  }
  return -1;
}

std::string sanitize(std::string label) {
  std::replace(label.begin(), label.end(), '/', '-');
  return label;
}

}  // namespace

bool RenderedEpisode::no_gl() const { return error.find("offscreen rendering unavailable") != std::string::npos; }

std::string default_camera(const std::string&) { return "front"; }

std::string episode_dir(const std::string& renders_dir, const std::string& task, const episode::MethodSpec& spec,
                        int target_id, std::uint64_t seed) {
  std::string target = std::to_string(target_id);
  if (seed != io::kDefaultDemoSeed) target += "-seed" + std::to_string(seed);
  return io::path_under(renders_dir, task + "/" + sanitize(spec.label()) + "/" + target);
}

std::string episode_title(const episode::EpisodeResult& r, const episode::MethodSpec& spec) {
  return r.task + " | " + spec.label() + " | target " + std::to_string(r.target_id) + " (" + format_fixed(r.target.x(), 3) +
         ", " + format_fixed(r.target.y(), 3) + ", " + format_fixed(r.target.z(), 3) + ")";
}

RenderFormat parse_render_format(const std::string& name) {
  if (name == "png") return RenderFormat::kPng;
  if (name == "mp4") return RenderFormat::kMp4;
  if (name == "both") return RenderFormat::kBoth;
  throw Error("--render-format '" + io::printable(name) + "': expected png, mp4 or both");
}

RenderedEpisode render_result(const episode::EpisodeResult& result, const sim::TaskSpec& task,
                              const sim::ModelPtr& model, const sim::Demonstration& demo_at_target,
                              const std::string& title, const std::string& out_dir, const RenderSettings& settings,
                              sim::EpisodeRenderer* renderer) {
  RenderedEpisode out;
  out.task = result.task;
  const episode::MethodSpec spec(result.method, result.db_size, result.workspace_guard);
  out.method = spec.label();
  out.target_id = result.target_id;
  out.title = title.empty() ? episode_title(result, spec) : title;
  out.success = result.success;
  out.reason = result.reason;
  out.detail = result.detail;
  out.dir = out_dir;
  out.camera = settings.camera.empty() ? default_camera(task.name) : settings.camera;
  out.executed = !result.execution.frames.empty();
  out.fps = settings.fps;
  out.width = settings.width;
  out.height = settings.height;
  try {
    if (!(settings.fps > 0.0)) throw Error("render: expected fps > 0, got " + std::to_string(settings.fps));
    const RenderFormat format = parse_render_format(settings.format);
    if (settings.frame_scale != "half" && settings.frame_scale != "full") {
      throw Error("render: frame scale '" + settings.frame_scale + "': expected half or full");
    }
    std::unique_ptr<sim::EpisodeRenderer> own;
    if (!renderer) {
      own = std::make_unique<sim::EpisodeRenderer>(model, settings.width, settings.height,
                                                   sim::parse_render_quality(settings.quality));
      renderer = own.get();
    }
    out.gl_renderer = renderer->renderer().gl_renderer();
    sim::EpisodeOverlay overlay;
    overlay.plan = result.plan.tool;
    overlay.segment_end = result.plan.segment_end;
    for (const sim::SegmentSpec& s : task.segments) overlay.segment_names.push_back(s.name);
    overlay.demo = demo_at_target.tool;
    overlay.target = result.target;
    overlay.workspace = task.workspace;
    overlay.collisions = result.execution.collisions;
    overlay.title = out.title;
    overlay.success = result.success;
    overlay.reason = result.reason;
    overlay.detail = result.detail;
    overlay.executed = out.executed;
    overlay.has_object_final = out.executed;
    overlay.object_final = result.execution.object_final;
    overlay.object_goal_is_target = sim::goal_object_at_target(task.goal);  // seeding: the hole
    std::vector<sim::StateFrame> frames;
    const episode::TaskPlan& plan = result.plan;
    const bool has_joints = plan.joints.rows() > 0 && plan.joints.rows() == plan.tool.n_samples() &&
                            plan.joints.cols() == sim::kRobotJoints - 2;
    if (out.executed) {
      frames = result.execution.frames;
    } else if (has_joints) {
      // the plan's IK up to its failing sample: workspace the first outside the box, ik and
      // joint-limit the sample the runner names; the whole plan if there is none
      int fail = -1;
      if (result.reason == "workspace") fail = first_outside(plan.tool, task.workspace);
      else if (result.reason == "ik" || result.reason == "joint-limit") fail = plan.ik_fail_sample;
      const int last = fail >= 0 ? fail : static_cast<int>(plan.joints.rows()) - 1;
      frames = sim::plan_frames(model, plan.tool.t, plan.joints, last, settings.fps);
      overlay.animated = out.animated = true;
      overlay.failing_sample = fail;
      if (fail >= 0) out.failing_sample_t = plan.tool.t(fail);
    } else {
      frames = sim::home_frames(model, 0.0, settings.fps);  // one still frame
      overlay.still_note = result.success ? "" : "no plan on the robot (" + result.reason + "): a still frame at home";
    }
    renderer->set_episode(overlay, frames);
    const sim::CameraView view =
        settings.camera.empty() ? renderer->choose_camera(default_camera(task.name)) : sim::CameraView(settings.camera);
    out.camera = view.label();

    fs::create_directories(out_dir);
    for (const auto& entry : fs::directory_iterator(out_dir)) {  // what an older render left
      const std::string name = entry.path().filename().string();
      if ((name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") || name == "episode.mp4" || name == ".episode.rgb" ||
          name == "render.json") {
        fs::remove(entry.path());
      }
    }
    const int n = renderer->n_frames();
    const bool want_mp4 = format != RenderFormat::kPng && n > 1;
    const bool mp4_possible = want_mp4 && ffmpeg_installed();
    if (want_mp4 && !mp4_possible) notice_no_ffmpeg(format == RenderFormat::kMp4);
    out.frames = format != RenderFormat::kMp4 || !mp4_possible;
    // the full-size rgb24 frames for ffmpeg go to a file of the episode's folder as they are drawn
    // (memory holds one frame, not the episode's hundreds of MB), removed when done
    const std::string raw_path = (fs::path(out_dir) / ".episode.rgb").string();
    const RemoveOnExit remove_raw{mp4_possible ? raw_path : ""};
    {
      std::ofstream raw;
      if (mp4_possible) {
        io::refuse_symlink(raw_path);
        raw.open(raw_path, std::ios::binary | std::ios::trunc);
        if (!raw) throw Error(raw_path + ": cannot write the frames for ffmpeg");
      }
      std::optional<FrameWriter> writer;
      if (out.frames) writer.emplace(out_dir, settings.frame_scale == "half");
      for (int k = 0; k < n; ++k) {
        sim::RgbImage image = renderer->frame(k, view);
        if (mp4_possible) raw.write(reinterpret_cast<const char*>(image.pixels.data()), std::streamsize(image.pixels.size()));
        if (writer) writer->push(k, std::move(image));
      }
      if (writer) writer->finish();
      if (mp4_possible && !raw.flush()) throw Error(raw_path + ": cannot write the frames for ffmpeg (disk full?)");
    }
    out.n_frames = n;
    out.keyframes = renderer->keyframes();
    out.contact_sheet = (fs::path(out_dir) / "contact_sheet.png").string();
    io::refuse_symlink(out.contact_sheet);
    sim::write_png(out.contact_sheet, renderer->contact_sheet(view));

    if (mp4_possible) {
      const std::string mp4 = (fs::path(out_dir) / "episode.mp4").string();
      io::refuse_symlink(mp4);
      // argv only, no shell; -nostdin: no questions
      const io::ProcessResult ff = io::run_process(
          {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
           std::to_string(settings.width) + "x" + std::to_string(settings.height), "-framerate",
           format_sig(settings.fps, 10), "-i", raw_path, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
           "-c:v", "libx264", "-preset", kX264Preset, "-movflags", "+faststart", mp4});
      if (ff.exit_code == 0) {
        out.mp4 = mp4;
      } else {
        out.error = "ffmpeg failed on " + out_dir + (ff.err.empty() ? "" : ": " + ff.err);
      }
    }
  } catch (const furrow::Error& e) {
    out.error = e.what();
  } catch (const fs::filesystem_error& e) {
    out.error = e.what();
  }
  return out;
}

std::string render_json(const RenderedEpisode& e) {
  const auto name_or_null = [](const std::string& path) {
    return path.empty() || !fs::exists(path) ? nlohmann::json(nullptr)
                                             : nlohmann::json(fs::path(path).filename().string());
  };
  nlohmann::json j;
  j["title"] = e.title;
  j["task"] = e.task;
  j["method"] = e.method;
  j["session"] = e.session;
  j["target_id"] = e.target_id;
  j["seed"] = e.seed;
  j["success"] = e.success;
  j["reason"] = e.reason;
  j["detail"] = e.detail;
  j["executed"] = e.executed;
  j["animated"] = e.animated;
  j["camera"] = e.camera;
  j["fps"] = e.fps;
  j["n_frames"] = e.n_frames;
  j["width"] = e.width;
  j["height"] = e.height;
  j["frames"] = e.frames && e.n_frames > 0;
  j["keyframes"] = e.keyframes;
  j["contact_sheet"] = name_or_null(e.contact_sheet);
  j["mp4"] = name_or_null(e.mp4);
  j["failing_sample_t"] = std::isfinite(e.failing_sample_t) ? nlohmann::json(e.failing_sample_t) : nlohmann::json(nullptr);
  return j.dump(2) + "\n";
}

void write_render_json(const RenderedEpisode& e) {
  if (e.dir.empty() || !fs::is_directory(e.dir)) return;
  io::write_file_atomically((fs::path(e.dir) / "render.json").string(), render_json(e));
}

RenderedEpisode render_episode(episode::EpisodeRunner& runner, const sim::TaskSpec& task, const sim::ModelPtr& model,
                               const episode::MethodSpec& spec, int target_id,
                               const sim::Demonstration& demo_at_target, const std::string& title,
                               const std::string& out_dir, const RenderSettings& settings,
                               sim::EpisodeRenderer* renderer) {
  episode::EpisodeResult r;
  runner.record_frames(settings.fps > 0.0 ? settings.fps : 10.0);
  try {
    const bool on_grid = target_id >= 0 && target_id < task.n_targets() &&
                         (task.target(target_id) - demo_at_target.target).norm() == 0.0;
    r = on_grid ? runner.run(spec, target_id) : runner.run_at(spec, demo_at_target.target, target_id, demo_at_target);
  } catch (...) {
    runner.record_frames(0.0);
    throw;
  }
  runner.record_frames(0.0);
  return render_result(r, task, model, demo_at_target, title.empty() ? episode_title(r, spec) : title, out_dir,
                       settings, renderer);
}

// ---------------------------------------------------------------- index.md

void write_render_index(const std::string& renders_dir, const std::vector<RenderedEpisode>& episodes,
                        const std::string& suite_name) {
  std::vector<std::string> tasks;
  std::map<std::string, std::vector<std::string>> methods;
  std::map<std::pair<std::string, std::string>, std::vector<const RenderedEpisode*>> groups;
  int failures = 0;
  for (const RenderedEpisode& e : episodes) {
    if (std::find(tasks.begin(), tasks.end(), e.task) == tasks.end()) tasks.push_back(e.task);
    std::vector<std::string>& m = methods[e.task];
    if (std::find(m.begin(), m.end(), e.method) == m.end()) m.push_back(e.method);
    groups[{e.task, e.method}].push_back(&e);
    failures += !e.success;
  }
  const auto rel = [&](const std::string& path) {
    return fs::path(path).lexically_relative(fs::path(renders_dir)).generic_string();
  };
  std::ostringstream md;
  md << "# Rendered episodes" << (suite_name.empty() ? "" : ": " + suite_name) << "\n\n"
     << episodes.size() << " episodes, " << failures << " failed. Grouped by task and method, failures first; "
     << "each contact sheet shows 8-12 keyframes, the segment boundaries among them; each episode links the frames "
     << "(PNG) and the video (MP4) that were made.\n\n"
     << "Legend: **blue** planned tool path (**red** where it leaves the white workspace box, red spheres where "
     << "it crosses out), **orange** the demonstration at that target, **yellow** the target, **red** spheres "
     << "on the robot the contacts of a collision, the small blue sphere the planned tool position at that "
     << "time. Episodes that failed before execution (workspace, ik, joint-limit) show the robot following the "
     << "IK of the plan up to the failing sample (a large red sphere); those without a plan on the robot "
     << "(degenerate, method-error) one still frame at home.\n\n";
  for (const std::string& task : tasks) {
    md << "## " << task << "\n\n";
    for (const std::string& method : methods[task]) {
      std::vector<const RenderedEpisode*> g = groups[{task, method}];
      std::stable_partition(g.begin(), g.end(), [](const RenderedEpisode* e) { return !e->success; });
      md << "### " << method << "\n\n";
      for (const RenderedEpisode* e : g) {
        md << "#### " << (e->success ? "success" : "FAILED (" + e->reason + ")") << ": target " << e->target_id
           << (e->session != 2 ? ", session " + std::to_string(e->session) : "") << "\n\n";
        if (!e->detail.empty()) md << e->detail << "\n\n";
        if (!e->error.empty()) {
          md << "Not rendered: " << e->error << "\n\n";
          continue;
        }
        const bool frames = e->frames && e->n_frames > 0 && fs::exists(fs::path(e->dir) / frame_name(0));
        const bool mp4 = !e->mp4.empty() && fs::exists(e->mp4);
        const bool sheet = !e->contact_sheet.empty() && fs::exists(e->contact_sheet);
        if (frames) md << "[frames](" << rel(e->dir) << "/) (" << e->n_frames << ")";
        else md << e->n_frames << " frames";
        if (mp4) md << " · [mp4](" << rel(e->mp4) << ")";
        md << " · camera " << e->camera;
        if (e->animated) md << " · not executed: the plan's IK";
        md << "\n\n";
        if (sheet) md << "![" << e->title << "](" << rel(e->contact_sheet) << ")\n\n";
      }
    }
  }
  fs::create_directories(renders_dir);
  io::write_file_atomically((fs::path(renders_dir) / "index.md").string(), md.str());
}

// ---------------------------------------------------------------- policies

RenderPolicy parse_render_policy(const std::string& name) {
  if (name == "none") return RenderPolicy::kNone;
  if (name == "failures") return RenderPolicy::kFailures;
  if (name == "sample") return RenderPolicy::kSample;
  if (name == "all") return RenderPolicy::kAll;
  throw Error("--render '" + name + "': expected none, failures, sample or all");
}

std::vector<std::size_t> select_for_render(RenderPolicy policy, const std::vector<episode::EpisodeRow>& rows) {
  std::vector<std::size_t> out;
  const bool unguarded =
      std::any_of(rows.begin(), rows.end(), [](const episode::EpisodeRow& r) { return !r.workspace_guard; });
  // (task, method, database size, guard, reason)
  std::set<std::tuple<std::string, std::string, int, bool, std::string>> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const episode::EpisodeRow& r = rows[i];
    bool take = false;
    switch (policy) {
      case RenderPolicy::kNone: break;
      case RenderPolicy::kFailures: take = !r.success; break;
      case RenderPolicy::kAll: take = true; break;
      case RenderPolicy::kSample:
        if (r.workspace_guard && unguarded) break;
        take = r.session == 3 ||
               (r.session == 2 && seen.insert({r.task, r.method, r.db_size, r.workspace_guard, r.reason}).second);
        break;
    }
    if (take) out.push_back(i);
  }
  return out;
}

// ---------------------------------------------------------------- furrow render --plan

RenderedEpisode render_plan_file(const std::string& plan_csv, const std::string& task_name,
                                 const Eigen::Vector3d& target, int target_id, const std::string& out_dir,
                                 const RenderSettings& settings) {
  const sim::TaskSpec task = io::load_task_by_name(task_name);
  const kinematics::Chain chain = io::load_tiago_chain();
  const sim::ModelPtr model = io::load_scene(task.scene);
  episode::EpisodeRunner runner(task, chain, io::record_task_demos(task, chain, io::kDefaultDemoSeed), model);  // a plan file uses none
  runner.record_frames(settings.fps > 0.0 ? settings.fps : 10.0);
  const sim::Demonstration truth = sim::Demonstrator(task, chain, model).record_at(target, target_id, io::kDefaultDemoSeed);
  const episode::EpisodeResult r = episode::run_plan_file(runner, plan_csv, target, target_id, truth);
  const std::string title = task.name + " | plan " + fs::path(plan_csv).filename().string() + " | target (" +
                            format_fixed(target.x(), 3) + ", " + format_fixed(target.y(), 3) + ", " + format_fixed(target.z(), 3) + ")";
  RenderedEpisode out = render_result(r, task, model, truth, title, out_dir, settings);
  out.method = r.method;
  return out;
}

}  // namespace furrow::render

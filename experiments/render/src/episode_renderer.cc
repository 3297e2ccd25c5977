// Rendered episodes on disk: frames, contact sheet, MP4, index.md, the render policies, and
// re-rendering from results or a plan file (episode_renderer.h).
#include "furrow/render/episode_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <tuple>
#include <sstream>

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

namespace furrow::render {
namespace fs = std::filesystem;
namespace {

std::string frame_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04d.png", k);
  return buf;
}

bool ffmpeg_installed() {
  static const bool installed = io::program_installed("ffmpeg");
  return installed;
}

void notice_no_ffmpeg() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::fprintf(stderr, "furrow: notice: ffmpeg is not installed: no episode.mp4 (frames and contact sheets only)\n");
  });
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
  try {
    if (!(settings.fps > 0.0)) throw Error("render: expected fps > 0, got " + std::to_string(settings.fps));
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
    const double duration = result.plan.tool.n_samples() > 1 ? result.plan.tool.duration() : 0.0;
    const std::vector<sim::StateFrame> frames =
        out.executed ? result.execution.frames : sim::home_frames(model, duration, settings.fps);
    renderer->set_episode(overlay, frames);

    fs::create_directories(out_dir);
    for (const auto& entry : fs::directory_iterator(out_dir)) {  // stale frames of an older render
      const std::string name = entry.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") fs::remove(entry.path());
    }
    for (int k = 0; k < renderer->n_frames(); ++k) {
      sim::write_png((fs::path(out_dir) / frame_name(k)).string(), renderer->frame(k, out.camera));
    }
    out.n_frames = renderer->n_frames();
    out.keyframes = renderer->keyframes();
    out.contact_sheet = (fs::path(out_dir) / "contact_sheet.png").string();
    io::refuse_symlink(out.contact_sheet);
    sim::write_png(out.contact_sheet, renderer->contact_sheet(out.camera));

    const std::string mp4 = (fs::path(out_dir) / "episode.mp4").string();
    if (settings.mp4 && out.n_frames > 1) {
      if (ffmpeg_installed()) {
        io::refuse_symlink(mp4);
        // -nostdin: no questions; argv only, no shell
        const io::ProcessResult ff = io::run_process(
            {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", std::to_string(settings.fps), "-i",
             (fs::path(out_dir) / "frame_%04d.png").string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt",
             "yuv420p", "-c:v", "libx264", mp4});
        if (ff.exit_code == 0) out.mp4 = mp4;
        else out.error = "ffmpeg failed on " + out_dir;
      } else {
        notice_no_ffmpeg();
      }
    }
  } catch (const furrow::Error& e) {
    out.error = e.what();
  } catch (const fs::filesystem_error& e) {
    out.error = e.what();
  }
  return out;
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
     << "each contact sheet shows 8-12 keyframes, the segment boundaries among them, and its folder holds every "
     << "frame.\n\n"
     << "Legend: **blue** planned tool path (**red** where it leaves the white workspace box, red spheres where "
     << "it crosses out), **orange** the demonstration at that target, **yellow** the target, **red** spheres "
     << "on the robot the contacts of a collision, the small blue sphere the planned tool position at that "
     << "time. Episodes that failed before execution (workspace, ik, degenerate) show the robot at home with "
     << "the plan.\n\n";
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
        md << "[frames](" << rel(e->dir) << "/) (" << e->n_frames << ", camera " << e->camera << ")";
        if (!e->mp4.empty()) md << " · [mp4](" << rel(e->mp4) << ")";
        md << "\n\n![" << e->title << "](" << rel(e->contact_sheet) << ")\n\n";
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
  episode::EpisodeRunner runner(task, chain, io::record_task_demos(task, chain, io::kDefaultDemoSeed), model);
  runner.record_frames(settings.fps > 0.0 ? settings.fps : 10.0);
  const sim::Demonstration truth = sim::Demonstrator(task, chain).record_at(target, target_id, io::kDefaultDemoSeed);
  const episode::EpisodeResult r = episode::run_plan_file(runner, plan_csv, target, target_id, truth);
  const std::string title = task.name + " | plan " + fs::path(plan_csv).filename().string() + " | target (" +
                            format_fixed(target.x(), 3) + ", " + format_fixed(target.y(), 3) + ", " + format_fixed(target.z(), 3) + ")";
  RenderedEpisode out = render_result(r, task, model, truth, title, out_dir, settings);
  out.method = r.method;
  return out;
}

}  // namespace furrow::render

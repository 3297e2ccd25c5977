// `furrow render`: re-render one episode of a results folder, or a plan file (episode_renderer.h).
#include <cstdio>
#include <filesystem>

#include "furrow/cli/cli.h"
#include "furrow/render/episode_renderer.h"
#include "furrow/suite/suite.h"
#include "furrow/io/task_yaml.h"
#include "furrow/planner/error.h"

namespace furrow::cli {
namespace {

struct RenderOptions {
  std::string results, plan, task, out;
  long episode = -1;
  int target_id = -1;
  std::vector<double> target;
  render::RenderSettings settings;
  bool allow_external = false;
};

void report(const render::RenderedEpisode& r) {
  if (!r.error.empty()) throw Error("render: " + r.error);
  render::write_render_json(r);
  std::printf("%s: %s%s; %d frames (camera %s), contact sheet %s%s\n", r.title.c_str(),
              r.success ? "success" : ("FAILED (" + r.reason + ")").c_str(),
              r.detail.empty() ? "" : (": " + r.detail).c_str(), r.n_frames, r.camera.c_str(),
              r.contact_sheet.c_str(), r.mp4.empty() ? "" : (", " + r.mp4).c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render one episode offscreen: frames, contact sheet (and MP4 with ffmpeg)");
  cmd->add_option("--results", o->results, "Results folder of `furrow run` (with suite.yaml and episodes.csv)");
  cmd->add_option("--episode", o->episode, "Episode id: 0-based row of episodes.csv (first row after the header = 0)");
  cmd->add_option("--plan", o->plan, "Plan CSV written by `furrow plan` (instead of --results)");
  cmd->add_option("--task", o->task, "With --plan: the task (digging, seeding, irrigation, harvesting)");
  cmd->add_option("--target-id", o->target_id, "With --plan: grid target that places the objects (default: middle)");
  cmd->add_option("--target", o->target, "With --plan: target X Y Z [m] instead of --target-id")->expected(3);
  cmd->add_option("--out", o->out,
                  "Output: with --results the renders root (default DIR/renders, where DIR/index.html looks); with --plan the episode "
                  "folder (default renders/plan/<plan name>)");
  cmd->add_flag("--allow-external", o->allow_external, "With --results: run the program of an external method's row");
  cmd->add_option("--camera", o->settings.camera,
                  "Camera of the scene: front, side, top, back (default: front, or one that sees a collision)");
  cmd->add_option("--render-format", o->settings.format,
                  "png (frames) | mp4 (episode.mp4, no frame files) | both; contact sheet always")
      ->capture_default_str();
  cmd->add_option("--fps", o->settings.fps, "Frames per second of simulated time")->capture_default_str();
  cmd->add_option("--render-quality", o->settings.quality, "fast | quality")->capture_default_str();
  cmd->add_option("--width", o->settings.width, "Width [px] (at most the model's offwidth, 640)")->capture_default_str();
  cmd->add_option("--height", o->settings.height, "Height [px] (at most offheight, 480)")->capture_default_str();
  cmd->callback([o] {
    sim::parse_render_quality(o->settings.quality);  // bad values are input errors, before any work
    render::parse_render_format(o->settings.format);
    episode::allow_external_methods(o->allow_external);
    if (!(o->settings.fps > 0.0)) throw Error("--fps: expected a positive number");
    if (!o->results.empty() == !o->plan.empty()) throw Error("render: give either --results DIR --episode ID or --plan FILE --task T");
    if (!o->results.empty()) {
      if (o->episode < 0) throw Error("render: --results needs --episode ID (a 0-based row of episodes.csv)");
      report(suite::render_results_row(o->results, o->episode, o->out, o->settings));
      return;
    }
    if (o->task.empty()) throw Error("render: --plan needs --task");
    const sim::TaskSpec task = io::load_task_by_name(o->task);
    if (o->target_id >= 0 && !o->target.empty()) throw Error("render: give --target-id or --target, not both");
    int id = o->target_id >= 0 ? o->target_id : task.middle_target;
    if (id >= task.n_targets()) {
      throw Error("--target-id " + std::to_string(id) + " outside 0.." + std::to_string(task.n_targets() - 1));
    }
    Eigen::Vector3d target = task.target(id);
    if (!o->target.empty()) {
      target = Eigen::Vector3d(o->target[0], o->target[1], o->target[2]);
      if (!target.allFinite()) throw Error("--target: expected three finite numbers");
      id = -1;
    }
    const std::string out = o->out.empty()
        ? (std::filesystem::path("renders") / "plan" / std::filesystem::path(o->plan).stem()).string() : o->out;
    report(render::render_plan_file(o->plan, o->task, target, id, out, o->settings));
  });
}

}  // namespace furrow::cli

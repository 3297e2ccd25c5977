// Rendered episodes on disk (furrow/render/episode_renderer.h): a failed episode gets its frames and
// contact sheet, an unexecuted one is animated along its plan up to the failing sample (one
// without joints is a still frame), `furrow render` gives the suite's bytes, episode.mp4 holds
// every frame (ffprobe), --render-format mp4 keeps no frame files, render.json names what
// exists, a collision is shown from a camera that sees it, the render policies choose by suite
// order, index.md lists failures first and links only what exists, and without GL rendering
// reports an error instead of throwing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "furrow/io/process.h"

#include "furrow/io/csv.h"
#include "furrow/io/demos.h"
#include "furrow/render/episode_renderer.h"
#include "furrow/suite/suite.h"
#include "furrow/io/task_yaml.h"
#include "furrow/sim/model.h"
#include "furrow/sim/render.h"
#include "test_util.h"

namespace furrow::render {
namespace {

namespace fs = std::filesystem;
using furrow::testing::read_file;
using furrow::testing::run_furrow;
using furrow::testing::ScratchDir;

constexpr double kMinVariance = 100.0;  // [(8-bit grey level)^2]: a blank image has 0
constexpr double kFps = 2.0;            // [frames/s of simulated time]: few frames, fast tests
// two frames of a moving robot differ: variance of the grey difference image
constexpr double kMinChangeVariance = 1.0;  // [(8-bit grey level)^2]; identical frames give 0

/// Variance of the grey level of a - b (offset by 128): 0 when the images are the same.
double change_variance(const sim::RgbImage& a, const sim::RgbImage& b) {
  sim::RgbImage d = a;
  for (std::size_t i = 0; i < d.pixels.size() && i < b.pixels.size(); ++i) {
    d.pixels[i] = static_cast<std::uint8_t>(std::clamp(128 + a.pixels[i] - b.pixels[i], 0, 255));
  }
  return sim::grey_variance(d);
}

std::string frame_file(const std::string& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%04d.png", k);
  return dir + name;
}

bool have_ffmpeg() { return io::program_installed("ffmpeg") && io::program_installed("ffprobe"); }

RenderSettings small() {
  RenderSettings s;
  s.fps = kFps;
  s.width = 320;
  s.height = 240;
  return s;
}

/// seeding, conventional-1 at the first target where it is executed and fails.
struct Seeding {
  sim::TaskSpec task = io::load_task_by_name("seeding");
  kinematics::Chain chain = io::load_tiago_chain();
  std::vector<sim::Demonstration> demos = io::record_task_demos(task, chain, io::kDefaultDemoSeed);
  sim::ModelPtr model = sim::load_model(task.scene);
  episode::MethodSpec spec;
  int target = -1;         ///< -1: conventional-1 never fails after execution
  std::string reason;      ///< its failure
  Seeding() {
    spec.method = "conventional-1";
    episode::EpisodeRunner runner(task, chain, demos, model);
    for (int id = 0; id < task.n_targets() && target < 0; ++id) {
      const episode::EpisodeResult r = runner.run(spec, id);
      if (!r.success && std::isfinite(r.max_joint_speed_ratio)) {  // executed, and failed
        target = id;
        reason = r.reason;
      }
    }
  }
};

int count_frames(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind("frame_", 0) == 0;
  return n;
}

TEST(RenderEpisodeTest, FailedEpisodeGetsItsFramesAndContactSheet) {
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  ASSERT_GE(s.target, 0) << "conventional-1 fails no executed seeding episode";
  const std::string out = episode_dir(dir.file("renders"), "seeding", s.spec, s.target);
  const RenderedEpisode r = render_episode(runner, s.task, s.model, s.spec, s.target, s.demos[size_t(s.target)], "", out, small());
  ASSERT_EQ(r.error, "");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, s.reason);
  EXPECT_TRUE(r.executed);
  EXPECT_EQ(r.dir, dir.file("renders") + "/seeding/conventional-1/" + std::to_string(s.target));
  EXPECT_EQ(count_frames(out), r.n_frames);
  EXPECT_GT(r.n_frames, 10);  // a ~26 s episode at 2 fps
  for (int k : {0, r.n_frames / 2, r.n_frames - 1}) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04d.png", k);
    const sim::RgbImage im = sim::read_png(out + name);
    EXPECT_EQ(im.width, 160);  // the PNG frames are half size (frame_scale "half")
    EXPECT_EQ(im.height, 120);
    EXPECT_GT(sim::grey_variance(im), kMinVariance) << name;
  }
  // the robot moves: the first and a middle frame differ
  EXPECT_GT(change_variance(sim::read_png(frame_file(out, 0)), sim::read_png(frame_file(out, r.n_frames / 2))),
            kMinChangeVariance);
  const sim::RgbImage sheet = sim::read_png(r.contact_sheet);
  EXPECT_GT(sim::grey_variance(sheet), kMinVariance);
  EXPECT_GE(static_cast<int>(r.keyframes.size()), sim::kMinKeyframes);
  EXPECT_LE(static_cast<int>(r.keyframes.size()), sim::kMaxKeyframes);
  EXPECT_FALSE(r.gl_renderer.empty());
  // the runner records no frames afterwards
  EXPECT_TRUE(runner.run(s.spec, 0).execution.frames.empty());
}

TEST(RenderEpisodeTest, UnexecutedEpisodeIsAnimatedAlongItsPlanUpToTheFailingSample) {
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  episode::EpisodeResult r;
  r.task = "seeding";
  r.method = "proposed-2";
  r.target_id = 4;
  r.target = s.task.target(4);
  r.plan = runner.plan(s.spec, r.target);
  ASSERT_EQ(r.plan.joints.rows(), r.plan.tool.n_samples());
  const int fail = static_cast<int>(r.plan.joints.rows() * 2 / 3);  // made up for the test
  r.plan.ik_fail_sample = fail;
  r.reason = "ik";
  r.detail = "made up for the test";
  const RenderedEpisode out = render_result(r, s.task, s.model, s.demos[4], "", dir.file("ep"), small());
  ASSERT_EQ(out.error, "");
  EXPECT_FALSE(out.executed);
  EXPECT_TRUE(out.animated);
  EXPECT_DOUBLE_EQ(out.failing_sample_t, r.plan.tool.t(fail));
  // every 1/fps up to the failing sample, and the failing moment itself
  const double span = r.plan.tool.t(fail) - r.plan.tool.t(0);
  const int on_grid = static_cast<int>(std::floor(span * kFps + 1e-9)) + 1;
  const bool extra = (on_grid - 1) / kFps < span - 1e-9;
  EXPECT_EQ(out.n_frames, on_grid + (extra ? 1 : 0));
  EXPECT_EQ(count_frames(dir.file("ep")), out.n_frames);
  // the robot follows the plan: the first, a middle and the last frame differ
  const sim::RgbImage first = sim::read_png(frame_file(dir.file("ep"), 0));
  const sim::RgbImage middle = sim::read_png(frame_file(dir.file("ep"), out.n_frames / 2));
  const sim::RgbImage last = sim::read_png(frame_file(dir.file("ep"), out.n_frames - 1));
  EXPECT_GT(change_variance(first, middle), kMinChangeVariance);
  EXPECT_GT(change_variance(middle, last), kMinChangeVariance);
  EXPECT_TRUE(fs::exists(dir.file("ep/contact_sheet.png")));

  // a workspace failure: up to the first sample outside the box (here the plan as it is)
  r.reason = "workspace";
  const RenderedEpisode ws = render_result(r, s.task, s.model, s.demos[4], "", dir.file("ws"), small());
  ASSERT_EQ(ws.error, "");
  EXPECT_TRUE(ws.animated);
  EXPECT_GE(ws.n_frames, 2);
}

TEST(RenderEpisodeTest, EpisodeWithoutJointsIsOneStillFrameThatSaysWhy) {
  ScratchDir dir;
  Seeding s;
  episode::EpisodeResult r;
  r.task = "seeding";
  r.method = "conventional-1";
  r.target_id = 4;
  r.target = s.task.target(4);
  r.reason = "degenerate";
  r.detail = "made up for the test";
  const RenderedEpisode out = render_result(r, s.task, s.model, s.demos[4], "", dir.file("ep"), small());
  ASSERT_EQ(out.error, "");
  EXPECT_FALSE(out.executed);
  EXPECT_FALSE(out.animated);
  EXPECT_EQ(out.n_frames, 1);
  EXPECT_EQ(out.mp4, "") << "one frame makes no video";
  EXPECT_TRUE(std::isnan(out.failing_sample_t));
}

TEST(RenderEpisodeTest, Mp4HoldsEveryFrameAtTheFrameRate) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg or ffprobe is not installed";
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  RenderSettings settings = small();
  settings.format = "both";
  const RenderedEpisode r =
      render_episode(runner, s.task, s.model, s.spec, 0, s.demos[0], "", dir.file("ep"), settings);
  if (r.no_gl()) GTEST_SKIP() << r.error;
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.mp4, dir.file("ep") + "/episode.mp4");
  EXPECT_EQ(count_frames(dir.file("ep")), r.n_frames);
  const io::ProcessResult p = io::run_process({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                               "-show_entries", "stream=nb_read_frames,width,height,duration,pix_fmt",
                                               "-of", "default=noprint_wrappers=1", r.mp4});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  std::map<std::string, std::string> kv;
  for (const std::string& line : io::split(p.out, '\n')) {
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  EXPECT_EQ(kv["nb_read_frames"], std::to_string(r.n_frames)) << p.out;
  EXPECT_EQ(kv["width"], "320");
  EXPECT_EQ(kv["height"], "240");
  EXPECT_EQ(kv["pix_fmt"], "yuv420p");
  const double frame_s = 1.0 / kFps;  // tolerance: one frame
  EXPECT_NEAR(std::stod(kv["duration"]), r.n_frames / kFps, frame_s) << p.out;

  // the same episode again gives the same bytes (frames and video)
  const RenderedEpisode again =
      render_episode(runner, s.task, s.model, s.spec, 0, s.demos[0], "", dir.file("again"), settings);
  ASSERT_EQ(again.error, "");
  EXPECT_EQ(read_file(frame_file(dir.file("ep"), r.n_frames / 2)), read_file(frame_file(dir.file("again"), r.n_frames / 2)));
  EXPECT_EQ(read_file(r.mp4), read_file(again.mp4));
}

TEST(RenderEpisodeTest, Mp4FormatKeepsNoFrameFilesAndRenderJsonNamesWhatExists) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg or ffprobe is not installed";
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  RenderSettings settings = small();
  settings.format = "both";
  RenderedEpisode first = render_episode(runner, s.task, s.model, s.spec, 0, s.demos[0], "", dir.file("ep"), settings);
  ASSERT_EQ(first.error, "");
  ASSERT_GT(count_frames(dir.file("ep")), 0);
  settings.format = "mp4";  // over the same folder: the old frames go
  RenderedEpisode r = render_episode(runner, s.task, s.model, s.spec, 0, s.demos[0], "", dir.file("ep"), settings);
  if (r.no_gl()) GTEST_SKIP() << r.error;
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(count_frames(dir.file("ep")), 0);
  EXPECT_FALSE(r.frames);
  EXPECT_TRUE(fs::exists(dir.file("ep/episode.mp4")));
  EXPECT_TRUE(fs::exists(dir.file("ep/contact_sheet.png")));
  r.session = 2;
  r.seed = 7;
  write_render_json(r);
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("ep/render.json")));
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"title", "task", "method", "session", "target_id", "seed", "success", "reason",
                                         "detail", "executed", "animated", "camera", "fps", "n_frames", "width",
                                         "height", "frames", "keyframes", "contact_sheet", "mp4",
                                         "failing_sample_t"}));
  EXPECT_EQ(j["frames"], false);
  EXPECT_EQ(j["mp4"], "episode.mp4");
  EXPECT_EQ(j["contact_sheet"], "contact_sheet.png");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["n_frames"], r.n_frames);
  EXPECT_EQ(j["width"], 320);
  EXPECT_EQ(j["keyframes"].size(), r.keyframes.size());
  EXPECT_EQ(j["failing_sample_t"].is_null(), std::isnan(r.failing_sample_t));

  settings.format = "png";  // and back: no video left behind
  r = render_episode(runner, s.task, s.model, s.spec, 0, s.demos[0], "", dir.file("ep"), settings);
  ASSERT_EQ(r.error, "");
  EXPECT_FALSE(fs::exists(dir.file("ep/episode.mp4")));
  write_render_json(r);
  EXPECT_TRUE(nlohmann::json::parse(read_file(dir.file("ep/render.json")))["mp4"].is_null());
  write_render_index(dir.file("renders"), {r}, "test");
  EXPECT_EQ(read_file(dir.file("renders/index.md")).find("episode.mp4"), std::string::npos);
}

TEST(RenderEpisodeTest, BadRenderFormatIsAnInputError) {
  EXPECT_THROW(parse_render_format("gif"), furrow::Error);
  EXPECT_EQ(parse_render_format("mp4"), RenderFormat::kMp4);
  for (const std::string cmd : {"run quick --render sample --render-format gif --out /nonexistent/x",
                                "render --plan x.csv --task digging --render-format gif"}) {
    const auto res = run_furrow(cmd);
    EXPECT_EQ(res.exit_code, 2) << cmd << "\n" << res.output;
    EXPECT_NE(res.output.find("--render-format 'gif'"), std::string::npos) << res.output;
  }
}

/// A collision of the quick suite: digging, proposed-2 at target 0 of its grid (the arm hits the
/// bed), run with frames.
TEST(RenderCameraTest, CollisionIsShownFromACameraThatSeesTheContactAndTheGripper) {
  const suite::SuiteSpec quick = suite::load_suite("quick");
  const sim::TaskSpec task = suite::suite_task("digging", quick);
  const kinematics::Chain chain = io::load_tiago_chain();
  const std::vector<sim::Demonstration> demos = io::record_task_demos(task, chain, io::kDefaultDemoSeed);
  const sim::ModelPtr model = sim::load_model(task.scene);
  episode::EpisodeRunner runner(task, chain, demos, model);
  episode::MethodSpec spec;
  spec.method = "proposed-2";
  runner.record_frames(kFps);
  const episode::EpisodeResult r = runner.run(spec, 0);
  runner.record_frames(0.0);
  ASSERT_EQ(r.reason, "collision") << r.detail;
  std::unique_ptr<sim::EpisodeRenderer> renderer;
  try {
    renderer = std::make_unique<sim::EpisodeRenderer>(model, 320, 240, sim::RenderQuality::kFast);
  } catch (const furrow::Error& e) {
    GTEST_SKIP() << e.what();
  }
  sim::EpisodeOverlay overlay;
  overlay.collisions = r.execution.collisions;
  overlay.workspace = task.workspace;
  renderer->set_episode(overlay, r.execution.frames);
  const sim::EpisodeRenderer::Contact c = renderer->first_contact();
  ASSERT_TRUE(c.found);
  const sim::CameraView view = renderer->choose_camera("front");
  // the check, from outside the renderer, at the contact's state
  sim::DataPtr d = sim::make_data(model);
  std::copy(c.state.qpos.begin(), c.state.qpos.end(), d->qpos);
  mj_forward(model.get(), d.get());
  std::vector<int> allowed = sim::gripper_bodies(model);
  allowed.push_back(model->geom_bodyid[c.geom1]);
  allowed.push_back(model->geom_bodyid[c.geom2]);
  EXPECT_TRUE(sim::clear_sight(model, d.get(), view, c.at, allowed)) << view.label();
  const int gripper = mj_name2id(model.get(), mjOBJ_BODY, "gripper_link");
  ASSERT_GE(gripper, 0);
  const Eigen::Vector3d g(d->xpos[3 * gripper], d->xpos[3 * gripper + 1], d->xpos[3 * gripper + 2]);
  EXPECT_TRUE(sim::clear_sight(model, d.get(), view, g, allowed)) << view.label();
  // the rule's order: the first clear candidate
  for (const sim::CameraView& v : sim::camera_candidates(model, c.at, "front")) {
    if (v.label() == view.label()) break;
    EXPECT_FALSE(sim::clear_sight(model, d.get(), v, c.at, allowed) && sim::clear_sight(model, d.get(), v, g, allowed))
        << v.label() << " is clear and comes before " << view.label();
  }
  // the frames from that camera change over the episode
  const sim::RgbImage a = renderer->frame(0, view);
  const sim::RgbImage b = renderer->frame(renderer->n_frames() / 2, view);
  EXPECT_GT(change_variance(a, b), kMinChangeVariance);
}

/// dir/results: the quick suite and two rows; ID 1 is seeding, conventional-1 at target 0.
void write_results(const ScratchDir& dir) {
  fs::create_directories(dir.file("results"));
  fs::copy_file(std::string(FURROW_MODEL_DIR) + "/suites/quick.yaml", dir.file("results/suite.yaml"));
  const std::vector<std::string> header = io::split(episode::csv_header(), ',');
  const auto row = [&](const std::string& task, const std::string& method, int target) {
    std::string line;
    for (const std::string& c : header) {
      std::string v = "0";
      if (c == "session") v = "2";
      if (c == "task") v = task;
      if (c == "method") v = method;
      if (c == "demo_seed") v = "1";
      if (c == "target_id") v = std::to_string(target);
      if (c == "reason") v = "";
      line += (line.empty() ? "" : ",") + v;
    }
    return line + "\n";
  };
  dir.write("results/episodes.csv", episode::csv_header() + "\n" + row("digging", "proposed-2", 12) +
                                        row("seeding", "conventional-1", 0));
}

TEST(RenderEpisodeTest, FurrowRenderGivesTheSameBytesAsTheSuite) {
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  const RenderedEpisode suite_side =
      render_episode(runner, s.task, s.model, s.spec, 0, s.demos[0], "", dir.file("a/seeding/conventional-1/0"), small());
  ASSERT_EQ(suite_side.error, "");
  write_results(dir);
  const auto res = run_furrow("render --results " + dir.file("results") + " --episode 1 --out " + dir.file("b") +
                              " --fps 2 --width 320 --height 240");
  ASSERT_EQ(res.exit_code, 0) << res.output;
  const std::string b = dir.file("b/seeding/conventional-1/0");
  ASSERT_EQ(count_frames(b), suite_side.n_frames);
  for (int k = 0; k < suite_side.n_frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04d.png", k);
    EXPECT_EQ(read_file(suite_side.dir + name), read_file(b + name)) << name;
  }
  EXPECT_EQ(read_file(suite_side.contact_sheet), read_file(b + "/contact_sheet.png"));
  // furrow render writes render.json (the suite's renders do too)
  const nlohmann::json j = nlohmann::json::parse(read_file(b + "/render.json"));
  EXPECT_EQ(j["n_frames"].get<int>(), suite_side.n_frames);
  EXPECT_EQ(j["camera"], suite_side.camera);

  const auto bad = run_furrow("render --results " + dir.file("results") + " --episode 7");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("no episode 7"), std::string::npos) << bad.output;
}

TEST(RenderEpisodeTest, WithoutFfmpegTheMp4FormatKeepsTheFramesAndSaysSo) {
  ScratchDir dir;
  write_results(dir);
  // no ffmpeg on this PATH
  const auto res = furrow::testing::run_command("PATH=/nonexistent " + std::string(FURROW_BIN) + " render --results " +
                                                dir.file("results") + " --episode 1 --out " + dir.file("b") +
                                                " --fps 2 --width 320 --height 240 --render-format mp4");
  ASSERT_EQ(res.exit_code, 0) << res.output;
  EXPECT_NE(res.output.find("ffmpeg is not installed"), std::string::npos) << res.output;
  EXPECT_NE(res.output.find("keeps the PNG frames"), std::string::npos) << res.output;
  const std::string b = dir.file("b/seeding/conventional-1/0");
  EXPECT_GT(count_frames(b), 1);
  EXPECT_FALSE(fs::exists(b + "/episode.mp4"));
  const nlohmann::json j = nlohmann::json::parse(read_file(b + "/render.json"));
  EXPECT_EQ(j["frames"], true);
  EXPECT_TRUE(j["mp4"].is_null());
  EXPECT_EQ(j["n_frames"].get<int>(), count_frames(b));
}

TEST(RenderEpisodeTest, WithoutGlRenderingReportsAnErrorAndDoesNotThrow) {
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  ::setenv("FURROW_GL", "none", 1);
  RenderedEpisode r;
  ASSERT_GE(s.target, 0) << "conventional-1 fails no executed seeding episode";
  EXPECT_NO_THROW(r = render_episode(runner, s.task, s.model, s.spec, s.target, s.demos[size_t(s.target)], "", dir.file("ep"), small()));
  ::unsetenv("FURROW_GL");
  EXPECT_TRUE(r.no_gl()) << r.error;
  EXPECT_EQ(r.reason, s.reason) << "the outcome is kept";
  EXPECT_EQ(r.n_frames, 0);
  write_render_index(dir.file("renders"), {r}, "test");
  EXPECT_NE(read_file(dir.file("renders/index.md")).find("Not rendered: "), std::string::npos);
}

episode::EpisodeRow policy_row(int session, const std::string& task, const std::string& method, int db_size,
                               bool success, const std::string& reason, bool guard = false) {
  episode::EpisodeRow r;
  r.session = session;
  r.task = task;
  r.method = method;
  r.db_size = db_size;
  r.success = success;
  r.reason = reason;
  r.workspace_guard = guard;
  return r;
}

TEST(RenderPolicyTest, SelectionFollowsSuiteOrder) {
  const std::vector<episode::EpisodeRow> rows = {
      policy_row(1, "digging", "conventional-db", 3, false, "collision"),  // 0: session 1 failure
      policy_row(2, "digging", "proposed-2", 0, true, ""),                 // 1: first success of digging/proposed-2
      policy_row(2, "digging", "proposed-2", 0, false, "collision"),       // 2: first collision
      policy_row(2, "digging", "proposed-2", 0, true, ""),                 // 3: second success
      policy_row(2, "digging", "proposed-2", 0, false, "collision"),       // 4: second collision
      policy_row(2, "digging", "proposed-2", 0, false, "goal"),            // 5: first goal failure
      policy_row(2, "seeding", "proposed-2", 0, true, ""),                 // 6: first success of seeding/proposed-2
      policy_row(2, "digging", "proposed-2", 0, false, "goal", true),      // 7: guarded: not sampled
      policy_row(3, "harvesting", "proposed-2", 0, true, ""),              // 8: session 3
      policy_row(2, "digging", "interp-n", 4, true, ""),                   // 9: interp-n/4's first success
      policy_row(2, "digging", "interp-n", 9, true, ""),                   // 10: another method: interp-n/9
  };
  EXPECT_EQ(select_for_render(RenderPolicy::kNone, rows), (std::vector<std::size_t>{}));
  EXPECT_EQ(select_for_render(RenderPolicy::kFailures, rows), (std::vector<std::size_t>{0, 2, 4, 5, 7}));
  EXPECT_EQ(select_for_render(RenderPolicy::kSample, rows), (std::vector<std::size_t>{1, 2, 5, 6, 8, 9, 10}));
  EXPECT_EQ(select_for_render(RenderPolicy::kAll, rows).size(), rows.size());
  // a suite run with the guard only samples its guarded runs
  const std::vector<episode::EpisodeRow> guarded = {policy_row(2, "digging", "proposed-2", 0, false, "goal", true)};
  EXPECT_EQ(select_for_render(RenderPolicy::kSample, guarded), (std::vector<std::size_t>{0}));
  EXPECT_EQ(parse_render_policy("sample"), RenderPolicy::kSample);
  EXPECT_THROW(parse_render_policy("some"), furrow::Error);
}

TEST(RenderIndexTest, GroupsByTaskAndMethodWithFailuresFirst) {
  ScratchDir dir;
  const auto ep = [&](const std::string& task, const std::string& method, int target, bool ok) {
    RenderedEpisode e;
    e.task = task;
    e.method = method;
    e.target_id = target;
    e.success = ok;
    e.reason = ok ? "" : "collision";
    e.dir = dir.file("renders/" + task + "/" + method + "/" + std::to_string(target));
    e.contact_sheet = e.dir + "/contact_sheet.png";
    e.camera = "front";
    fs::create_directories(e.dir);
    std::ofstream(e.contact_sheet) << "png";
    return e;
  };
  write_render_index(dir.file("renders"),
                     {ep("digging", "proposed-2", 0, true), ep("digging", "proposed-2", 3, false),
                      ep("seeding", "proposed-2", 1, false), ep("digging", "conventional-1", 5, false)},
                     "paper");
  const std::string md = read_file(dir.file("renders/index.md"));
  const auto at = [&](const std::string& s) {
    const std::size_t p = md.find(s);
    EXPECT_NE(p, std::string::npos) << s << "\n" << md;
    return p;
  };
  EXPECT_LT(at("## digging"), at("## seeding"));
  EXPECT_LT(at("FAILED (collision): target 3"), at("success: target 0"));
  EXPECT_LT(at("success: target 0"), at("### conventional-1"));
  EXPECT_NE(md.find("](digging/proposed-2/3/contact_sheet.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("4 episodes, 3 failed"), std::string::npos) << md;
  // only files that exist: no frames, no video here
  EXPECT_EQ(md.find("[frames]"), std::string::npos) << md;
  EXPECT_EQ(md.find("[mp4]"), std::string::npos) << md;
}

}  // namespace
}  // namespace furrow::render

// Rendered episodes on disk (furrow/render/episode_renderer.h): a failed episode gets its frames and
// contact sheet, an unexecuted one is drawn at home with its plan, `furrow render` gives the
// suite's bytes, the render policies choose by suite order, index.md lists failures first, and
// without GL rendering reports an error instead of throwing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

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
    EXPECT_EQ(im.width, 320);
    EXPECT_EQ(im.height, 240);
    EXPECT_GT(sim::grey_variance(im), kMinVariance) << name;
  }
  const sim::RgbImage sheet = sim::read_png(r.contact_sheet);
  EXPECT_GT(sim::grey_variance(sheet), kMinVariance);
  EXPECT_GE(static_cast<int>(r.keyframes.size()), sim::kMinKeyframes);
  EXPECT_LE(static_cast<int>(r.keyframes.size()), sim::kMaxKeyframes);
  EXPECT_FALSE(r.gl_renderer.empty());
  // the runner records no frames afterwards
  EXPECT_TRUE(runner.run(s.spec, 0).execution.frames.empty());
}

TEST(RenderEpisodeTest, UnexecutedEpisodeIsDrawnAtHomeOverThePlansDuration) {
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  episode::EpisodeResult r;
  r.task = "seeding";
  r.method = "proposed-2";
  r.target_id = 4;
  r.target = s.task.target(4);
  r.plan = runner.plan(s.spec, r.target);
  r.reason = "workspace";
  r.detail = "made up for the test";
  const RenderedEpisode out = render_result(r, s.task, s.model, s.demos[4], "", dir.file("ep"), small());
  ASSERT_EQ(out.error, "");
  EXPECT_FALSE(out.executed);
  EXPECT_EQ(out.n_frames, static_cast<int>(std::floor(r.plan.tool.duration() * kFps + 1e-9)) + 1);
  EXPECT_EQ(count_frames(dir.file("ep")), out.n_frames);
  // the robot stands still, the planned-tool marker moves: successive frames differ
  EXPECT_NE(read_file(dir.file("ep/frame_0000.png")), read_file(dir.file("ep/frame_0004.png")));
  EXPECT_TRUE(fs::exists(dir.file("ep/contact_sheet.png")));
}

TEST(RenderEpisodeTest, FurrowRenderGivesTheSameBytesAsTheSuite) {
  ScratchDir dir;
  Seeding s;
  episode::EpisodeRunner runner(s.task, s.chain, s.demos, s.model);
  const RenderedEpisode suite_side =
      render_episode(runner, s.task, s.model, s.spec, 0, s.demos[0], "", dir.file("a/seeding/conventional-1/0"), small());
  ASSERT_EQ(suite_side.error, "");

  // a results folder with the suite and one row (ID 1: the second row)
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

  const auto bad = run_furrow("render --results " + dir.file("results") + " --episode 7");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("no episode 7"), std::string::npos) << bad.output;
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
}

}  // namespace
}  // namespace furrow::render

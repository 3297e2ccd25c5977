// Episode rendering (sim/episode_render.h, sim/render.h): frames decode at the requested size
// and are not blank, move when the robot moves, are deterministic, match a stored reference,
// render correctly from two threads at once, and fail clearly without GL.
#include <furrow/sim/episode_render.h>
#include <furrow/sim/model.h>
#include <furrow/sim/render.h>
#include <furrow/sim/robot.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

namespace furrow::sim {
namespace {

const std::string kModelDir = FURROW_MODEL_DIR;
const std::string kTestData = FURROW_TESTDATA_DIR;
const std::string kReference = kTestData + "/sim/render_digging_home_front_160x120.png";

constexpr int kWidth = 320;   // [px]
constexpr int kHeight = 240;  // [px]
constexpr int kFrames = 12;
// a blank image has variance 0; a readable scene has several 100 grey levels^2
constexpr double kMinVariance = 100.0;  // [(8-bit level)^2]
// the arm moving by 0.04 rad per frame changes at least this share of the pixels
constexpr double kMinMovingShare = 0.002;
// stored reference: mean |difference| per channel, and share of pixels off by more than 32
constexpr double kReferenceMeanTol = 2.0;     // [8-bit levels]
constexpr double kReferenceOutlierTol = 0.01; // [-]
constexpr int kOutlierLevel = 32;             // [8-bit levels]

struct Scene {
  ModelPtr model;
  std::vector<double> home;
};

Scene digging() {
  Scene s{load_model(kModelDir + "/scenes/digging.xml"), {}};
  DataPtr d = make_data(s.model);
  reset_to_keyframe(s.model, d.get(), "home");
  s.home.assign(d->qpos, d->qpos + s.model->nq);
  return s;
}

/// arm_1 (qpos 1) sweeping by 0.04 rad per frame from home
std::vector<StateFrame> sweep(const Scene& s) {
  std::vector<StateFrame> frames;
  for (int k = 0; k < kFrames; ++k) {
    StateFrame f{0.1 * k, s.home};
    f.qpos[1] += 0.04 * k;
    frames.push_back(f);
  }
  return frames;
}

/// A plan that leaves the digging box (x max 0.85) through its +x face, and a demo below it.
EpisodeOverlay overlay_leaving_box() {
  EpisodeOverlay o;
  const int n = 50;
  o.plan.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  o.plan.t.resize(n);
  o.plan.values.resize(n, 7);
  o.demo = o.plan;
  for (int k = 0; k < n; ++k) {
    const double w = k / (n - 1.0);
    o.plan.t(k) = o.demo.t(k) = 0.1 * k * kFrames / n;
    o.plan.values.row(k) << 0.45 + 0.5 * w, -0.3, 0.8, 1, 0, 0, 0;
    o.demo.values.row(k) << 0.45 + 0.3 * w, -0.3, 0.7, 1, 0, 0, 0;
  }
  o.segment_end = {n / 2, n - 1};
  o.segment_names = {"reach", "dig"};
  o.target = Eigen::Vector3d(0.56, -0.30, 0.50);
  o.workspace.min = Eigen::Vector3d(-0.10, -0.80, 0.35);
  o.workspace.max = Eigen::Vector3d(0.85, 0.25, 1.10);
  o.title = "digging | test | target 12";
  o.reason = "workspace";
  o.detail = "the plan leaves the workspace box by 0.100 m";
  return o;
}

double share_different(const RgbImage& a, const RgbImage& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < a.pixels.size(); i += 3) {
    n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
  }
  return static_cast<double>(n) / (static_cast<double>(a.pixels.size()) / 3.0);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(EpisodeRenderTest, FramePngDecodesHasTheSizeAndIsNotBlank) {
  const Scene s = digging();
  EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
  r.set_episode(overlay_leaving_box(), sweep(s));
  ASSERT_EQ(r.n_frames(), kFrames);
  const std::string png = ::testing::TempDir() + "furrow_episode_frame.png";
  write_png(png, r.frame(3, "front"));
  const RgbImage image = read_png(png);
  EXPECT_EQ(image.width, kWidth);
  EXPECT_EQ(image.height, kHeight);
  ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
  EXPECT_GT(grey_variance(image), kMinVariance);
}

TEST(EpisodeRenderTest, SuccessiveFramesOfAMovingEpisodeDiffer) {
  const Scene s = digging();
  EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
  r.set_episode(overlay_leaving_box(), sweep(s));
  RgbImage previous = r.frame(0, "front");
  for (int k = 1; k < r.n_frames(); ++k) {
    const RgbImage image = r.frame(k, "front");
    EXPECT_GT(share_different(previous, image), kMinMovingShare) << "frame " << k;
    previous = image;
  }
}

TEST(EpisodeRenderTest, OverlaysAreDrawn) {
  const Scene s = digging();
  EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
  const std::vector<StateFrame> frames = sweep(s);
  r.set_episode(EpisodeOverlay{}, frames);
  const RgbImage plain = r.frame(0, "front");
  r.set_episode(overlay_leaving_box(), frames);
  const RgbImage drawn = r.frame(0, "front");
  // the box wireframe, two paths, markers and text cover well over 1 % of the image
  EXPECT_GT(share_different(plain, drawn), 0.01);
  // red (outside the box, exit marker) is present only with the overlay
  const auto red_pixels = [](const RgbImage& im) {
    int n = 0;
    for (std::size_t i = 0; i + 2 < im.pixels.size(); i += 3) {
      n += im.pixels[i] > 180 && im.pixels[i + 1] < 60 && im.pixels[i + 2] < 60;
    }
    return n;
  };
  EXPECT_GT(red_pixels(drawn), red_pixels(plain) + 20);
}

TEST(EpisodeRenderTest, SameEpisodeTwiceGivesTheSameBytes) {
  const Scene s = digging();
  const std::vector<StateFrame> frames = sweep(s);
  std::string bytes[2];
  for (int run = 0; run < 2; ++run) {
    EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kQuality);
    r.set_episode(overlay_leaving_box(), frames);
    const std::string png = ::testing::TempDir() + "furrow_episode_det_" + std::to_string(run) + ".png";
    write_png(png, r.frame(5, "side"));
    bytes[run] = file_bytes(png);
  }
  ASSERT_FALSE(bytes[0].empty());
  EXPECT_EQ(bytes[0], bytes[1]);
}

TEST(EpisodeRenderTest, HomeStateMatchesTheStoredLowResolutionReference) {
  const Scene s = digging();
  OffscreenRenderer r(s.model, 160, 120, RenderQuality::kFast);
  DataPtr d = make_data(s.model);
  reset_to_keyframe(s.model, d.get(), "home");
  const RgbImage image = r.render(d.get(), "front");
  if (std::getenv("FURROW_UPDATE_REFERENCE")) write_png(kReference, image);
  const RgbImage ref = read_png(kReference);
  ASSERT_EQ(ref.width, image.width);
  ASSERT_EQ(ref.height, image.height);
  double sum = 0.0;
  std::size_t outliers = 0;
  for (std::size_t i = 0; i < ref.pixels.size(); ++i) {
    const int diff = std::abs(static_cast<int>(ref.pixels[i]) - static_cast<int>(image.pixels[i]));
    sum += diff;
    outliers += diff > kOutlierLevel;
  }
  EXPECT_LT(sum / static_cast<double>(ref.pixels.size()), kReferenceMeanTol);
  EXPECT_LT(static_cast<double>(outliers) / static_cast<double>(ref.pixels.size()), kReferenceOutlierTol);
}

TEST(EpisodeRenderTest, TwoThreadsAtOnceGiveTheSerialImages) {
  const Scene s = digging();
  const std::vector<StateFrame> frames = sweep(s);
  const EpisodeOverlay overlay = overlay_leaving_box();
  const std::string cameras[2] = {"front", "side"};
  const auto render_all = [&](const std::string& camera, std::vector<RgbImage>& out) {
    EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
    r.set_episode(overlay, frames);
    for (int k = 0; k < r.n_frames(); ++k) out.push_back(r.frame(k, camera));
  };
  std::vector<RgbImage> serial[2], parallel[2];
  for (int i = 0; i < 2; ++i) render_all(cameras[i], serial[i]);
  std::thread a([&] { render_all(cameras[0], parallel[0]); });
  std::thread b([&] { render_all(cameras[1], parallel[1]); });
  a.join();
  b.join();
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(parallel[i].size(), serial[i].size());
    for (std::size_t k = 0; k < serial[i].size(); ++k) {
      EXPECT_EQ(parallel[i][k].pixels, serial[i][k].pixels) << cameras[i] << " frame " << k;
    }
  }
  EXPECT_GT(share_different(serial[0][0], serial[1][0]), 0.5) << "the two cameras see different images";
}

TEST(EpisodeRenderTest, WithoutGlTheRendererThrowsAClearError) {
  const Scene s = digging();
  ::setenv("FURROW_GL", "none", 1);
  EXPECT_THROW(probe_gl_renderer(), furrow::Error);
  try {
    EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
    ::unsetenv("FURROW_GL");
    FAIL() << "no exception";
  } catch (const furrow::Error& e) {
    ::unsetenv("FURROW_GL");
    EXPECT_NE(std::string(e.what()).find("offscreen rendering unavailable"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(probe_gl_renderer().empty()) << "back on once FURROW_GL is unset";
}

TEST(EpisodeRenderTest, ContactSheetHoldsTheKeyframesInRowsOfFour) {
  const Scene s = digging();
  EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
  r.set_episode(overlay_leaving_box(), sweep(s));
  const std::vector<int> keys = r.keyframes();
  EXPECT_EQ(static_cast<int>(keys.size()), std::min(kFrames, kMaxKeyframes));
  const RgbImage sheet = r.contact_sheet("front");
  const int rows = (static_cast<int>(keys.size()) + 3) / 4;
  EXPECT_EQ(sheet.width, 4 * kWidth / 2 + 5 * 4);
  EXPECT_GT(sheet.height, rows * kHeight / 2 + (rows + 1) * 4);  // plus the title strip
  EXPECT_GT(grey_variance(sheet), kMinVariance);
  write_png(::testing::TempDir() + "furrow_episode_sheet.png", sheet);
}

TEST(KeyframesTest, FirstLastAndBoundariesAreKeptAndGapsFilled) {
  std::vector<double> t;
  for (int k = 0; k < 200; ++k) t.push_back(0.1 * k);
  const std::vector<double> boundaries = {3.04, 7.5, 12.0, 19.9};
  const std::vector<int> keys = choose_keyframes(t, boundaries);
  ASSERT_EQ(static_cast<int>(keys.size()), kMaxKeyframes);
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), 199);
  for (int b : {30, 75, 120}) EXPECT_NE(std::find(keys.begin(), keys.end(), b), keys.end()) << b;
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
  // fewer frames than keyframes: every frame
  EXPECT_EQ(choose_keyframes({0.0, 0.1, 0.2}, {0.1}).size(), 3u);
  // more boundaries than keyframes: an even subset, first and last kept
  std::vector<double> many;
  for (int k = 1; k < 30; ++k) many.push_back(0.5 * k);
  const std::vector<int> sub = choose_keyframes(t, many);
  EXPECT_EQ(static_cast<int>(sub.size()), kMaxKeyframes);
  EXPECT_EQ(sub.front(), 0);
  EXPECT_EQ(sub.back(), 199);
}

TEST(KeyframesTest, GridOfTilesHasTheSeparatorsAndTheBanner) {
  RgbImage tile{10, 8, std::vector<std::uint8_t>(10 * 8 * 3, 200)};
  RgbImage banner{12, 5, std::vector<std::uint8_t>(12 * 5 * 3, 255)};
  const RgbImage g = compose_grid({tile, tile, tile, tile, tile}, 4, 2, &banner);
  EXPECT_EQ(g.width, 4 * 10 + 5 * 2);
  EXPECT_EQ(g.height, 5 + 2 + 2 * 8 + 3 * 2);
  EXPECT_EQ(g.pixels[0], 40);  // separator
  EXPECT_EQ(g.pixels[(2 * g.width + 2) * 3], 255);  // banner
  EXPECT_EQ(g.pixels[((5 + 2 + 2) * g.width + 2) * 3], 200);  // first tile
  RgbImage other{9, 8, std::vector<std::uint8_t>(9 * 8 * 3, 0)};
  EXPECT_THROW(compose_grid({tile, other}, 4, 2), furrow::Error);
}

TEST(EpisodeRenderTest, FreeCameraShowsTheSceneFromElsewhere) {
  const Scene s = digging();
  EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
  r.set_episode(overlay_leaving_box(), sweep(s));
  const CameraView free = CameraView::free({0.5, -0.3, 0.7}, kFreeCameraDistance, 135.0, -30.0);
  EXPECT_EQ(free.label(), "free az 135 el -30 d 1.80 at (0.50, -0.30, 0.70)");
  const RgbImage a = r.frame(3, free);
  EXPECT_GT(grey_variance(a), kMinVariance);
  EXPECT_GT(share_different(a, r.frame(3, "front")), 0.1);
  // its position is where MuJoCo puts a free camera: lookat - distance * forward
  DataPtr d = make_data(s.model);
  const std::array<double, 3> p = camera_position(s.model, d.get(), free);
  const double az = 135.0 * mjPI / 180.0, el = -30.0 * mjPI / 180.0;
  EXPECT_NEAR(p[0], 0.5 - 1.8 * std::cos(el) * std::cos(az), 1e-12);
  EXPECT_NEAR(p[2], 0.7 - 1.8 * std::sin(el), 1e-12);
  // without a collision the preferred camera is kept
  EXPECT_EQ(r.choose_camera("side").label(), "side");
}

TEST(EpisodeRenderTest, PlanFramesFollowTheJointsUpToTheLastSample) {
  const Scene s = digging();
  const int n = 21;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd q(n, 8);
  for (int k = 0; k < n; ++k) {
    t(k) = 0.05 * k;  // 0 .. 1 s
    for (int j = 0; j < 8; ++j) q(k, j) = kRobotHome[static_cast<std::size_t>(j)] + 0.01 * k;
  }
  const double fps = 4.0;
  const std::vector<StateFrame> frames = plan_frames(s.model, t, q, 15, fps);  // up to t = 0.75 s
  ASSERT_EQ(frames.size(), 4u);  // 0, 0.25, 0.5, 0.75 s
  EXPECT_DOUBLE_EQ(frames.back().t, 0.75);
  const RobotIndex robot = make_robot_index(s.model);
  const auto arm_1 = static_cast<std::size_t>(robot.joint_qpos_adr[1]);
  EXPECT_NEAR(frames[1].qpos[arm_1], q(5, 1), 1e-12);
  EXPECT_NEAR(frames.back().qpos[arm_1], q(15, 1), 1e-12);
  // a last sample off the 1/fps grid is its own last frame
  const std::vector<StateFrame> off = plan_frames(s.model, t, q, 17, fps);
  ASSERT_EQ(off.size(), 5u);
  EXPECT_DOUBLE_EQ(off.back().t, t(17));
  // the rest of the state is home
  const auto right_finger = static_cast<std::size_t>(robot.joint_qpos_adr[8]);
  EXPECT_DOUBLE_EQ(off.back().qpos[right_finger], s.home[right_finger]);
  EXPECT_THROW(plan_frames(s.model, t, q.leftCols(7), 5, fps), furrow::Error);
}

}  // namespace
}  // namespace furrow::sim

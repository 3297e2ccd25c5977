// OSMesa smoke render: each scene renders to a PNG that decodes, has the requested size and
// is not blank.
#include <furrow/sim/model.h>
#include <furrow/sim/render.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace furrow::sim {
namespace {

const std::string kModelDir = FURROW_MODEL_DIR;

constexpr int kWidth = 320;   // [px]
constexpr int kHeight = 240;  // [px]
// a uniform (blank) image has variance 0; a readable scene has several 100 grey levels^2
constexpr double kMinVariance = 100.0;  // [(8-bit grey level)^2]

double grey_variance(const RgbImage& image) {
  double sum = 0.0, sum_sq = 0.0;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < n; ++i) {
    const double g =
        (image.pixels[3 * i] + image.pixels[3 * i + 1] + image.pixels[3 * i + 2]) / 3.0;
    sum += g;
    sum_sq += g * g;
  }
  const double mean = sum / static_cast<double>(n);
  return sum_sq / static_cast<double>(n) - mean * mean;
}

class RenderTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RenderTest, FrontCameraPngDecodesAndIsNotBlank) {
  const std::string scene = kModelDir + "/scenes/" + GetParam() + ".xml";
  const std::string png = ::testing::TempDir() + "furrow_render_" + GetParam() + ".png";
  render_scene_png(scene, "front", png, kWidth, kHeight);
  const RgbImage image = read_png(png);
  EXPECT_EQ(image.width, kWidth);
  EXPECT_EQ(image.height, kHeight);
  ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
  EXPECT_GT(grey_variance(image), kMinVariance);
  std::remove(png.c_str());
}

INSTANTIATE_TEST_SUITE_P(Scenes, RenderTest,
                         ::testing::Values("digging", "seeding", "irrigation", "harvesting",
                                           "harvesting_plant"));

TEST(RendererTest, RowsAreTopDown) {
  // top camera over a floor with a red box in the image's upper half (+y is image-up)
  const std::string xml = R"(<mujoco>
    <visual><global offwidth="64" offheight="64"/></visual>
    <worldbody>
      <light pos="0 0 3" dir="0 0 -1" directional="true"/>
      <geom type="plane" size="2 2 0.1" rgba="0.1 0.1 0.1 1"/>
      <geom type="box" size="0.6 0.3 0.01" pos="0 0.5 0.01" rgba="1 0 0 1"/>
      <camera name="top" pos="0 0 3" xyaxes="1 0 0 0 1 0" fovy="45"/>
    </worldbody></mujoco>)";
  ModelPtr model = load_model_from_string(xml, "rows.xml");
  DataPtr data = make_data(model);
  OffscreenRenderer renderer(model, 64, 64);
  const RgbImage image = renderer.render(data.get(), "top");
  auto red_at = [&](int row) {
    const std::size_t i = (static_cast<std::size_t>(row) * 64 + 32) * 3;
    return image.pixels[i] > 2 * image.pixels[i + 1] + 40;
  };
  EXPECT_TRUE(red_at(16)) << "upper half should show the red box";
  EXPECT_FALSE(red_at(48)) << "lower half should show the floor";
  EXPECT_FALSE(renderer.gl_renderer().empty());
}

TEST(RendererTest, BadCameraAndSizeThrowNamingThem) {
  const std::string scene = kModelDir + "/scenes/digging.xml";
  ModelPtr model = load_model(scene);
  DataPtr data = make_data(model);
  EXPECT_THROW(OffscreenRenderer(model, 4000, 100), furrow::Error);
  OffscreenRenderer renderer(model, 32, 24);
  try {
    renderer.render(data.get(), "no_such_camera");
    FAIL() << "no exception";
  } catch (const furrow::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_camera"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("digging.xml"), std::string::npos) << e.what();
  }
}

TEST(PngTest, UnreadableFileThrowsNamingIt) {
  const std::string path = ::testing::TempDir() + "no_such_furrow.png";
  try {
    read_png(path);
    FAIL() << "no exception";
  } catch (const furrow::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace furrow::sim

// Engine-level behaviour of furrow::sim: error/warning handlers, loading errors, name lookups
// and the warning-counter step wrapper. Uses tiny embedded MJCF models.
#include <furrow/sim/engine.h>
#include <furrow/sim/model.h>
#include <furrow/sim/step.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

namespace furrow::sim {
namespace {

// a free box falling onto a plane: no warnings when stepped normally
constexpr const char* kFallingBox = R"(
<mujoco model="falling_box">
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="box" pos="0 0 0.3">
      <freejoint name="box_free"/>
      <geom name="box" type="box" size="0.05 0.05 0.05" mass="1"/>
      <site name="box_centre"/>
    </body>
  </worldbody>
</mujoco>
)";

std::string temp_path(const std::string& name) { return ::testing::TempDir() + name; }

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(EngineTest, MujocoErrorBecomesException) {
  install_mujoco_handlers();
  try {
    mju_error("furrow test error");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_TRUE(contains(e.what(), "furrow test error")) << e.what();
  }
}

TEST(EngineTest, ErrorInsideEngineCodeUnwindsToCaller) {
  // mj_stackAlloc past the stack size calls mju_error from MuJoCo's C code
  ModelPtr model = load_model_from_string(kFallingBox, "falling_box.xml");
  DataPtr data = make_data(model);
  EXPECT_THROW(mj_stackAlloc(data.get(), data->nstack * 4), furrow::Error);
}

TEST(EngineTest, WarningIsCountedNotFatal) {
  set_mujoco_warnings_to_stderr(false);
  const auto before = mujoco_warning_count();
  mju_warning("furrow test warning");
  EXPECT_EQ(mujoco_warning_count(), before + 1);
  EXPECT_EQ(last_mujoco_warning(), "furrow test warning");
  set_mujoco_warnings_to_stderr(true);
}

TEST(EngineTest, MissingFileThrowsNamingIt) {
  const std::string path = temp_path("no_such_model_furrow.xml");
  try {
    load_model(path);
    FAIL() << "no exception";
  } catch (const furrow::Error& e) {
    EXPECT_TRUE(contains(e.what(), path)) << e.what();
  }
}

TEST(EngineTest, MalformedFileThrowsNamingFileAndProblem) {
  const std::string path = temp_path("malformed_furrow.xml");
  {
    std::ofstream out(path);
    out << "<mujoco><worldbody><body name=\"b\"><geom type=\"sphere\" size=\"0.1\"/>"
           "</worldbody></mujoco>";  // </body> missing
  }
  try {
    load_model(path);
    FAIL() << "no exception";
  } catch (const furrow::Error& e) {
    EXPECT_TRUE(contains(e.what(), path)) << e.what();
    EXPECT_TRUE(contains(e.what(), "cannot load model")) << e.what();
  }
  std::remove(path.c_str());
}

TEST(EngineTest, InvalidAttributeValueNamesElementAndValue) {
  // MuJoCo's own message names the attribute and the element; furrow adds the file
  const std::string xml = R"(<mujoco><worldbody>
    <geom name="g" type="sphereoid" size="0.1"/></worldbody></mujoco>)";
  try {
    load_model_from_string(xml, "bad_type.xml");
    FAIL() << "no exception";
  } catch (const furrow::Error& e) {
    EXPECT_TRUE(contains(e.what(), "bad_type.xml")) << e.what();
    EXPECT_TRUE(contains(e.what(), "sphereoid")) << e.what();
  }
}

TEST(EngineTest, UnknownNamesThrowNamingModelAndName) {
  ModelPtr model = load_model_from_string(kFallingBox, "falling_box.xml");
  EXPECT_EQ(site_id(model, "box_centre"), 0);
  EXPECT_GE(joint_id(model, "box_free"), 0);
  EXPECT_GE(body_id(model, "box"), 1);
  try {
    site_id(model, "gripper_grasping_frame");
    FAIL() << "no exception";
  } catch (const furrow::Error& e) {
    EXPECT_TRUE(contains(e.what(), "falling_box.xml")) << e.what();
    EXPECT_TRUE(contains(e.what(), "'gripper_grasping_frame'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "site")) << e.what();
  }
  EXPECT_THROW(joint_id(model, "arm_1_joint"), furrow::Error);
  EXPECT_THROW(body_id(model, "arm_1_link"), furrow::Error);
  EXPECT_THROW(camera_id(model, "front"), furrow::Error);
}

TEST(EngineTest, StepCheckedOkForStableModel) {
  ModelPtr model = load_model_from_string(kFallingBox, "falling_box.xml");
  DataPtr data = make_data(model);
  const StepResult result = step_checked(model.get(), data.get(), 500);
  EXPECT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.n_steps, 500);
  EXPECT_EQ(result.warning, -1);
  // the box came to rest on the floor (half size 0.05)
  constexpr double kRestTol = 2e-3;  // [m] contact penetration
  EXPECT_NEAR(data->qpos[2], 0.05, kRestTol);
}

TEST(EngineTest, StepCheckedReportsNanQposAsUnstable) {
  set_mujoco_warnings_to_stderr(false);
  ModelPtr model = load_model_from_string(kFallingBox, "falling_box.xml");
  DataPtr data = make_data(model);
  ASSERT_TRUE(step_checked(model.get(), data.get(), 10).ok());
  data->qpos[0] = std::numeric_limits<double>::quiet_NaN();
  const StepResult result = step_checked(model.get(), data.get(), 10);
  set_mujoco_warnings_to_stderr(true);
  EXPECT_EQ(result.status, StepStatus::kUnstable);
  EXPECT_EQ(result.warning, mjWARN_BADQPOS);
  EXPECT_EQ(result.warning_name, "mjWARN_BADQPOS");
  EXPECT_EQ(result.n_steps, 1);  // stops at the first unstable step
  // MuJoCo reset the state behind our back: that is why the status exists
  EXPECT_TRUE(std::isfinite(data->qpos[0]));
}

TEST(EngineTest, StepCheckedReportsHugeForceAsUnstable) {
  set_mujoco_warnings_to_stderr(false);
  ModelPtr model = load_model_from_string(kFallingBox, "falling_box.xml");
  DataPtr data = make_data(model);
  data->qfrc_applied[2] = 1e30;
  const StepResult result = step_checked(model.get(), data.get(), 5);
  set_mujoco_warnings_to_stderr(true);
  EXPECT_EQ(result.status, StepStatus::kUnstable);
  EXPECT_TRUE(result.warning == mjWARN_BADQACC || result.warning == mjWARN_BADQVEL ||
              result.warning == mjWARN_BADQPOS)
      << result.message;
}

TEST(EngineTest, WarningNamesCoverAllWarnings) {
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_NE(std::string(warning_name(i)), "unknown") << i;
  EXPECT_EQ(std::string(warning_name(mjNWARNING)), "unknown");
}

}  // namespace
}  // namespace furrow::sim

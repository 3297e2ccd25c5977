// Every task scene (models/scenes/*.xml) and the bare robot (models/tiago/tiago.xml): loads
// without a MuJoCo warning, has zero contacts at home, holds home for 5 s under gravity
// compensation, and excludes the body pairs MuJoCo's filter always rejects.
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <furrow/sim/step.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace furrow::sim {
namespace {

const std::string kModelDir = FURROW_MODEL_DIR;

constexpr double kHoldTime = 5.0;       // [s] of simulated time
constexpr double kHoldDriftTol = 1e-3;  // [m] grasp-site drift allowed while holding home
constexpr double kHoldJointTol = 2e-3;  // [rad] or [m] joint drift allowed while holding home

std::string contact_report(const mjModel* m, const mjData* d) {
  std::ostringstream out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    out << "  " << object_name(m, mjOBJ_GEOM, c.geom1) << " <-> "
        << object_name(m, mjOBJ_GEOM, c.geom2) << " dist " << c.dist << "\n";
  }
  return out.str();
}

class SceneTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::string path() const { return kModelDir + "/" + GetParam(); }
};

TEST_P(SceneTest, LoadsWithoutWarnings) {
  const auto before = mujoco_warning_count();
  ModelPtr model = load_model(path());
  DataPtr data = make_data(model);
  reset_to_keyframe(model, data.get(), "home");
  EXPECT_EQ(mujoco_warning_count(), before) << last_mujoco_warning();
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(data->warning[i].number, 0) << warning_name(i);
  // the robot is first in qpos, then the scene's objects
  const RobotIndex robot = make_robot_index(model);
  for (int k = 0; k < kRobotJoints; ++k)
    EXPECT_EQ(robot.joint_qpos_adr[static_cast<std::size_t>(k)], k);
  for (const char* cam : {"front", "side", "top"}) EXPECT_GE(camera_id(model, cam), 0) << cam;
}

TEST_P(SceneTest, HomeKeyframeHasRobotHomeAndNoContacts) {
  ModelPtr model = load_model(path());
  DataPtr data = make_data(model);
  reset_to_keyframe(model, data.get(), "home");
  const RobotIndex robot = make_robot_index(model);
  for (int k = 0; k < kRobotJoints; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    EXPECT_DOUBLE_EQ(data->qpos[robot.joint_qpos_adr[ku]], kRobotHome[ku]) << kRobotJointNames[ku];
    EXPECT_DOUBLE_EQ(data->ctrl[robot.actuator_id[ku]], kRobotHome[ku]) << kRobotJointNames[ku];
  }
  EXPECT_EQ(data->ncon, 0) << GetParam() << " contacts at home:\n"
                           << contact_report(model.get(), data.get());
}

TEST_P(SceneTest, HoldsHomeUnderGravityCompensation) {
  ModelPtr model = load_model(path());
  DataPtr data = make_data(model);
  reset_to_keyframe(model, data.get(), "home");
  const RobotIndex robot = make_robot_index(model);
  const Eigen::Vector3d grasp0(data->site_xpos + 3 * robot.grasp_site);

  // servos at home, qfrc_applied = qfrc_bias on the robot dofs
  const int n_steps = static_cast<int>(kHoldTime / model->opt.timestep + 0.5);
  double max_drift = 0.0;
  for (int i = 0; i < n_steps; ++i) {
    apply_gravity_compensation(robot, data.get());
    const StepResult result = step_checked(model.get(), data.get());
    ASSERT_TRUE(result.ok()) << GetParam() << ": " << result.message;
    const Eigen::Vector3d grasp(data->site_xpos + 3 * robot.grasp_site);
    max_drift = std::max(max_drift, (grasp - grasp0).norm());
  }
  EXPECT_LT(max_drift, kHoldDriftTol) << GetParam();
  for (int k = 0; k < kRobotJoints; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    EXPECT_NEAR(data->qpos[robot.joint_qpos_adr[ku]], kRobotHome[ku], kHoldJointTol)
        << kRobotJointNames[ku];
  }
  // nothing ran into the robot while the objects settled
  for (int i = 0; i < data->ncon; ++i) {
    const int b1 = model->geom_bodyid[data->contact[i].geom1];
    const int b2 = model->geom_bodyid[data->contact[i].geom2];
    const int root_b1 = model->body_rootid[b1], root_b2 = model->body_rootid[b2];
    const int robot_root = body_id(model, "base_link");
    EXPECT_FALSE(root_b1 == robot_root || root_b2 == robot_root)
        << "robot contact: " << contact_report(model.get(), data.get());
  }
}

/// True if `b` holds a geom that can collide (MuJoCo's broadphase leaves other bodies out).
bool collides(const mjModel* m, int b) {
  for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g)
    if (m->geom_contype[g] || m->geom_conaffinity[g]) return true;
  return false;
}

// A body pair whose geom pairs MuJoCo's filter rejects whatever the state (both welded to the
// same body, the world included, or parent and child by weld) is excluded, so that the broadphase
// skips it instead of testing each geom pair every step. The world meets every body that has
// geoms; other pairs only where both bodies collide (mj_broadphase, 2.2).
TEST_P(SceneTest, ExcludesEveryPairMuJoCosFilterAlwaysRejects) {
  ModelPtr model = load_model(path());
  const mjModel* m = model.get();
  std::vector<int> excluded(m->exclude_signature, m->exclude_signature + m->nexclude);
  std::string missing;
  for (int b1 = 0; b1 < m->nbody; ++b1) {
    for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
      const bool tested = b1 == 0 ? m->body_geomnum[0] > 0 && m->body_geomnum[b2] > 0
                                  : collides(m, b1) && collides(m, b2);
      const int w1 = m->body_weldid[b1], w2 = m->body_weldid[b2];
      const bool parent = w1 && w2 &&
                          (w1 == m->body_weldid[m->body_parentid[w2]] || w2 == m->body_weldid[m->body_parentid[w1]]);
      const int signature = ((b1 + 1) << 16) + (b2 + 1);
      if (tested && (w1 == w2 || parent) &&
          std::find(excluded.begin(), excluded.end(), signature) == excluded.end()) {
        missing += "  <exclude body1=\"" + object_name(m, mjOBJ_BODY, b1) + "\" body2=\"" +
                   object_name(m, mjOBJ_BODY, b2) + "\"/>\n";
      }
    }
  }
  EXPECT_EQ(missing, "") << GetParam() << " lacks:\n" << missing;
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneTest,
                         ::testing::Values("tiago/tiago.xml", "scenes/digging.xml",
                                           "scenes/seeding.xml", "scenes/irrigation.xml",
                                           "scenes/harvesting.xml", "scenes/harvesting_plant.xml"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name =
                               param_info.param.substr(param_info.param.find('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace furrow::sim

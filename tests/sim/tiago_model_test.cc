// The Tiago MJCF (models/tiago/tiago.xml) against its URDF (models/tiago/tiago.urdf, parsed
// with urdfdom here) and against the reference numbers of shared/notes/tiago.md.
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <map>
#include <random>
#include <string>

namespace furrow::sim {
namespace {

const std::string kModelDir = FURROW_MODEL_DIR;
const std::string kTiagoXml = kModelDir + "/tiago/tiago.xml";
const std::string kTiagoUrdf = kModelDir + "/tiago/tiago.urdf";

constexpr double kLimitTol = 1e-9;     // [rad] or [m]: limits are copied digit for digit
constexpr double kFkPosTol = 1e-6;     // [m] against tiago.md's 5-decimal reference points
constexpr double kCrossPosTol = 1e-9;  // [m] MJCF vs URDF FK
constexpr double kCrossRotTol = 1e-8;  // [-] rotation matrix entries, MJCF vs URDF FK
constexpr int kNumRandomConfigs = 200;
constexpr unsigned kSeed = 42;

using Iso = Eigen::Isometry3d;

Iso to_iso(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Iso t = Iso::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

// forward kinematics of `link` in the URDF root frame, joints by name (missing = 0)
Iso urdf_fk(const urdf::ModelInterface& robot, const std::string& link,
            const std::map<std::string, double>& q) {
  Iso t = Iso::Identity();
  urdf::LinkConstSharedPtr l = robot.getLink(link);
  while (l && l->parent_joint) {
    const urdf::Joint& j = *l->parent_joint;
    Iso motion = Iso::Identity();
    const auto it = q.find(j.name);
    const double qj = it == q.end() ? 0.0 : it->second;
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      motion.linear() = Eigen::AngleAxisd(qj, axis).toRotationMatrix();
    } else if (j.type == urdf::Joint::PRISMATIC) {
      motion.translation() = qj * axis;
    }
    t = to_iso(j.parent_to_joint_origin_transform) * motion * t;
    l = robot.getLink(j.parent_link_name);
  }
  return t;
}

class TiagoModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = load_model(kTiagoXml);
    data_ = make_data(model_);
    robot_ = make_robot_index(model_);
    urdf_ = urdf::parseURDFFile(kTiagoUrdf);
    ASSERT_TRUE(urdf_) << kTiagoUrdf << ": urdfdom cannot parse it";
  }
  // set the robot joints and run forward kinematics
  void set_q(const std::array<double, kRobotJoints>& q) {
    set_robot_configuration(model_.get(), robot_, q, data_.get());
  }
  Eigen::Vector3d site_pos(int site) const { return Eigen::Vector3d(data_->site_xpos + 3 * site); }
  Eigen::Matrix3d site_rot(int site) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat +
                                                                          9 * site);
  }
  ModelPtr model_;
  DataPtr data_;
  RobotIndex robot_;
  urdf::ModelInterfaceSharedPtr urdf_;
};

TEST_F(TiagoModelTest, JointNamesTypesAndLimitsMatchUrdf) {
  const mjModel* m = model_.get();
  int urdf_movable = 0;
  for (const auto& [name, joint] : urdf_->joints_) {
    if (joint->type != urdf::Joint::FIXED) ++urdf_movable;
  }
  EXPECT_EQ(urdf_movable, kRobotJoints);
  EXPECT_EQ(m->njnt, kRobotJoints);
  for (int k = 0; k < kRobotJoints; ++k) {
    const std::string name = kRobotJointNames[static_cast<std::size_t>(k)];
    SCOPED_TRACE(name);
    const urdf::JointConstSharedPtr uj = urdf_->getJoint(name);
    ASSERT_TRUE(uj) << "URDF has no joint " << name;
    ASSERT_TRUE(uj->limits);
    const int j = robot_.joint_id[static_cast<std::size_t>(k)];
    const int a = robot_.actuator_id[static_cast<std::size_t>(k)];
    EXPECT_EQ(m->jnt_type[j], uj->type == urdf::Joint::PRISMATIC ? mjJNT_SLIDE : mjJNT_HINGE);
    EXPECT_EQ(m->jnt_limited[j], 1);
    EXPECT_NEAR(m->jnt_range[2 * j], uj->limits->lower, kLimitTol);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], uj->limits->upper, kLimitTol);
    // the servo: ctrlrange = joint range, forcerange = PAL effort
    EXPECT_EQ(m->actuator_ctrllimited[a], 1);
    EXPECT_EQ(m->actuator_forcelimited[a], 1);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * a], uj->limits->lower, kLimitTol);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * a + 1], uj->limits->upper, kLimitTol);
    EXPECT_NEAR(m->actuator_forcerange[2 * a], -uj->limits->effort, kLimitTol);
    EXPECT_NEAR(m->actuator_forcerange[2 * a + 1], uj->limits->effort, kLimitTol);
    // servo is a damped position servo: force = kp ctrl - kp q - kv qdot
    EXPECT_GT(m->actuator_gainprm[a * mjNGAIN], 0.0);
    EXPECT_EQ(m->actuator_biastype[a], mjBIAS_AFFINE);
    EXPECT_DOUBLE_EQ(m->actuator_biasprm[a * mjNBIAS + 1], -m->actuator_gainprm[a * mjNGAIN]);
    EXPECT_LE(m->actuator_biasprm[a * mjNBIAS + 2], 0.0);
    EXPECT_GT(m->dof_damping[m->jnt_dofadr[j]], 0.0);
  }
}

TEST_F(TiagoModelTest, GraspFrameAtZeroMatchesReference) {
  // tiago.md 1: arm_tool_link (0.11405, -0.7805, 0.7065 + q_t); gripper_grasping_frame lies
  // 0.150575 further along -y: (0.11405, -0.931075, 0.7065 + q_t) (tiago.md rounds to -0.93108)
  for (double q_t : {0.0, 0.1, 0.35}) {
    SCOPED_TRACE(q_t);
    std::array<double, kRobotJoints> q{};
    q[0] = q_t;
    set_q(q);
    const Eigen::Vector3d grasp = site_pos(robot_.grasp_site);
    EXPECT_NEAR(grasp.x(), 0.11405, kFkPosTol);
    EXPECT_NEAR(grasp.y(), -0.931075, kFkPosTol);
    EXPECT_NEAR(grasp.z(), 0.7065 + q_t, kFkPosTol);
    const Eigen::Vector3d tool = site_pos(robot_.tool_site);
    EXPECT_NEAR(tool.x(), 0.11405, kFkPosTol);
    EXPECT_NEAR(tool.y(), -0.7805, kFkPosTol);
    EXPECT_NEAR(tool.z(), 0.7065 + q_t, kFkPosTol);
    const int arm_1 = body_id(model_, "arm_1_link");
    EXPECT_NEAR(data_->xpos[3 * arm_1 + 0], 0.09305, kFkPosTol);
    EXPECT_NEAR(data_->xpos[3 * arm_1 + 1], 0.014, kFkPosTol);
    EXPECT_NEAR(data_->xpos[3 * arm_1 + 2], 0.7375 + q_t, kFkPosTol);
    // with the arm straight the approach axis (grasp x) points along the arm, -y
    const Eigen::Matrix3d r = site_rot(robot_.grasp_site);
    EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-5)) << r;
  }
}

TEST_F(TiagoModelTest, GraspFrameIsToolFrameShiftedAlongApproachAxis) {
  std::mt19937 rng(kSeed);
  const int arm_7 = body_id(model_, "arm_7_link");
  for (int i = 0; i < kNumRandomConfigs; ++i) {
    std::array<double, kRobotJoints> q{};
    for (int k = 0; k < kRobotJoints; ++k) {
      const int j = robot_.joint_id[static_cast<std::size_t>(k)];
      std::uniform_real_distribution<double> u(model_->jnt_range[2 * j],
                                               model_->jnt_range[2 * j + 1]);
      q[static_cast<std::size_t>(k)] = u(rng);
    }
    set_q(q);
    const Eigen::Matrix3d r_grasp = site_rot(robot_.grasp_site);
    const Eigen::Matrix3d r_tool = site_rot(robot_.tool_site);
    const Eigen::Matrix3d r_arm7 =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * arm_7);
    // tiago.md 2: grasp frame = arm_tool_link + 0.150575 along tool x; grasp x = arm_7 +z
    const Eigen::Vector3d expected = site_pos(robot_.tool_site) + 0.150575 * r_tool.col(0);
    EXPECT_LT((site_pos(robot_.grasp_site) - expected).norm(), kCrossPosTol);
    EXPECT_LT((r_grasp.col(0) - r_arm7.col(2)).norm(), 1e-5);
    EXPECT_LT((r_grasp.col(0) - r_tool.col(0)).norm(), 1e-5);
  }
}

TEST_F(TiagoModelTest, ForwardKinematicsMatchesUrdf) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kNumRandomConfigs; ++i) {
    std::array<double, kRobotJoints> q{};
    std::map<std::string, double> q_named;
    for (int k = 0; k < kRobotJoints; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const int j = robot_.joint_id[ku];
      std::uniform_real_distribution<double> u(model_->jnt_range[2 * j],
                                               model_->jnt_range[2 * j + 1]);
      q[ku] = u(rng);
      q_named[kRobotJointNames[ku]] = q[ku];
    }
    set_q(q);
    for (const auto& [site, link] : {std::pair{robot_.grasp_site, "gripper_grasping_frame"},
                                     std::pair{robot_.tool_site, "arm_tool_link"}}) {
      const Iso t = urdf_fk(*urdf_, link, q_named);
      EXPECT_LT((site_pos(site) - t.translation()).norm(), kCrossPosTol) << link << " config " << i;
      EXPECT_LT((site_rot(site) - t.linear()).cwiseAbs().maxCoeff(), kCrossRotTol)
          << link << " config " << i;
    }
    // finger bodies follow the URDF prismatic joints
    for (const char* link : {"gripper_left_finger_link", "gripper_right_finger_link"}) {
      const Iso t = urdf_fk(*urdf_, link, q_named);
      const int b = body_id(model_, link);
      EXPECT_LT((Eigen::Vector3d(data_->xpos + 3 * b) - t.translation()).norm(), kCrossPosTol)
          << link;
    }
  }
}

TEST_F(TiagoModelTest, MassesMatchUrdf) {
  // moving arm chain: tiago.md 3 gives 8.758 kg + 0.3 kg of tool and FT links
  constexpr double kArmChainMass = 9.0578;  // [kg]
  constexpr double kMassTol = 1e-3;         // [kg]
  const int arm_1 = body_id(model_, "arm_1_link");
  EXPECT_NEAR(model_->body_subtreemass[arm_1], kArmChainMass, kMassTol);
  double urdf_arm_mass = 0.0;
  for (const auto& [name, link] : urdf_->links_) {
    const bool in_arm = name.rfind("arm_", 0) == 0 || name.rfind("wrist_", 0) == 0 ||
                        name.rfind("gripper_", 0) == 0;
    if (in_arm && link->inertial) urdf_arm_mass += link->inertial->mass;
  }
  EXPECT_NEAR(urdf_arm_mass, kArmChainMass, kMassTol);
  EXPECT_NEAR(model_->body_subtreemass[body_id(model_, "torso_lift_link")], kArmChainMass + 6.93198,
              kMassTol);
}

TEST_F(TiagoModelTest, CorrectedInertiasSatisfyTriangleInequality) {
  // PAL's arm_1 and finger tensors violate A + B >= C; the model must carry physical ones
  for (const char* body : {"arm_1_link", "gripper_left_finger_link", "gripper_right_finger_link"}) {
    const int b = body_id(model_, body);
    const double* i = model_->body_inertia + 3 * b;
    EXPECT_GE(i[0] + i[1], i[2]) << body;
    EXPECT_GE(i[1] + i[2], i[0]) << body;
    EXPECT_GE(i[0] + i[2], i[1]) << body;
  }
}

TEST_F(TiagoModelTest, HomeKeyframeIsFurrowHome) {
  const int key = keyframe_id(model_, "home");
  for (int k = 0; k < kRobotJoints; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    EXPECT_DOUBLE_EQ(model_->key_qpos[key * model_->nq + robot_.joint_qpos_adr[ku]],
                     kRobotHome[ku]);
    EXPECT_DOUBLE_EQ(model_->key_ctrl[key * model_->nu + robot_.actuator_id[ku]], kRobotHome[ku]);
  }
}

TEST_F(TiagoModelTest, ModelSettingsFor222) {
  EXPECT_DOUBLE_EQ(model_->opt.timestep, 0.004);  // why: models/tiago/README.md
  EXPECT_EQ(model_->opt.integrator, mjINT_EULER);
  EXPECT_EQ(model_->vis.global.offwidth, 640);
  EXPECT_EQ(model_->vis.global.offheight, 480);
  for (const char* cam : {"front", "side", "top"}) EXPECT_GE(camera_id(model_, cam), 0);
}

// Euler integrates joint damping implicitly but the servos' kp and kv explicitly: each servo on
// its own joint is stable when dt < 2 M / kv and dt < 2 sqrt(M / kp), M the joint's diagonal of
// the mass matrix (armature included). Every servo keeps a margin of kStabilityMargin at home.
TEST_F(TiagoModelTest, ExplicitServoTermsAreStableWithAMarginAtTheTimestep) {
  constexpr double kStabilityMargin = 5.0;
  mjData* d = data_.get();
  const mjModel* m = model_.get();
  mj_forward(m, d);
  std::vector<mjtNum> full(static_cast<size_t>(m->nv * m->nv));
  mj_fullM(m, full.data(), d->qM);
  for (int k = 0; k < kRobotJoints; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const int dof = robot_.joint_dof_adr[ku], a = robot_.actuator_id[ku];
    const double mass = full[static_cast<size_t>(dof * m->nv + dof)];
    const double kp = -m->actuator_biasprm[mjNBIAS * a + 1], kv = -m->actuator_biasprm[mjNBIAS * a + 2];
    ASSERT_GT(kp, 0.0);
    ASSERT_GT(kv, 0.0);
    EXPECT_LT(kStabilityMargin * m->opt.timestep, 2.0 * mass / kv) << kRobotJointNames[ku];
    EXPECT_LT(kStabilityMargin * m->opt.timestep, 2.0 * std::sqrt(mass / kp)) << kRobotJointNames[ku];
  }
}

}  // namespace
}  // namespace furrow::sim

// Two independent code paths must agree: furrow_kinematics' urdfdom chain (models/tiago/tiago.urdf)
// and MuJoCo's site poses in the MJCF (models/tiago/tiago.xml).
#include <furrow/kinematics/chain.h>
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <gtest/gtest.h>

#include <random>

namespace furrow::sim {
namespace {

constexpr int kNumConfigs = 1000;
constexpr unsigned kSeed = 7;
constexpr double kPositionTol = 1e-9;  // [m]
constexpr double kRotationTol = 1e-9;  // [-] rotation matrix entries

TEST(KinematicsAgreement, UrdfChainEqualsMujocoSitesOverRandomConfigurations) {
  const std::string dir = FURROW_MODEL_DIR;
  const kinematics::Chain chain = kinematics::Chain::from_urdf_file(
      dir + "/tiago/tiago.urdf", "base_footprint", "gripper_grasping_frame");
  ASSERT_EQ(chain.n_joints(), 8);  // torso + 7 arm joints, in the MJCF's order
  const ModelPtr model = load_model(dir + "/tiago/tiago.xml");
  const DataPtr data = make_data(model);
  const RobotIndex robot = make_robot_index(model);
  kinematics::ChainData fk = chain.make_data();
  const int grasp = chain.frame_index("gripper_grasping_frame");
  const int tool = chain.frame_index("arm_tool_link");

  std::mt19937 rng(kSeed);
  for (int i = 0; i < kNumConfigs; ++i) {
    std::array<double, kRobotJoints> q = kRobotHome;
    Eigen::VectorXd qc(chain.n_joints());
    for (int j = 0; j < chain.n_joints(); ++j) {
      ASSERT_EQ(chain.joints()[j].name, kRobotJointNames[j]);
      std::uniform_real_distribution<double> u(chain.lower_limits()(j), chain.upper_limits()(j));
      q[j] = qc(j) = u(rng);
    }
    set_robot_configuration(model.get(), robot, q, data.get());
    chain.forward(qc, fk);
    for (auto [frame, site] : {std::pair{grasp, robot.grasp_site}, std::pair{tool, robot.tool_site}}) {
      const Eigen::Isometry3d pose = chain.frame_pose(frame, fk);
      const Eigen::Map<const Eigen::Vector3d> p(data->site_xpos + 3 * site);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(data->site_xmat + 9 * site);
      ASSERT_LT((pose.translation() - p).cwiseAbs().maxCoeff(), kPositionTol) << "config " << i;
      ASSERT_LT((pose.linear() - r).cwiseAbs().maxCoeff(), kRotationTol) << "config " << i;
    }
  }
}

}  // namespace
}  // namespace furrow::sim

// Chain loading, forward kinematics and Jacobians: closed forms, finite differences, bad input.

#include "furrow/kinematics/chain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "furrow/planner/error.h"
#include "test_util.h"

namespace furrow::kinematics {
namespace {

using test::kTestdata;
using ::testing::HasSubstr;

constexpr std::uint64_t kSeed = 42;
constexpr int kNumCases = 200;
constexpr double kClosedFormTol = 1e-12;   // [m], [rad]: a few ulps of the 1 m chain
constexpr double kFdStep = 1e-6;           // central-difference step [rad]/[m]
const double kFdTol = std::sqrt(kFdStep);  // sqrt(h) tolerance on J entries [m/rad], [-]

// Expects `fn` to throw furrow::Error whose message contains every string in `parts`.
template <typename Fn>
void expect_error(Fn fn, std::initializer_list<std::string> parts) {
  try {
    fn();
    ADD_FAILURE() << "expected furrow::Error";
  } catch (const Error& e) {
    for (const auto& p : parts) EXPECT_THAT(e.what(), HasSubstr(p));
  }
}

Chain planar() { return Chain::from_urdf_file(kTestdata + "planar3.urdf", "base", "tool"); }

TEST(KinematicsPlanarChain, JointInfoFromUrdf) {
  const Chain chain = planar();
  ASSERT_EQ(chain.n_joints(), 3);
  EXPECT_EQ(chain.joint_names(), (std::vector<std::string>{"joint1", "joint2", "joint3"}));
  EXPECT_EQ(chain.lower_limits(), Eigen::Vector3d(-3.0, -2.5, -2.5));
  EXPECT_EQ(chain.upper_limits(), Eigen::Vector3d(3.0, 2.5, 2.5));
  EXPECT_EQ(chain.velocity_limits(), Eigen::Vector3d(2.0, 2.0, 2.0));
  EXPECT_EQ(chain.effort_limits(), Eigen::Vector3d(10.0, 10.0, 10.0));
  EXPECT_EQ(chain.joints()[1].child_link, "link2");
  EXPECT_EQ(chain.joints()[0].type, JointType::kRevolute);
}

TEST(KinematicsPlanarChain, ForwardKinematicsMatchesClosedForm) {
  const Chain chain = planar();
  ChainData data = chain.make_data();
  const int tool = chain.tip_frame(), marker = chain.frame_index("tool_marker");
  const int link3 = chain.frame_index("link3");
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < kNumCases; ++i) {
    const Eigen::VectorXd q = test::random_configuration(chain, rng);
    chain.forward(q, data);
    const double a1 = q[0], a2 = q[0] + q[1], a3 = q[0] + q[1] + q[2];
    const Eigen::Vector3d elbow2(0.5 * std::cos(a1) + 0.4 * std::cos(a2),
                                 0.5 * std::sin(a1) + 0.4 * std::sin(a2), 0.1);
    const Eigen::Vector3d tip = elbow2 + 0.3 * Eigen::Vector3d(std::cos(a3), std::sin(a3), 0.0);
    const Eigen::Vector3d marker_p = tip + 0.05 * Eigen::Vector3d(-std::sin(a3), std::cos(a3), 0.0);
    const Eigen::Matrix3d yaw = Eigen::AngleAxisd(a3, Eigen::Vector3d::UnitZ()).toRotationMatrix();

    EXPECT_LT((chain.frame_pose(tool, data).translation() - tip).norm(), kClosedFormTol);
    EXPECT_LT((chain.frame_pose(tool, data).linear() - yaw).norm(), kClosedFormTol);
    EXPECT_LT((chain.frame_pose(marker, data).translation() - marker_p).norm(), kClosedFormTol);
    EXPECT_LT((chain.frame_pose(link3, data).translation() - elbow2).norm(), kClosedFormTol);
    EXPECT_LT((chain.pose(q, "tool").matrix() - chain.frame_pose(tool, data).matrix()).norm(),
              kClosedFormTol);
  }
}

TEST(KinematicsPlanarChain, JacobianMatchesClosedForm) {
  // planar 3R: J_v column j = z x (p - o_j), J_w column j = z
  const Chain chain = planar();
  ChainData data = chain.make_data();
  Eigen::Matrix<double, 6, -1> jac(6, 3);
  const Eigen::VectorXd q = Eigen::Vector3d(0.3, -0.7, 1.1);
  chain.forward(q, data);
  chain.jacobian(chain.tip_frame(), data, jac);
  const double a1 = q[0], a2 = a1 + q[1], a3 = a2 + q[2];
  Eigen::Matrix<double, 6, 3> expected = Eigen::Matrix<double, 6, 3>::Zero();
  expected(0, 0) = -0.5 * std::sin(a1) - 0.4 * std::sin(a2) - 0.3 * std::sin(a3);
  expected(1, 0) = 0.5 * std::cos(a1) + 0.4 * std::cos(a2) + 0.3 * std::cos(a3);
  expected(0, 1) = -0.4 * std::sin(a2) - 0.3 * std::sin(a3);
  expected(1, 1) = 0.4 * std::cos(a2) + 0.3 * std::cos(a3);
  expected(0, 2) = -0.3 * std::sin(a3);
  expected(1, 2) = 0.3 * std::cos(a3);
  expected.row(5).setOnes();
  EXPECT_LT((jac - expected).norm(), kClosedFormTol);

  // a frame moved by the first joint only has zero columns beyond it
  chain.jacobian(chain.frame_index("link1"), data, jac);
  EXPECT_EQ(chain.frame_n_moving_joints(chain.frame_index("link1")), 1);
  EXPECT_TRUE(jac.rightCols(2).isZero(0.0));
}

// Central differences of the position (with a point offset) and orientation of every frame.
void check_jacobian_by_finite_differences(const Chain& chain, int num_cases) {
  ChainData data = chain.make_data();
  Eigen::Matrix<double, 6, -1> jac(6, chain.n_joints()), fd(6, chain.n_joints());
  std::mt19937_64 rng(kSeed);
  const Eigen::Vector3d offset(0.03, -0.02, 0.05);  // [m] in the frame
  for (int i = 0; i < num_cases; ++i) {
    const Eigen::VectorXd q = test::random_configuration(chain, rng);
    for (int f = 0; f < chain.n_frames(); ++f) {
      chain.forward(q, data);
      chain.jacobian(f, data, jac, offset);
      for (int j = 0; j < chain.n_joints(); ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += kFdStep;
        qm[j] -= kFdStep;
        chain.forward(qp, data);
        const Eigen::Isometry3d tp = chain.frame_pose(f, data);
        chain.forward(qm, data);
        const Eigen::Isometry3d tm = chain.frame_pose(f, data);
        fd.block<3, 1>(0, j) = (tp * offset - tm * offset) / (2.0 * kFdStep);
        fd.block<3, 1>(3, j) =
            test::rotation_difference(tp.linear(), tm.linear()) / (2.0 * kFdStep);
      }
      EXPECT_LT((jac - fd).cwiseAbs().maxCoeff(), kFdTol)
          << chain.source_name() << " frame " << chain.frame_name(f) << " case " << i;
    }
  }
}

TEST(KinematicsJacobian, MatchesFiniteDifferencesOnMixedJointTypes) {
  const Chain chain = Chain::from_urdf_file(kTestdata + "mixed.urdf", "root", "tip");
  ASSERT_EQ(chain.n_joints(), 4);
  EXPECT_EQ(chain.joints()[0].type, JointType::kPrismatic);
  EXPECT_EQ(chain.joints()[1].type, JointType::kContinuous);
  check_jacobian_by_finite_differences(chain, 50);
}

TEST(KinematicsJacobian, MatchesFiniteDifferencesOnTiagoSkeleton) {
  const Chain chain =
      Chain::from_urdf_file(test::kTiagoSkeleton, "base_footprint", "gripper_grasping_frame");
  check_jacobian_by_finite_differences(chain, 20);
}

TEST(KinematicsMixedChain, ContinuousJointIsUnbounded) {
  const Chain chain = Chain::from_urdf_file(kTestdata + "mixed.urdf", "root", "tip");
  EXPECT_EQ(chain.lower_limits()[1], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(chain.upper_limits()[1], std::numeric_limits<double>::infinity());
  EXPECT_EQ(chain.velocity_limits()[1], 3.0);
  EXPECT_EQ(chain.effort_limits()[1], 5.0);
}

TEST(KinematicsMixedChain, FixedFramesComposeUrdfOrigins) {
  // a_fixed = a * origin(a_fix); compare with an independent composition from the URDF numbers
  const Chain chain = Chain::from_urdf_file(kTestdata + "mixed.urdf", "root", "tip");
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.1, 0.2, 0.3, 0.4).finished();
  auto rpy = [](double r, double p, double y) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()));
  };
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  a.linear() = rpy(0.3, -0.2, 0.1);
  a.translation() = Eigen::Vector3d(0.1, -0.2, 0.3) +
                    0.1 * a.linear() * Eigen::Vector3d(0.2, 0.3, 1).normalized();
  Eigen::Isometry3d fix = Eigen::Isometry3d::Identity();
  fix.linear() = rpy(1.0, 0.2, -0.7);
  fix.translation() = Eigen::Vector3d(0.05, 0.1, 0.2);
  EXPECT_LT((chain.pose(q, "a").matrix() - a.matrix()).norm(), kClosedFormTol);
  EXPECT_LT((chain.pose(q, "a_fixed").matrix() - (a * fix).matrix()).norm(), kClosedFormTol);
}

TEST(KinematicsChainErrors, MissingFile) {
  const std::string path = kTestdata + "no_such_robot.urdf";
  expect_error([&] { Chain::from_urdf_file(path, "base", "tool"); }, {path, "cannot open"});
}

TEST(KinematicsChainErrors, MalformedUrdfNamesFileAndParserMessage) {
  const std::string path = kTestdata + "malformed.urdf";
  expect_error([&] { Chain::from_urdf_file(path, "base", "arm"); }, {path, "malformed URDF: "});
  expect_error(
      [] {
        Chain::from_urdf_string("<robot name='x'><link name='a'></robot>", "a", "b", "x.urdf");
      },
      {"x.urdf: malformed URDF"});
}

TEST(KinematicsChainErrors, UnknownLinks) {
  const std::string path = kTestdata + "planar3.urdf";
  expect_error([&] { Chain::from_urdf_file(path, "foo", "tool"); },
               {path + ": unknown link 'foo'", "root"});
  expect_error([&] { Chain::from_urdf_file(path, "base", "bar"); },
               {path + ": unknown link 'bar'", "tip"});
  const Chain chain = planar();
  expect_error([&] { chain.frame_index("baz"); }, {path + ": unknown link 'baz'"});
}

TEST(KinematicsChainErrors, ChainThatDoesNotConnect) {
  const std::string path = kTestdata + "planar3.urdf";
  // tip in another branch
  expect_error([&] { Chain::from_urdf_file(path, "link3", "branch_link"); },
               {path, "'branch_link'", "not a descendant", "'link3'"});
  // root below tip
  expect_error([&] { Chain::from_urdf_file(path, "tool", "base"); },
               {path, "'base'", "not a descendant", "'tool'"});
  // a link of the other branch is not a frame of the arm chain, and the message says why
  const Chain chain = planar();
  expect_error([&] { chain.frame_index("branch_link"); },
               {path, "'branch_link'", "'branch_joint'"});
}

TEST(KinematicsChainErrors, NonFiniteConfigurationNamesJointAndValue) {
  const Chain chain = planar();
  const Eigen::VectorXd q = Eigen::Vector3d(0.0, std::nan(""), 0.0);
  expect_error([&] { chain.pose(q, "tool"); }, {"planar3.urdf", "'joint2'", "nan"});
  expect_error([&] { chain.pose(Eigen::VectorXd::Zero(2), "tool"); }, {"expected 3", "got 2"});
}

TEST(KinematicsChainErrors, UnsupportedJointTypeAndBadLimits) {
  const std::string floating = R"(<robot name="f"><link name="a"/><link name="b"/>
    <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
  expect_error([&] { Chain::from_urdf_string(floating, "a", "b", "f.urdf"); },
               {"f.urdf", "'free'", "unsupported"});
  const std::string inverted = R"(<robot name="g"><link name="a"/><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" velocity="1" effort="1"/></joint></robot>)";
  expect_error([&] { Chain::from_urdf_string(inverted, "a", "b", "g.urdf"); },
               {"g.urdf", "'j'", "lower limit 1", "upper limit -1"});
}

}  // namespace
}  // namespace furrow::kinematics

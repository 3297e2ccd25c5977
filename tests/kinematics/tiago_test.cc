// Tiago chain (base_footprint -> gripper_grasping_frame, torso + 7 arm joints): kinematic facts
// from shared/notes/tiago.md, Jacobian, IK round trips and trajectories under joint limits.
// Runs on models/tiago/tiago.urdf (the real model) and on the testdata skeleton written from
// the notes' joint table; the model case is skipped while the model file does not exist.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "furrow/kinematics/chain.h"
#include "furrow/kinematics/ik.h"
#include "furrow/planner/error.h"
#include "test_util.h"

namespace furrow::kinematics {
namespace {

using ::testing::HasSubstr;

constexpr std::uint64_t kSeed = 7;
constexpr double kFactTol = 1e-6;  // tiago.md positions are given to 1e-5..1e-6 [m]
constexpr int kNumRoundTrips = 1000;
constexpr double kRoundTripSolvedFraction = 0.99;
constexpr double kRoundTripPositionTol = 1e-3;     // [m]
constexpr double kRoundTripOrientationTol = 1e-2;  // [rad]
constexpr double kFdStep = 1e-6;                   // [rad]/[m]
const double kFdTol = std::sqrt(kFdStep);

const char* kRoot = "base_footprint";
const char* kTip = "gripper_grasping_frame";

class TiagoTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(test::file_exists(GetParam())) << GetParam() << " is missing";
  }
  Chain load() const { return Chain::from_urdf_file(GetParam(), kRoot, kTip); }
};

TEST_P(TiagoTest, JointsAndLimitsMatchTheNotes) {
  const Chain chain = load();
  const std::vector<std::string> names{"torso_lift_joint", "arm_1_joint", "arm_2_joint",
                                       "arm_3_joint",      "arm_4_joint", "arm_5_joint",
                                       "arm_6_joint",      "arm_7_joint"};
  ASSERT_EQ(chain.joint_names(), names);
  // tiago.md Sec. 2
  const double lower[] = {
      0, 0, -1.570796327, -3.534291735, -0.392699082, -2.094395102, -1.413716694, -2.094395102};
  const double upper[] = {0.35,        2.748893572, 1.090830782, 1.570796327,
                          2.356194490, 2.094395102, 1.413716694, 2.094395102};
  for (int j = 0; j < 8; ++j) {
    EXPECT_NEAR(chain.lower_limits()[j], lower[j], 1e-8) << names[static_cast<std::size_t>(j)];
    EXPECT_NEAR(chain.upper_limits()[j], upper[j], 1e-8) << names[static_cast<std::size_t>(j)];
  }
  EXPECT_EQ(chain.joints()[0].type, JointType::kPrismatic);
  EXPECT_NEAR(chain.velocity_limits()[0], 0.07, 1e-12);
  EXPECT_NEAR(chain.effort_limits()[1], 43.0, 1e-12);
}

TEST_P(TiagoTest, FramesAtZeroMatchTheNotes) {
  // tiago.md Sec. 1: gripper_grasping_frame at (0.11405, -0.93108, 0.7065 + q_t), arm_tool_link
  // at (0.11405, -0.7805, 0.7065 + q_t), arm_1_link at (0.09305, 0.014, 0.7375 + q_t).
  // The notes round the grasp frame's y: exactly -0.7805 - 0.150575 = -0.931075 (Sec. 2: "in
  // arm_tool_link the grasp frame is at (0.150575, 0, 0)"), so we test the unrounded value.
  constexpr double kGraspY = -0.7805 - 0.150575;
  const Chain chain = load();
  for (const double q_t : {0.0, 0.1, 0.2, 0.35}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
    q[0] = q_t;
    EXPECT_LT((chain.pose(q, kTip).translation() - Eigen::Vector3d(0.11405, kGraspY, 0.7065 + q_t))
                  .norm(),
              kFactTol)
        << "q_t = " << q_t;
    EXPECT_LT((chain.pose(q, "arm_tool_link").translation() -
               Eigen::Vector3d(0.11405, -0.7805, 0.7065 + q_t))
                  .norm(),
              kFactTol);
    EXPECT_LT(
        (chain.pose(q, "arm_1_link").translation() - Eigen::Vector3d(0.09305, 0.014, 0.7375 + q_t))
            .norm(),
        kFactTol);
    EXPECT_LT((chain.pose(q, "torso_lift_link").translation() -
               Eigen::Vector3d(-0.062, 0.0, 0.8885 + q_t))
                  .norm(),
              kFactTol);
  }
}

TEST_P(TiagoTest, GraspFrameXAxisIsArm7Z) {
  // tiago.md Sec. 2: "the grasp frame's x axis = arm_7 +z (the approach direction)"
  const Chain chain = load();
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd q = test::random_configuration(chain, rng);
    const Eigen::Vector3d x = chain.pose(q, kTip).linear().col(0);
    const Eigen::Vector3d z7 = chain.pose(q, "arm_7_link").linear().col(2);
    EXPECT_LT((x - z7).norm(), 1e-4);  // the URDF writes pi/2 as 1.5708
  }
}

TEST_P(TiagoTest, JacobianMatchesFiniteDifferences) {
  const Chain chain = load();
  ChainData data = chain.make_data();
  Eigen::Matrix<double, 6, -1> jac(6, 8), fd(6, 8);
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = test::random_configuration(chain, rng);
    chain.forward(q, data);
    chain.jacobian(chain.tip_frame(), data, jac);
    for (int j = 0; j < 8; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += kFdStep;
      qm[j] -= kFdStep;
      const Eigen::Isometry3d tp = chain.pose(qp, kTip), tm = chain.pose(qm, kTip);
      fd.block<3, 1>(0, j) = (tp.translation() - tm.translation()) / (2 * kFdStep);
      fd.block<3, 1>(3, j) = test::rotation_difference(tp.linear(), tm.linear()) / (2 * kFdStep);
    }
    EXPECT_LT((jac - fd).cwiseAbs().maxCoeff(), kFdTol) << "case " << i;
  }
}

TEST_P(TiagoTest, IkRoundTripFromHomeOnRandomPoses) {
  // random in-limit q -> FK pose -> IK from home -> FK: >= 99 % within 1 mm and 0.01 rad,
  // and no returned configuration outside the limits
  const Chain chain = load();
  IkSolver ik(chain, kTip);
  Eigen::VectorXd home(8);
  home << 0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0;  // Menagerie "home" keyframe
  std::mt19937_64 rng(kSeed);
  Eigen::VectorXd q_sol(8);
  int solved = 0, outside = 0, restarts = 0;
  for (int i = 0; i < kNumRoundTrips; ++i) {
    const Eigen::VectorXd q = test::random_configuration(chain, rng);
    const Eigen::Isometry3d target = chain.pose(q, kTip);
    const IkStatus status = ik.solve(target, home, q_sol);
    restarts += status.restarts;
    ASSERT_TRUE(chain.within_limits(q_sol)) << "case " << i << ": q = " << q_sol.transpose();
    outside += chain.within_limits(q_sol) ? 0 : 1;
    const Eigen::Isometry3d reached = chain.pose(q_sol, kTip);
    const double dp = (reached.translation() - target.translation()).norm();
    const double dr = test::rotation_difference(reached.linear(), target.linear()).norm();
    EXPECT_EQ(status.success, dp <= ik.options().position_tolerance * (1 + 1e-9) &&
                                  dr <= ik.options().orientation_tolerance * (1 + 1e-9))
        << "status disagrees with FK, case " << i;
    EXPECT_NEAR(status.position_residual, dp, 1e-12);
    if (dp <= kRoundTripPositionTol && dr <= kRoundTripOrientationTol) ++solved;
  }
  EXPECT_EQ(outside, 0);
  EXPECT_GE(solved, static_cast<int>(std::ceil(kRoundTripSolvedFraction * kNumRoundTrips)));
  RecordProperty("solved", solved);
  RecordProperty("restarts", restarts);
  std::printf("round trip: %d / %d solved, %d restarts in total\n", solved, kNumRoundTrips,
              restarts);
}

TEST_P(TiagoTest, TrajectoryIkWithWarmStarts) {
  // a smooth, reachable pose path: FK of a smooth joint path around the Menagerie "home"
  // keyframe (200 samples); IK sees only the poses
  const Chain chain = load();
  IkSolver ik(chain, kTip);
  Eigen::VectorXd q0(8), a(8), b(8);
  q0 << 0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0;
  a << 0.1, 0.5, 0.3, -0.4, -0.3, 0.5, -0.4, 0.8;
  b << 0.05, -0.2, 0.4, 0.3, 0.4, -0.3, 0.2, -0.5;
  constexpr int kSamples = 200;
  std::vector<Eigen::Isometry3d> path;
  Eigen::VectorXd q_prev = q0;
  double reference_step = 0.0;  // largest |q_k - q_k-1|_inf of the joint path [rad]/[m]
  for (int k = 0; k < kSamples; ++k) {
    const double phi = 2.0 * M_PI * k / (kSamples - 1);
    const Eigen::VectorXd q = (q0 + std::sin(phi) * a + (1.0 - std::cos(phi)) * b)
                                  .cwiseMax(chain.lower_limits())
                                  .cwiseMin(chain.upper_limits());
    path.push_back(chain.pose(q, kTip));
    reference_step = std::max(reference_step, (q - q_prev).lpNorm<Eigen::Infinity>());
    q_prev = q;
  }
  Eigen::MatrixXd q_path;
  const TrajectoryIkResult result = ik.solve_trajectory(path, q0, q_path);
  EXPECT_TRUE(result.success);
  EXPECT_EQ(result.first_failed_sample, -1);
  EXPECT_EQ(result.n_failed, 0);
  ASSERT_EQ(q_path.cols(), kSamples);
  // warm starts keep the joint path continuous (no restart jumps to another IK branch); the
  // solution differs from the reference path in the 2 redundant DoF, hence the margin
  int restarts = 0;
  for (const IkStatus& st : result.samples) restarts += st.restarts;
  EXPECT_EQ(restarts, 0);
  EXPECT_LT(result.max_joint_step, 10.0 * reference_step);
  // and converge in a few iterations per sample
  EXPECT_LT(result.total_iterations, 5 * kSamples);
  for (int k = 0; k < kSamples; ++k) {
    ASSERT_TRUE(chain.within_limits(q_path.col(k))) << "sample " << k;
    const Eigen::Isometry3d reached = chain.pose(q_path.col(k), kTip);
    EXPECT_LE((reached.translation() - path[k].translation()).norm(),
              ik.options().position_tolerance * (1 + 1e-9));
    EXPECT_LE(test::rotation_difference(reached.linear(), path[k].linear()).norm(),
              ik.options().orientation_tolerance * (1 + 1e-9));
  }
}

TEST_P(TiagoTest, TrajectoryIkReportsFirstUnreachableSample) {
  const Chain chain = load();
  IkOptions options;
  options.max_restarts = 3;  // the unreachable samples cannot be solved anyway
  IkSolver ik(chain, kTip, options);
  const Eigen::VectorXd q0 = ik.posture();
  const Eigen::Isometry3d start = chain.pose(q0, kTip);
  std::vector<Eigen::Isometry3d> path(30, start);
  for (int k = 0; k < 30; ++k) path[k].translation().z() += 0.002 * k;
  for (int k = 12; k < 15; ++k) path[k].translation() = Eigen::Vector3d(3.0, 0.0, 1.0);  // 3 m out
  Eigen::MatrixXd q_path;
  const TrajectoryIkResult result = ik.solve_trajectory(path, q0, q_path);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.first_failed_sample, 12);
  EXPECT_EQ(result.n_failed, 3);
  EXPECT_TRUE(result.samples[15].success);
  EXPECT_GT(result.max_position_residual, 1.0);
  for (int k = 0; k < 30; ++k) EXPECT_TRUE(chain.within_limits(q_path.col(k))) << "sample " << k;
}

TEST_P(TiagoTest, IkIsDeterministic) {
  const Chain chain = load();
  std::mt19937_64 rng(kSeed);
  std::vector<Eigen::Isometry3d> targets;
  for (int i = 0; i < 20; ++i)
    targets.push_back(chain.pose(test::random_configuration(chain, rng), kTip));
  targets.push_back(Eigen::Isometry3d(Eigen::Translation3d(2.0, 2.0, 2.0)));  // unreachable
  Eigen::MatrixXd a(8, 21), b(8, 21);
  IkSolver ik_a(chain, kTip), ik_b(chain, kTip);
  for (int i = 0; i < 21; ++i) {
    ik_a.solve(targets[i], ik_a.posture(), a.col(i));
  }
  for (int i = 0; i < 21; ++i) {
    ik_b.solve(targets[i], ik_b.posture(), b.col(i));
  }
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * 8 * 21), 0);
}

TEST_P(TiagoTest, BranchesAreNotOnTheChain) {
  const std::string path = GetParam();
  try {
    Chain::from_urdf_file(path, "gripper_right_finger_link", "gripper_left_finger_link");
    ADD_FAILURE() << "expected furrow::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("'gripper_left_finger_link' is not a descendant"));
    EXPECT_THAT(e.what(), HasSubstr("'gripper_right_finger_link'"));
  }
  const Chain chain = load();
  try {
    chain.frame_index("gripper_left_finger_link");
    ADD_FAILURE() << "expected furrow::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'gripper_left_finger_joint'"));
  }
}

TEST_P(TiagoTest, NonFiniteTargetThrowsNamingTheValue) {
  const Chain chain = load();
  IkSolver ik(chain, kTip);
  Eigen::VectorXd q(8);
  Eigen::Isometry3d target = chain.pose(ik.posture(), kTip);
  target.translation().y() = std::nan("");
  try {
    ik.solve(target, ik.posture(), q);
    ADD_FAILURE() << "expected furrow::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'gripper_grasping_frame'"));
    EXPECT_THAT(e.what(), HasSubstr("nan"));
  }
  std::vector<Eigen::Isometry3d> path(5, chain.pose(ik.posture(), kTip));
  path[3].translation().x() = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd q_path;
  try {
    ik.solve_trajectory(path, ik.posture(), q_path);
    ADD_FAILURE() << "expected furrow::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("sample 3"));
    EXPECT_THAT(e.what(), HasSubstr("inf"));
  }
}

INSTANTIATE_TEST_SUITE_P(Kinematics, TiagoTest,
                         ::testing::Values(test::kTiagoModel, test::kTiagoSkeleton),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param == test::kTiagoModel ? std::string("Model")
                                                                        : std::string("Skeleton");
                         });

}  // namespace
}  // namespace furrow::kinematics

// IK on small chains and the box QP: limits are never left, unreachable targets, posture pull,
// position-only mode, option and input validation.

#include "furrow/kinematics/ik.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "furrow/kinematics/box_qp.h"
#include "furrow/planner/error.h"
#include "test_util.h"

namespace furrow::kinematics {
namespace {

using ::testing::HasSubstr;

constexpr std::uint64_t kSeed = 11;
constexpr int kNumCases = 300;
constexpr double kKktTol = 1e-9;  // stationarity / complementarity of the box QP [-]

Chain planar() { return Chain::from_urdf_file(test::kTestdata + "planar3.urdf", "base", "tool"); }

TEST(KinematicsBoxQp, SatisfiesKktConditionsOnRandomProblems) {
  // x* is optimal iff l <= x <= u and each gradient entry is 0 (free), >= 0 (at l), <= 0 (at u)
  std::mt19937_64 rng(kSeed);
  constexpr int n = 8;
  BoxQpWorkspace ws(n);
  int active = 0;
  for (int c = 0; c < kNumCases; ++c) {
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < a.size(); ++i) a.data()[i] = 2.0 * test::uniform01(rng) - 1.0;
    const Eigen::MatrixXd h = a * a.transpose() + 1e-2 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd g(n), lower(n), upper(n);
    for (int i = 0; i < n; ++i) {
      g[i] = 4.0 * test::uniform01(rng) - 2.0;
      lower[i] = -test::uniform01(rng);
      upper[i] = test::uniform01(rng);
    }
    lower[0] = -std::numeric_limits<double>::infinity();  // unbounded entries are allowed
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    const BoxQpResult result = solve_box_qp(h, g, lower, upper, x, ws);
    EXPECT_TRUE(result.converged) << "case " << c;
    const Eigen::VectorXd grad = h * x + g;
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(x[i], lower[i]);
      ASSERT_LE(x[i], upper[i]);
      if (x[i] == lower[i]) {
        EXPECT_GE(grad[i], -kKktTol);
        ++active;
      } else if (x[i] == upper[i]) {
        EXPECT_LE(grad[i], kKktTol);
        ++active;
      } else {
        EXPECT_NEAR(grad[i], 0.0, kKktTol) << "case " << c << " entry " << i;
      }
    }
  }
  EXPECT_GT(active, kNumCases);  // the problems do exercise the bounds
}

TEST(KinematicsBoxQp, UnconstrainedOptimumWhenBoxIsInactive) {
  const Eigen::Matrix2d h = (Eigen::Matrix2d() << 2.0, 0.5, 0.5, 1.0).finished();
  const Eigen::Vector2d g(-1.0, 0.3);
  BoxQpWorkspace ws(2);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  const Eigen::VectorXd big = Eigen::Vector2d::Constant(10.0);
  solve_box_qp(h, g, -big, big, x, ws);
  EXPECT_LT((x - h.llt().solve(-g)).norm(), 1e-12);
}

TEST(KinematicsIk, PlanarPositionTargetsFromForwardKinematics) {
  const Chain chain = planar();
  IkSolver ik(chain, "tool");
  std::mt19937_64 rng(kSeed);
  Eigen::VectorXd q(3);
  for (int c = 0; c < kNumCases; ++c) {
    const Eigen::Vector3d target =
        chain.pose(test::random_configuration(chain, rng), "tool").translation();
    const IkStatus status = ik.solve_position(target, Eigen::VectorXd::Zero(3), q);
    ASSERT_TRUE(chain.within_limits(q));
    EXPECT_TRUE(status.success) << "case " << c;
    EXPECT_LE((chain.pose(q, "tool").translation() - target).norm(),
              ik.options().position_tolerance * (1 + 1e-9));
    EXPECT_EQ(status.orientation_residual, 0.0);
  }
}

TEST(KinematicsIk, UnreachableTargetStaysInLimitsAndReportsResidual) {
  // the planar arm reaches 1.2 m from joint1; a point 2 m out leaves 0.8 m
  const Chain chain = planar();
  IkSolver ik(chain, "tool");
  Eigen::VectorXd q(3);
  const IkStatus status =
      ik.solve_position(Eigen::Vector3d(2.0, 0.0, 0.1), Eigen::VectorXd::Zero(3), q);
  EXPECT_FALSE(status.success);
  EXPECT_TRUE(chain.within_limits(q));
  EXPECT_NEAR(status.position_residual, 0.8, 1e-6);
  EXPECT_EQ(status.restarts, ik.options().max_restarts);
}

TEST(KinematicsIk, TargetsBeyondTheJointLimitsAreNotReachedByLeavingThem) {
  // joint1 in [-3, 3] rad: the straight arm pointing to -x (joint1 = pi) is just outside, so the
  // target at full reach on -x is unreachable; the best in-limit residual is found by a grid
  const Chain chain = planar();
  IkSolver ik(chain, "tool");
  Eigen::VectorXd q(3);
  const Eigen::Vector3d target(-1.2, 0.0, 0.1);
  const IkStatus status = ik.solve_position(target, Eigen::VectorXd::Zero(3), q);
  EXPECT_TRUE(chain.within_limits(q));
  EXPECT_FALSE(status.success);
  constexpr int kGrid = 80;          // per joint
  constexpr double kGridTol = 2e-3;  // [m]: the grid's own error at spacing ~0.07 rad
  double grid_best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd g(3);
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      for (int k = 0; k <= kGrid; ++k) {
        g << -3.0 + 6.0 * i / kGrid, -2.5 + 5.0 * j / kGrid, -2.5 + 5.0 * k / kGrid;
        const double a1 = g[0], a2 = a1 + g[1], a3 = a2 + g[2];
        const Eigen::Vector2d p(0.5 * std::cos(a1) + 0.4 * std::cos(a2) + 0.3 * std::cos(a3),
                                0.5 * std::sin(a1) + 0.4 * std::sin(a2) + 0.3 * std::sin(a3));
        grid_best = std::min(grid_best, (p - target.head<2>()).norm());
      }
    }
  }
  EXPECT_GT(status.position_residual, 0.0);
  EXPECT_LE(status.position_residual, grid_best + kGridTol);
}

TEST(KinematicsIk, SeedOutsideLimitsIsProjected) {
  const Chain chain = planar();
  IkSolver ik(chain, "tool");
  Eigen::VectorXd q(3);
  const Eigen::Vector3d target = chain.pose(Eigen::Vector3d(0.5, 0.5, 0.5), "tool").translation();
  const IkStatus status = ik.solve_position(target, Eigen::Vector3d(10.0, -10.0, 10.0), q);
  EXPECT_TRUE(status.success);
  EXPECT_TRUE(chain.within_limits(q));
}

TEST(KinematicsIk, PosturePullDriftsRedundantDofTowardThePosture) {
  // the planar arm's position task (z fixed) leaves one redundant DoF. Holding one target for
  // 300 warm-started samples, the pull moves q toward the posture, at most max_posture_step
  // per sample, while every sample stays solved
  const Chain chain = planar();
  IkSolver ik(chain, "tool");
  const Eigen::Vector3d posture(0.3, 1.2, 1.2);
  ik.set_posture(posture);
  const Eigen::Vector3d seed(-0.8, 0.9, -0.6);
  const Eigen::Vector3d target = chain.pose(seed, "tool").translation();
  Eigen::Matrix3Xd path(3, 300);
  path.colwise() = target;
  Eigen::MatrixXd q_path;
  const TrajectoryIkResult result = ik.solve_trajectory_position(path, seed, q_path);
  EXPECT_TRUE(result.success);
  EXPECT_LE(result.max_joint_step, 2.0 * ik.options().max_posture_step);
  // q reaches the configuration on the self-motion manifold nearest the posture: a local
  // minimum of |q - posture| there, so no further pull is possible
  const double start = (seed - posture).norm(), end = (q_path.col(299) - posture).norm();
  EXPECT_LT(end, 0.8 * start);
  EXPECT_LT((q_path.col(299) - q_path.col(298)).norm(), 1e-3);

  // without the pull the joints do not move at all
  IkOptions off;
  off.posture_gain = 0.0;
  IkSolver still(chain, "tool", off);
  const TrajectoryIkResult r2 = still.solve_trajectory_position(path, seed, q_path);
  EXPECT_TRUE(r2.success);
  EXPECT_EQ(r2.max_joint_step, 0.0);
}

TEST(KinematicsIk, PoseTargetsOnMixedChainWithContinuousJoint) {
  // 4 DoF cannot reach arbitrary poses, but FK poses are reachable
  const Chain chain = Chain::from_urdf_file(test::kTestdata + "mixed.urdf", "root", "tip");
  IkSolver ik(chain, "tip");
  std::mt19937_64 rng(kSeed);
  Eigen::VectorXd q(4);
  int solved = 0;
  for (int c = 0; c < 100; ++c) {
    const Eigen::Isometry3d target = chain.pose(test::random_configuration(chain, rng), "tip");
    solved += ik.solve(target, Eigen::VectorXd::Zero(4), q).success ? 1 : 0;
    ASSERT_TRUE(chain.within_limits(q));
  }
  EXPECT_GE(solved, 99);
}

TEST(KinematicsIk, ToolOffsetMovesTheControlledPoint) {
  const Chain chain = planar();
  IkSolver ik(chain, "link3");
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation() = Eigen::Vector3d(0.3, 0.0, 0.0);  // link3 + offset == tool
  ik.set_tool_offset(offset);
  const Eigen::Vector3d target = chain.pose(Eigen::Vector3d(0.4, -0.3, 0.9), "tool").translation();
  Eigen::VectorXd q(3);
  ASSERT_TRUE(ik.solve_position(target, Eigen::VectorXd::Zero(3), q).success);
  EXPECT_LE((chain.pose(q, "tool").translation() - target).norm(), ik.options().position_tolerance);
}

TEST(KinematicsIk, InvalidInputThrowsNamingTheValue) {
  const Chain chain = planar();
  IkSolver ik(chain, "tool");
  Eigen::VectorXd q(3);
  auto message = [](auto fn) {
    try {
      fn();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(
      message([&] { ik.solve_position(Eigen::Vector3d(0.1, std::nan(""), 0.0), q, q); }),
      HasSubstr("planar3.urdf: IK target for frame 'tool': position (0.1, nan, 0) is not finite"));
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.linear()(0, 0) = 2.0;
  EXPECT_THAT(message([&] { ik.solve(bad, Eigen::VectorXd::Zero(3), q); }),
              HasSubstr("not a rotation matrix"));
  EXPECT_THAT(
      message([&] { ik.solve_position(Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(2), q); }),
      HasSubstr("expected 3 joint values, got 2"));
  EXPECT_THAT(message([&] {
                ik.solve_position(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, INFINITY), q);
              }),
              HasSubstr("joint 'joint3' value inf"));
  IkOptions o;
  o.position_tolerance = -1.0;
  EXPECT_THAT(message([&] { IkSolver(chain, "tool", o); }), HasSubstr("position_tolerance = -1"));
  EXPECT_THAT(message([&] { IkSolver(chain, "branch_link"); }), HasSubstr("'branch_joint'"));
  Eigen::Matrix3Xd path = Eigen::Matrix3Xd::Zero(3, 4);
  path(2, 2) = std::nan("");
  Eigen::MatrixXd q_path;
  EXPECT_THAT(
      message([&] { ik.solve_trajectory_position(path, Eigen::VectorXd::Zero(3), q_path); }),
      HasSubstr("trajectory IK sample 2"));
}

}  // namespace
}  // namespace furrow::kinematics

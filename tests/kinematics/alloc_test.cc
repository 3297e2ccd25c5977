// The hot path allocates nothing: forward, jacobian and warm-started IkSolver::solve run with
// Eigen's runtime malloc check on (this test compiles the library sources with
// EIGEN_RUNTIME_NO_MALLOC) and with a counting global operator new.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "furrow/kinematics/chain.h"
#include "furrow/kinematics/ik.h"
#include "test_util.h"

namespace {
std::atomic<long> g_news{0};
void* volatile g_sink = nullptr;  // keeps test allocations from being optimized away
}  // namespace

void* operator new(std::size_t size) {
  ++g_news;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace furrow::kinematics {
namespace {

// Runs fn with Eigen allocations forbidden (assert) and counts operator new calls.
template <typename Fn>
long count_allocations(Fn fn) {
  const long before = g_news.load();
  Eigen::internal::set_is_malloc_allowed(false);
  fn();
  Eigen::internal::set_is_malloc_allowed(true);
  return g_news.load() - before;
}

TEST(KinematicsNoAllocDeathTest, TheCheckIsLive) {
  EXPECT_DEATH(count_allocations([] {
                 Eigen::VectorXd v(100);
                 v.setZero();
               }),
               "is_malloc_allowed");
  EXPECT_GE(count_allocations([] {
              std::string s(100, 'x');
              g_sink = s.data();
            }),
            1);
}

TEST(KinematicsNoAlloc, ForwardJacobianAndWarmStartedSolve) {
  const Chain chain =
      Chain::from_urdf_file(test::kTiagoSkeleton, "base_footprint", "gripper_grasping_frame");
  ChainData data = chain.make_data();
  Eigen::Matrix<double, 6, -1> jac(6, chain.n_joints());
  IkSolver ik(chain, "gripper_grasping_frame");
  Eigen::VectorXd q = ik.posture(), q_out(chain.n_joints());
  const int frame = chain.tip_frame();
  Eigen::Isometry3d target = chain.pose(q, "gripper_grasping_frame");
  target.translation().z() += 0.002;
  Eigen::Isometry3d unreachable = Eigen::Isometry3d::Identity();
  unreachable.translation() = Eigen::Vector3d(3.0, 0.0, 1.0);
  IkStatus status, failed;
  const long n = count_allocations([&] {
    chain.forward(q, data);
    chain.jacobian(frame, data, jac, Eigen::Vector3d(0.01, 0.0, 0.0));
    status = ik.solve(target, q, q_out);
    failed = ik.solve(unreachable, q, q_out);  // restarts too
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(status.success);
  EXPECT_FALSE(failed.success);
}

}  // namespace
}  // namespace furrow::kinematics

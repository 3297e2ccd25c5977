// furrow_kinematics benchmarks on the Tiago chain base_footprint -> gripper_grasping_frame
// (torso + 7 arm joints): FK, Jacobian, and the per-sample cost of trajectory IK (one
// warm-started solve per sample, a small step from the previous one). Uses
// models/tiago/tiago.urdf, or the testdata skeleton while the model does not exist.

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "furrow/kinematics/chain.h"
#include "furrow/kinematics/ik.h"

namespace {

using furrow::kinematics::Chain;
using furrow::kinematics::ChainData;
using furrow::kinematics::IkOptions;
using furrow::kinematics::IkSolver;
using furrow::kinematics::IkStatus;

constexpr const char* kTip = "gripper_grasping_frame";

const Chain& tiago() {
  static const Chain chain = [] {
    const std::string model = std::string(FURROW_MODEL_DIR) + "/tiago/tiago.urdf";
    const std::string skeleton =
        std::string(FURROW_MODEL_DIR) + "/../tests/testdata/kinematics/tiago_skeleton.urdf";
    return Chain::from_urdf_file(std::ifstream(model).good() ? model : skeleton, "base_footprint",
                                 kTip);
  }();
  return chain;
}

Eigen::VectorXd home() {
  Eigen::VectorXd q(8);
  q << 0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0;  // Menagerie "home" keyframe
  return q;
}

// n poses along a smooth closed joint path around home (a loop of period n samples)
std::vector<Eigen::Isometry3d> smooth_path(const Chain& chain, int n) {
  Eigen::VectorXd a(8), b(8);
  a << 0.1, 0.5, 0.3, -0.4, -0.3, 0.5, -0.4, 0.8;
  b << 0.05, -0.2, 0.4, 0.3, 0.4, -0.3, 0.2, -0.5;
  std::vector<Eigen::Isometry3d> path;
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * M_PI * k / n;
    const Eigen::VectorXd q = (home() + std::sin(phi) * a + (1.0 - std::cos(phi)) * b)
                                  .cwiseMax(chain.lower_limits())
                                  .cwiseMin(chain.upper_limits());
    path.push_back(chain.pose(q, kTip));
  }
  return path;
}

void BM_KinematicsForward(benchmark::State& state) {
  const Chain& chain = tiago();
  ChainData data = chain.make_data();
  Eigen::VectorXd q = home();
  const int tip = chain.tip_frame();
  for (auto _ : state) {
    chain.forward(q, data);
    Eigen::Isometry3d pose = chain.frame_pose(tip, data);
    benchmark::DoNotOptimize(pose);
    q[1] += 1e-9;  // defeat caching
  }
}
BENCHMARK(BM_KinematicsForward);

void BM_KinematicsForwardJacobian(benchmark::State& state) {
  const Chain& chain = tiago();
  ChainData data = chain.make_data();
  Eigen::Matrix<double, 6, -1> jac(6, chain.n_joints());
  Eigen::VectorXd q = home();
  const int tip = chain.tip_frame();
  for (auto _ : state) {
    chain.forward(q, data);
    chain.jacobian(tip, data, jac);
    benchmark::DoNotOptimize(jac.data());
    q[1] += 1e-9;
  }
}
BENCHMARK(BM_KinematicsForwardJacobian);

// One trajectory sample: FK of the previous solution, its Jacobian, and a warm-started pose IK
// solve of the next target (samples 2 mm / ~0.02 rad apart at arg(0) = 1000 samples per loop).
void BM_KinematicsTrajectorySample(benchmark::State& state) {
  const Chain& chain = tiago();
  const bool use_orientation = state.range(1) != 0;
  IkOptions options;
  options.use_orientation = use_orientation;
  IkSolver ik(chain, kTip, options);
  const std::vector<Eigen::Isometry3d> path = smooth_path(chain, static_cast<int>(state.range(0)));
  ChainData data = chain.make_data();
  Eigen::Matrix<double, 6, -1> jac(6, chain.n_joints());
  Eigen::VectorXd q = home(), q_next(8);
  // settle on the loop once so that every timed sample is a warm start
  for (const auto& t : path) ik.solve(t, q, q);
  std::size_t k = 0;
  long iterations = 0, failures = 0;
  for (auto _ : state) {
    chain.forward(q, data);
    chain.jacobian(chain.tip_frame(), data, jac);
    benchmark::DoNotOptimize(jac.data());
    const Eigen::Isometry3d& target = path[k];
    const IkStatus st = use_orientation ? ik.solve(target, q, q_next)
                                        : ik.solve_position(target.translation(), q, q_next);
    iterations += st.iterations;
    failures += st.success ? 0 : 1;
    q = q_next;
    k = (k + 1) % path.size();
  }
  state.counters["ik_iterations"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["ik_failures"] = static_cast<double>(failures);
}
BENCHMARK(BM_KinematicsTrajectorySample)
    ->ArgNames({"samples", "orientation"})
    ->Args({1000, 1})
    ->Args({1000, 0})
    ->Args({100, 1});

// Cold solve from home for FK poses of random in-limit configurations (restarts included).
void BM_KinematicsColdSolveFromHome(benchmark::State& state) {
  const Chain& chain = tiago();
  IkSolver ik(chain, kTip);
  std::vector<Eigen::Isometry3d> targets;
  std::uint64_t x = 12345;
  for (int i = 0; i < 256; ++i) {
    Eigen::VectorXd q(8);
    for (int j = 0; j < 8; ++j) {
      x = x * 6364136223846793005ULL + 1442695040888963407ULL;  // LCG, fixed sequence
      const double u = static_cast<double>(x >> 11) * 0x1.0p-53;
      q[j] = chain.lower_limits()[j] + u * (chain.upper_limits()[j] - chain.lower_limits()[j]);
    }
    targets.push_back(chain.pose(q, kTip));
  }
  const Eigen::VectorXd q0 = ik.posture();
  Eigen::VectorXd q_out(8);
  std::size_t i = 0;
  long restarts = 0;
  for (auto _ : state) {
    restarts += ik.solve(targets[i], q0, q_out).restarts;
    benchmark::DoNotOptimize(q_out.data());
    i = (i + 1) % targets.size();
  }
  state.counters["restarts"] =
      benchmark::Counter(static_cast<double>(restarts), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_KinematicsColdSolveFromHome);

}  // namespace

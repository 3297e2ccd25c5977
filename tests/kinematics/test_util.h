#pragma once
// Shared helpers of the kinematics tests: seeded, portable random configurations and poses,
// and finite-difference utilities.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <string>

#include "furrow/kinematics/chain.h"

namespace furrow::kinematics::test {

inline const std::string kTestdata = std::string(FURROW_TESTDATA_DIR) + "/kinematics/";
inline const std::string kTiagoSkeleton = kTestdata + "tiago_skeleton.urdf";
inline const std::string kTiagoModel = std::string(FURROW_MODEL_DIR) + "/tiago/tiago.urdf";

inline bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

/// Uniform in [0, 1) from a 64-bit engine, portable across standard libraries.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform in-limit configuration (n_joints); unbounded joints in [-pi, pi].
inline Eigen::VectorXd random_configuration(const Chain& chain, std::mt19937_64& rng) {
  Eigen::VectorXd q(chain.n_joints());
  for (int j = 0; j < chain.n_joints(); ++j) {
    const double lo = std::isfinite(chain.lower_limits()[j]) ? chain.lower_limits()[j] : -M_PI;
    const double hi = std::isfinite(chain.upper_limits()[j]) ? chain.upper_limits()[j] : M_PI;
    q[j] = lo + (hi - lo) * uniform01(rng);
  }
  return q;
}

/// Rotation vector log(a b^T) [rad] of two rotations.
inline Eigen::Vector3d rotation_difference(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(a * b.transpose()));
  return aa.angle() * aa.axis();
}

}  // namespace furrow::kinematics::test

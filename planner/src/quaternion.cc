#include "furrow/planner/quaternion.h"

#include <cmath>

namespace furrow::quat {

Eigen::Vector3d log(const Eigen::Quaterniond& q_in) {
  // shortest arc: w >= 0
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return v;  // first-order: log(q) = v near identity
  return v * (std::atan2(s, q.w()) / s);
}

Eigen::Quaterniond exp(const Eigen::Vector3d& r) {
  const double a = r.norm();
  if (a < 1e-12) return Eigen::Quaterniond(1.0, r.x(), r.y(), r.z()).normalized();
  const Eigen::Vector3d v = r * (std::sin(a) / a);
  return Eigen::Quaterniond(std::cos(a), v.x(), v.y(), v.z());
}

Eigen::Vector3d rotation_between(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to) {
  return 2.0 * log(to * from.conjugate());
}

Eigen::Vector3d nearest_branch(const Eigen::Vector3d& r, const Eigen::Vector3d& reference) {
  const double a = r.norm();
  if (a < 1e-12) return r;
  const Eigen::Vector3d turn = (2.0 * M_PI / a) * r;
  Eigen::Vector3d best = r;
  for (const Eigen::Vector3d& candidate : {Eigen::Vector3d(r - turn), Eigen::Vector3d(r + turn)}) {
    if ((candidate - reference).squaredNorm() < (best - reference).squaredNorm()) best = candidate;
  }
  return best;
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return rotation_between(a, b).norm();
}

}  // namespace furrow::quat

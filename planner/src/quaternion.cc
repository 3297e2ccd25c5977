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

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return rotation_between(a, b).norm();
}

}  // namespace furrow::quat

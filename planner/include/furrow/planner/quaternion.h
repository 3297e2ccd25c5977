#pragma once
/// \file quaternion.h
/// Unit-quaternion maps used by the orientation DMP (Ude et al. 2014).
///
/// Notation: q = (w, x, y, z), scalar first, as in the CSV columns qw,qx,qy,qz.
/// log maps a unit quaternion to half its rotation vector, exp is its inverse, so that
/// 2 log(q2 * conj(q1)) is the rotation vector [rad] that takes q1 to q2.

#include <Eigen/Geometry>

namespace furrow::quat {

/// Quaternion logarithm of a unit quaternion: (axis * angle / 2) (3) [rad]. Takes the
/// shortest arc: q and -q give the same result.
Eigen::Vector3d log(const Eigen::Quaterniond& q);

/// Quaternion exponential of r (3) [rad]: (cos|r|, sin|r| r/|r|), a unit quaternion.
Eigen::Quaterniond exp(const Eigen::Vector3d& r);

/// Rotation vector 2 log(to * conj(from)) (3) [rad], expressed in the world frame.
Eigen::Vector3d rotation_between(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to);

/// The representation r + 2 pi k r/|r| (k in -1, 0, 1) of the rotation vector r nearest to
/// `reference`: rotation vectors unwrapped past pi, so that a rotation of more than half a turn
/// stays continuous [rad].
Eigen::Vector3d nearest_branch(const Eigen::Vector3d& r, const Eigen::Vector3d& reference);

/// Geodesic angle between two orientations, in [0, pi] [rad].
double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace furrow::quat

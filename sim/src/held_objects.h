#pragma once
/// \file held_objects.h
/// Private to furrow_sim: the free objects of a task scene (trowel, seed, watering can, fruits)
/// and their per-episode state: kinematic attachment to the grasp site, and the virtual stem
/// that holds a fruit at its anchor until it is pulled off. Nothing here edits the mjModel.
///
/// Attachment model (kinematic): at a grasp, the object's pose relative to the grasp site is
/// captured, T_rel = T_site^-1 T_object. Every physics step after that, the object's free joint
/// is set to T_site T_rel (qpos), and its qvel to the finite difference of that pose over the
/// step (linear velocity in the world frame, angular velocity in the body frame, MuJoCo's free
/// joint convention), so that at release the object leaves with the hand's velocity.
/// Why kinematic and not a spring through xfrc_applied: a spring stiff enough to hold a 0.45 kg
/// can within a millimetre at 2-4 ms steps sits at the edge of explicit stability
/// (k dt^2 / m ~ 1), and the trowel in the soil would need a spring stronger than the soil
/// contact; a kinematic carry is exact, unconditionally stable and deterministic. Its cost: the
/// held object pushes nothing back on the hand (the soil does not resist the scoop, the load's
/// weight is not felt by the servos), which a 0.1-0.45 kg load on 26-43 N m joints hardly
/// changes.
///
/// Virtual stem: a fruit on the plant is held by a critically damped spring-damper toward its
/// anchor, plus its weight, through xfrc_applied (F = k (anchor - p) - c v + m g_up, and a weak
/// rotational spring-damper toward its initial orientation), until it has been grasped and
/// pulled more than kDetachDistance from the anchor; after that it is free for the rest of the
/// episode.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace furrow::sim::detail {

/// A free body of the scene that the hand may pick up.
struct FreeObject {
  std::string name;           ///< body name (trowel, seed, watering_can, fruit, fruit_N)
  int body = -1;              ///< body id
  int qpos_adr = -1;          ///< free joint qpos address (7 values: pos, quat w x y z)
  int dof_adr = -1;           ///< free joint dof address (6 values: v world, omega body)
  int grasp_site = -1;        ///< its site named *_grasp or *_centre, -1: the body origin
  int anchor_site = -1;       ///< site "<name>_anchor" (plant fruits), -1 if none
  bool on_stem = false;       ///< a fruit: held by a virtual stem until detached
  double grip_half_width = 0; ///< half the width the fingers close on [m]
  double mass = 0;            ///< body mass [kg]
};

/// The free objects of `m`, in body order. Every body with a free joint is one.
std::vector<FreeObject> find_free_objects(const mjModel* m);

/// World position of the point where `obj` is grasped [m] (kinematics must be current).
Eigen::Vector3d grasp_point(const mjData* d, const FreeObject& obj);

/// Pose of a free object from its qpos.
Eigen::Vector3d object_position(const mjData* d, const FreeObject& obj);
Eigen::Quaterniond object_orientation(const mjData* d, const FreeObject& obj);

/// Pose of site `site` (kinematics must be current).
Eigen::Vector3d site_position(const mjData* d, int site);
Eigen::Quaterniond site_orientation(const mjData* d, int site);

/// World position of site `site` of the body of `obj`, from the object's qpos (no kinematics
/// needed; the site must belong to that body).
Eigen::Vector3d object_site_position(const mjModel* m, const mjData* d, const FreeObject& obj,
                                     int site);

/// A kinematic attachment of one object to the grasp site.
class Attachment {
 public:
  /// Capture the object's pose relative to the site pose (p_site, q_site).
  void attach(const mjData* d, const FreeObject& obj, const Eigen::Vector3d& p_site,
              const Eigen::Quaterniond& q_site);
  /// Set the object's qpos from the site pose and its qvel from the change over `dt` [s].
  void carry(mjData* d, const FreeObject& obj, const Eigen::Vector3d& p_site,
             const Eigen::Quaterniond& q_site, double dt);

 private:
  Eigen::Vector3d p_rel_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_rel_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_prev_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_prev_ = Eigen::Quaterniond::Identity();
};

/// Virtual stem of a fruit: spring-damper toward `anchor` through xfrc_applied.
struct Stem {
  static constexpr double kStiffness = 400.0;         ///< [N/m]: 0.1 kg fruit, f_n = 10 Hz
  static constexpr double kRotStiffness = 0.02;       ///< [N m/rad]
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();   ///< [m]
  Eigen::Quaterniond rest = Eigen::Quaterniond::Identity();
  /// Writes the stem force and torque into d->xfrc_applied of the fruit's body.
  void apply(const mjModel* m, mjData* d, const FreeObject& obj) const;
};

/// Pull beyond which a grasped fruit comes off its stem [m].
inline constexpr double kDetachDistance = 0.03;

}  // namespace furrow::sim::detail

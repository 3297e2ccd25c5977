#include "held_objects.h"

#include <cmath>
#include <cstring>

namespace furrow::sim::detail {
namespace {

/// Half the width the fingers close on, per object [m] (models/scenes/README.md): the trowel's
/// handle (capsule r 0.015), the seed (r 0.008), the can's handle (capsule r 0.01), a fruit
/// (r 0.035). Unknown objects: 0.02.
double grip_half_width_of(const std::string& name) {
  if (name == "trowel") return 0.015;
  if (name == "seed") return 0.008;
  if (name == "watering_can") return 0.010;
  if (name.rfind("fruit", 0) == 0) return 0.035;
  return 0.02;
}

int site_named(const mjModel* m, const std::string& name) {
  return mj_name2id(m, mjOBJ_SITE, name.c_str());
}

/// The first site of `body` whose name ends with `suffix`, -1 if none.
int site_with_suffix(const mjModel* m, int body, const std::string& suffix) {
  for (int s = 0; s < m->nsite; ++s) {
    if (m->site_bodyid[s] != body) continue;
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    const std::string n = name ? name : "";
    if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      return s;
  }
  return -1;
}

}  // namespace

std::vector<FreeObject> find_free_objects(const mjModel* m) {
  std::vector<FreeObject> out;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    FreeObject obj;
    obj.body = m->jnt_bodyid[j];
    const char* name = mj_id2name(m, mjOBJ_BODY, obj.body);
    obj.name = name ? name : "";
    obj.qpos_adr = m->jnt_qposadr[j];
    obj.dof_adr = m->jnt_dofadr[j];
    obj.grasp_site = site_with_suffix(m, obj.body, "_grasp");  // trowel_grasp, can_grasp
    if (obj.grasp_site < 0) obj.grasp_site = site_with_suffix(m, obj.body, "_centre");
    obj.anchor_site = site_named(m, obj.name + "_anchor");
    obj.on_stem = obj.name.rfind("fruit", 0) == 0;
    obj.grip_half_width = grip_half_width_of(obj.name);
    obj.mass = m->body_subtreemass[obj.body];
    out.push_back(obj);
  }
  return out;
}

Eigen::Vector3d site_position(const mjData* d, int site) {
  return Eigen::Vector3d(d->site_xpos + 3 * site);
}

Eigen::Quaterniond site_orientation(const mjData* d, int site) {
  mjtNum q[4];
  mju_mat2Quat(q, d->site_xmat + 9 * site);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

Eigen::Vector3d object_position(const mjData* d, const FreeObject& obj) {
  return Eigen::Vector3d(d->qpos + obj.qpos_adr);
}

Eigen::Quaterniond object_orientation(const mjData* d, const FreeObject& obj) {
  const mjtNum* q = d->qpos + obj.qpos_adr + 3;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

Eigen::Vector3d object_site_position(const mjModel* m, const mjData* d, const FreeObject& obj,
                                     int site) {
  const Eigen::Vector3d local(m->site_pos + 3 * site);
  return object_position(d, obj) + object_orientation(d, obj) * local;
}

Eigen::Vector3d grasp_point(const mjData* d, const FreeObject& obj) {
  if (obj.grasp_site >= 0) return site_position(d, obj.grasp_site);
  return Eigen::Vector3d(d->xpos + 3 * obj.body);
}

void Attachment::attach(const mjData* d, const FreeObject& obj, const Eigen::Vector3d& p_site,
                        const Eigen::Quaterniond& q_site) {
  // T_rel = T_site^-1 T_object
  p_prev_ = object_position(d, obj);
  q_prev_ = object_orientation(d, obj);
  p_rel_ = q_site.conjugate() * (p_prev_ - p_site);
  q_rel_ = q_site.conjugate() * q_prev_;
}

void Attachment::carry(mjData* d, const FreeObject& obj, const Eigen::Vector3d& p_site,
                       const Eigen::Quaterniond& q_site, double dt) {
  // new pose T_site T_rel
  const Eigen::Vector3d p = p_site + q_site * p_rel_;
  Eigen::Quaterniond q = (q_site * q_rel_).normalized();
  if (q.dot(q_prev_) < 0.0) q.coeffs() = -q.coeffs();  // stay on the previous hemisphere

  // velocities over the step: linear in world, angular in the body frame (free joint)
  const Eigen::Vector3d v = (p - p_prev_) / dt;
  const Eigen::AngleAxisd delta(q_prev_.conjugate() * q);
  double angle = delta.angle();
  if (angle > M_PI) angle -= 2.0 * M_PI;
  const Eigen::Vector3d w_prev_body = delta.axis() * (angle / dt);
  // expressed in the new body frame: rotate by delta^-1 (the axis is invariant under it)
  const Eigen::Vector3d w_body = w_prev_body;

  mjtNum* qpos = d->qpos + obj.qpos_adr;
  mjtNum* qvel = d->qvel + obj.dof_adr;
  for (int i = 0; i < 3; ++i) qpos[i] = p(i);
  qpos[3] = q.w();
  qpos[4] = q.x();
  qpos[5] = q.y();
  qpos[6] = q.z();
  for (int i = 0; i < 3; ++i) {
    qvel[i] = v(i);
    qvel[3 + i] = w_body(i);
  }
  p_prev_ = p;
  q_prev_ = q;
}

void Stem::apply(const mjModel* m, mjData* d, const FreeObject& obj) const {
  // critically damped translation spring, and the fruit's weight
  const double mass = obj.mass;
  const double c = 2.0 * std::sqrt(kStiffness * mass);
  const Eigen::Vector3d p = object_position(d, obj);
  const Eigen::Vector3d v(d->qvel + obj.dof_adr);
  Eigen::Vector3d f = kStiffness * (anchor - p) - c * v;
  f.z() -= mass * m->opt.gravity[2];

  // weak rotational spring-damper toward the rest orientation (world frame torque)
  const Eigen::Quaterniond q = object_orientation(d, obj);
  Eigen::AngleAxisd err(rest * q.conjugate());
  double angle = err.angle();
  if (angle > M_PI) angle -= 2.0 * M_PI;
  const Eigen::Vector3d w_world = q * Eigen::Vector3d(d->qvel + obj.dof_adr + 3);
  const double inertia = m->body_inertia[3 * obj.body];
  const double c_rot = 2.0 * std::sqrt(kRotStiffness * inertia);
  const Eigen::Vector3d tau = kRotStiffness * angle * err.axis() - c_rot * w_world;

  mjtNum* xfrc = d->xfrc_applied + 6 * obj.body;
  for (int i = 0; i < 3; ++i) {
    xfrc[i] = f(i);
    xfrc[3 + i] = tau(i);
  }
}

}  // namespace furrow::sim::detail

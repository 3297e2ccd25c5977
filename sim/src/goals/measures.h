#pragma once
/// \file measures.h
/// Private to the goals: the measurements they share, and the look-up of a goal's landmarks in
/// its scene (a missing one is a furrow::Error naming the task file, the goal and the scene).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../held_objects.h"
#include "furrow/planner/error.h"
#include "furrow/planner/format.h"
#include "furrow/sim/task.h"

namespace furrow::sim::goals {

/// "x" as a distance, or "never" while nothing has been measured (infinity).
inline std::string fmt_or_never(double v) { return std::isfinite(v) ? format_fixed(v, 3) : "never"; }

inline double horizontal_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).head<2>().norm();
}

/// Angle between the body z axis of `q` and the world vertical [rad].
inline double tilt_from_vertical(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d z = q * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z.z(), -1.0, 1.0));
}

/// The landmarks of a goal's scene, by name.
class Landmarks {
 public:
  Landmarks(const TaskSpec& task, const mjModel* m, const std::vector<detail::FreeObject>& objects)
      : task_(task), m_(m), objects_(objects) {}

  /// Index of the free object `name` in `objects`.
  int object(const char* name) const {
    for (std::size_t o = 0; o < objects_.size(); ++o)
      if (objects_[o].name == name) return int(o);
    missing("a free body", name);
  }
  /// Fails when the scene has no free object at all.
  void any_object() const {
    if (objects_.empty()) missing("a free body", "(any)");
  }
  int site(const char* name) const { return id(mjOBJ_SITE, "a site", name); }
  /// Position of body `name` in its parent's frame (the world's, for the scene's furniture) [m].
  Eigen::Vector3d body_position(const char* name) const {
    return Eigen::Vector3d(m_->body_pos + 3 * id(mjOBJ_BODY, "a body", name));
  }
  /// Top of the box geom `name` in its body's frame [m].
  double geom_top_z(const char* name) const {
    const int g = id(mjOBJ_GEOM, "a geom", name);
    return m_->geom_pos[3 * g + 2] + m_->geom_size[3 * g + 2];
  }
  /// The bed's soil: the box geom bed_soil [m].
  Box soil() const {
    const int soil = id(mjOBJ_GEOM, "a geom", "bed_soil");
    const int b = m_->geom_bodyid[soil];
    const Eigen::Vector3d centre = Eigen::Vector3d(m_->body_pos + 3 * b) + Eigen::Vector3d(m_->geom_pos + 3 * soil);
    const Eigen::Vector3d half(m_->geom_size + 3 * soil);
    return {centre - half, centre + half};
  }

 private:
  int id(mjtObj type, const char* kind, const char* name) const {
    const int i = mj_name2id(m_, type, name);
    if (i < 0) missing(kind, name);
    return i;
  }
  [[noreturn]] void missing(const char* kind, const char* name) const {
    throw furrow::Error(task_.source + ": goal '" + task_.goal.type + "' needs " + kind + " '" + name +
                        "' in the scene " + task_.scene);
  }

  const TaskSpec& task_;
  const mjModel* m_;
  const std::vector<detail::FreeObject>& objects_;
};

/// Index of the task segment named `name` among the plan's `plan_segments` (the last of that
/// name), -1 if none.
inline int segment_index(const TaskSpec& task, const std::string& name, int plan_segments) {
  int index = -1;
  for (int s = 0; s < int(task.segments.size()) && s < plan_segments; ++s)
    if (task.segments[std::size_t(s)].name == name) index = s;
  return index;
}

}  // namespace furrow::sim::goals

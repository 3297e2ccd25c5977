// Camera choice for a collision: the first camera, named or generated, from which mj_ray reaches
// the contact point and the gripper (episode_render.h).
#include <furrow/sim/episode_render.h>
#include <furrow/sim/model.h>

#include <algorithm>
#include <cmath>

namespace furrow::sim {
namespace {

constexpr double kFreeAzimuths[] = {0, 45, 90, 135, 180, 225, 270, 315};  // [deg]
constexpr double kFreeElevations[] = {-20, -45};                          // [deg]
constexpr int kShownGroups = 3;  // groups 0, 1, 2: what mjv_defaultOption shows

/// Camera frame: position, right, up, and the direction it looks along (unit vectors).
struct Frame {
  Eigen::Vector3d pos, right, up, forward;
  double fovy = 45.0;  // [deg]
};

Frame frame_of(const ModelPtr& model, const mjData* d, const CameraView& view) {
  Frame f;
  const std::array<double, 3> p = camera_position(model, d, view);
  f.pos = Eigen::Vector3d(p[0], p[1], p[2]);
  if (!view.is_free()) {
    const int id = camera_id(model, view.name);
    const mjtNum* r = d->cam_xmat + 9 * id;  // columns: x right, y up, z backwards
    f.right = Eigen::Vector3d(r[0], r[3], r[6]);
    f.up = Eigen::Vector3d(r[1], r[4], r[7]);
    f.forward = -Eigen::Vector3d(r[2], r[5], r[8]);
    f.fovy = model->cam_fovy[id];
    return f;
  }
  const double az = view.azimuth * mjPI / 180.0, el = view.elevation * mjPI / 180.0;
  f.forward = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  f.right = f.forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  f.up = f.right.cross(f.forward);
  f.fovy = model->vis.global.fovy;
  return f;
}

bool in_view(const Frame& f, const Eigen::Vector3d& target) {
  const Eigen::Vector3d v = target - f.pos;
  const double depth = v.dot(f.forward);
  if (depth <= 0.0) return false;
  const double half = std::tan(f.fovy * mjPI / 360.0) * kViewMargin;
  return std::abs(v.dot(f.up)) <= half * depth && std::abs(v.dot(f.right)) <= half * kAspect * depth;
}

}  // namespace

std::vector<int> gripper_bodies(const ModelPtr& model) {
  const mjModel* m = model.get();
  const int root = mj_name2id(m, mjOBJ_BODY, "gripper_link");
  std::vector<int> out;
  if (root < 0) return out;
  for (int b = 0; b < m->nbody; ++b) {
    for (int a = b; a > 0; a = m->body_parentid[a]) {
      if (a == root) {
        out.push_back(b);
        break;
      }
    }
  }
  return out;
}

bool clear_sight(const ModelPtr& model, const mjData* d, const CameraView& view, const Eigen::Vector3d& target,
                 const std::vector<int>& allowed_bodies) {
  const Frame f = frame_of(model, d, view);
  if (!in_view(f, target)) return false;
  const Eigen::Vector3d vec = target - f.pos;
  const double length = vec.norm();
  if (length <= 0.0) return false;
  mjtByte groups[mjNGROUP] = {};
  for (int g = 0; g < kShownGroups; ++g) groups[g] = 1;
  int geom = -1;
  const mjtNum pnt[3] = {f.pos.x(), f.pos.y(), f.pos.z()};
  const mjtNum dir[3] = {vec.x(), vec.y(), vec.z()};
  const double x = mj_ray(model.get(), d, pnt, dir, groups, 1, -1, &geom);  // x in units of |vec|
  if (x < 0.0 || geom < 0) return true;
  const double hit = x * length;  // [m] from the camera
  if (hit >= length - kSightTolerance) return true;
  const int body = model->geom_bodyid[geom];
  return std::find(allowed_bodies.begin(), allowed_bodies.end(), body) != allowed_bodies.end() &&
         hit >= length - kSightBodyTolerance;
}

std::vector<CameraView> camera_candidates(const ModelPtr& model, const Eigen::Vector3d& contact,
                                          const std::string& preferred) {
  std::vector<CameraView> out;
  if (!preferred.empty()) out.emplace_back(preferred);
  for (int c = 0; c < model->ncam; ++c) {
    const std::string name = object_name(model.get(), mjOBJ_CAMERA, c);
    if (!name.empty() && name != preferred) out.emplace_back(name);
  }
  for (double el : kFreeElevations) {
    for (double az : kFreeAzimuths) {
      out.push_back(CameraView::free({contact.x(), contact.y(), contact.z()}, kFreeCameraDistance, az, el));
    }
  }
  return out;
}

CameraView choose_contact_camera(const ModelPtr& model, const mjData* d, const Eigen::Vector3d& contact, int geom1,
                                 int geom2, const std::string& preferred) {
  std::vector<int> allowed = gripper_bodies(model);
  for (int g : {geom1, geom2}) {
    if (g >= 0 && g < model->ngeom) allowed.push_back(model->geom_bodyid[g]);
  }
  const int gripper = mj_name2id(model.get(), mjOBJ_BODY, "gripper_link");
  for (const CameraView& view : camera_candidates(model, contact, preferred)) {
    if (!clear_sight(model, d, view, contact, allowed)) continue;
    if (gripper >= 0) {
      const Eigen::Vector3d at(d->xpos[3 * gripper], d->xpos[3 * gripper + 1], d->xpos[3 * gripper + 2]);
      if (!clear_sight(model, d, view, at, allowed)) continue;
    }
    return view;
  }
  return CameraView(preferred);
}

}  // namespace furrow::sim

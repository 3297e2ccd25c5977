#pragma once
/// \file collision.h
/// mj_collision's contacts, found for less.
///
/// MuJoCo 2.2.2's broadphase spends more than its narrowphase on furrow's scenes: every step
/// it fits a frame to all geom centres (an eigen-decomposition), sorts the bodies' boxes, and
/// walks 120-330 geom pairs to the bounding-sphere test, of which about 10-30 pass, most of them
/// then apart. The pairs that may collide are fixed by the model (contype/conaffinity, welds,
/// parents, <exclude>), so ContactPass lists them once, per body pair in MuJoCo's order. Each
/// step it tests a bounding ball per body pair, then MuJoCo's own sphere test per geom pair,
/// then, before a narrowphase that costs more than the test (a box, cylinder or ellipsoid),
/// boxes around the two geoms. Every contact is what mj_collision adds: the same contacts, in
/// the same order, field for field (tests/sim/collision_test.cc compares them at every step of
/// each task's episode, and the states stay bit-identical).
///
/// The pass covers MuJoCo's default mode: dynamic collisions with no <pair>, no override, no
/// contact-filter callback, planes and height fields on the world body only, and the Euler
/// integrator. For any other model, or flags changed after construction, collide() and step()
/// call mj_collision and mj_step themselves.

#include <mujoco/mujoco.h>

#include <vector>

namespace furrow::sim {

namespace detail {
/// Half-extents of a box, in geom g's own frame, that holds the geom (a box, sphere, capsule,
/// cylinder or ellipsoid); false for any other type.
bool geom_box(const mjModel* m, int g, mjtNum half[3]);
/// The boxes ContactPass tests before the narrowphase of g1 and g2 (in mj_collideGeoms' order):
/// their geom boxes, g1's grown by `margin`, both by a slack the convex narrowphase's tolerance
/// needs. False where the narrowphase costs less than the test (spheres and capsules only) or a
/// geom has no box.
bool pair_boxes(const mjModel* m, int g1, int g2, mjtNum margin, mjtNum half1[3], mjtNum half2[3]);
/// Whether boxes of half-extents half1 and half2 in the frames of geoms g1 and g2 are apart
/// along one of their six face normals (then so is everything inside them).
bool boxes_apart(const mjData* d, int g1, const mjtNum half1[3], int g2, const mjtNum half2[3]);
}  // namespace detail

class ContactPass {
 public:
  /// Lists the model's candidate pairs. The pass keeps no pointer to `m` and no state between
  /// calls: one pass serves every mjData of its model, from any thread.
  explicit ContactPass(const mjModel* m);

  /// d->contact[0 .. ncon) exactly as mj_collision(m, d) leaves it (m: the constructor's model).
  void collide(const mjModel* m, mjData* d) const;
  /// mj_step(m, d), with collide() in place of mj_collision.
  void step(const mjModel* m, mjData* d) const;
  /// Whether this model and its current flags are ones the pass handles itself.
  bool handles(const mjModel* m) const;

 private:
  /// One geom pair, ordered by type as mj_collideGeoms orders it, with its contact parameters.
  struct GeomPair {
    int g1 = 0, g2 = 0;
    int condim = 3;
    int plane = 0;  ///< 1: g1 is a plane, 2: g2 is, 0: neither
    bool box_box = false;
    mjtNum margin = 0, includemargin = 0;
    mjtNum sphere_bound = 0;  ///< rbound1 + rbound2 + margin; used when both rbounds are > 0
    bool sphere_test = false;
    /// detail::pair_boxes: apart, the narrowphase has nothing to find.
    bool box_test = false;
    mjtNum half1[3] = {}, half2[3] = {};
    mjtNum friction[5] = {};
    mjtNum solref[mjNREF] = {};
    mjtNum solimp[mjNIMP] = {};
  };
  /// Geom pairs [first, last) of bodies b1 < b2.
  struct BodyPair {
    int b1 = 0, b2 = 0;
    int first = 0, last = 0;
  };
  /// A body's geoms lie in the ball of `radius` around `centre` (body frame).
  struct BodyBall {
    mjtNum centre[3] = {};
    mjtNum radius = -1;  ///< < 0: no ball (the world, no geoms, or a geom without a bounding sphere)
  };

  static GeomPair make_geom_pair(const mjModel* m, int g1, int g2);
  /// collide() for a model the pass handles.
  void find_contacts(const mjModel* m, mjData* d) const;
  void collide_pair(const mjModel* m, mjData* d, const GeomPair& p) const;

  int disableflags_ = 0, enableflags_ = 0;
  bool supported_ = false;
  std::vector<BodyPair> body_pairs_;
  std::vector<GeomPair> geom_pairs_;
  std::vector<BodyBall> balls_;  ///< per body
};

}  // namespace furrow::sim

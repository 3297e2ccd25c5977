// ContactPass: MuJoCo 2.2.2's mj_collision (src/engine/engine_collision_driver.c) with the
// broadphase replaced by pairs listed once, and a box test before the costlier narrowphases.
// Each step below follows the C source it replaces, in the same order and with the same
// arithmetic, so that the contacts are bit-identical.
#include <furrow/sim/collision.h>

#include <algorithm>
#include <cmath>

namespace furrow::sim {
namespace {

/// Slack on the body-ball test [m]: covers the rounding between a geom's centre as MuJoCo
/// computes it and as the ball's centre places it (both ~1e-16 m).
constexpr mjtNum kBallSlack = 1e-9;

bool is_plane_or_hfield(int type) { return type == mjGEOM_PLANE || type == mjGEOM_HFIELD; }

bool can_collide(const mjModel* m, int b) {
  for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g)
    if (m->geom_contype[g] || m->geom_conaffinity[g]) return true;
  return false;
}

bool excluded(const mjModel* m, int b1, int b2) {
  const int signature = ((b1 + 1) << 16) + (b2 + 1);
  for (int i = 0; i < m->nexclude; ++i)
    if (m->exclude_signature[i] == signature) return true;
  return false;
}

/// add_pair's test: two single-geom bodies whose contype and conaffinity never meet.
bool single_geoms_incompatible(const mjModel* m, int b1, int b2) {
  if (m->body_geomnum[b1] != 1 || m->body_geomnum[b2] != 1) return false;
  const int g1 = m->body_geomadr[b1], g2 = m->body_geomadr[b2];
  return !(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

/// mj_contactFilter: 1 = discard.
bool filtered(const mjModel* m, int g1, int g2) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1]))
    return true;
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]], weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return true;
  const int parent1 = m->body_weldid[m->body_parentid[weld1]], parent2 = m->body_weldid[m->body_parentid[weld2]];
  const bool filterparent = !mjDISABLED(mjDSBL_FILTERPARENT) && weld1 && weld2;
  return filterparent && (weld1 == parent2 || weld2 == parent1);
}

/// Grows every geom box [m]: MuJoCo's convex narrowphase (MPR, cylinders and ellipsoids) ends
/// within opt.mpr_tolerance (1e-6 m by default) of the surfaces, so a box test must leave it room.
constexpr mjtNum kBoxSlack = 1e-4;
constexpr mjtNum kBoxSlackPerMprTolerance = 100;

/// Narrowphases cheaper than the box test: sphere-sphere, sphere-capsule, capsule-capsule.
bool cheap_narrowphase(int type1, int type2) {
  const auto round = [](int t) { return t == mjGEOM_SPHERE || t == mjGEOM_CAPSULE; };
  return round(type1) && round(type2);
}

mjtNum squared_distance(const mjtNum a[3], const mjtNum b[3]) {
  const mjtNum x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

/// MuJoCo's bounding-sphere test, mju_dist3(a, b) > bound, decided without the square root
/// (and the call) unless the squared distance lies within 1e-9 of bound^2, where rounding could
/// tell the two apart: the same decision always.
bool spheres_apart(const mjtNum a[3], const mjtNum b[3], mjtNum bound) {
  constexpr mjtNum kUndecided = 1e-9;  // relative; both computations round by ~1e-16
  const mjtNum d2 = squared_distance(a, b), b2 = bound * bound;
  if (d2 > b2 * (1 + kUndecided)) return true;
  if (d2 < b2 * (1 - kUndecided)) return false;
  return mju_dist3(a, b) > bound;
}

/// mju_makeFrame (engine_util_spatial.c): completes a contact frame from its normal.
void make_frame(mjtNum frame[9]) {
  if (mju_normalize3(frame) < 0.5) mju_error("xaxis of contact frame undefined");
  if (mju_norm3(frame + 3) < 0.5) {
    mju_zero3(frame + 3);
    if (frame[1] < 0.5 && frame[1] > -0.5) {
      frame[4] = 1;
    } else {
      frame[5] = 1;
    }
  }
  mjtNum tmp[3];
  mju_scl3(tmp, frame, mju_dot3(frame, frame + 3));
  mju_subFrom3(frame + 3, tmp);
  mju_normalize3(frame + 3);
  mju_cross(frame + 6, frame, frame + 3);
}

}  // namespace

namespace detail {

bool geom_box(const mjModel* m, int g, mjtNum half[3]) {
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      mju_copy3(half, size);
      return true;
    case mjGEOM_SPHERE:
      half[0] = half[1] = half[2] = size[0];
      return true;
    case mjGEOM_CAPSULE:  // radius, half-length along z
      half[0] = half[1] = size[0];
      half[2] = size[1] + size[0];
      return true;
    case mjGEOM_CYLINDER:
      half[0] = half[1] = size[0];
      half[2] = size[1];
      return true;
    default:
      return false;
  }
}

bool pair_boxes(const mjModel* m, int g1, int g2, mjtNum margin, mjtNum half1[3], mjtNum half2[3]) {
  if (cheap_narrowphase(m->geom_type[g1], m->geom_type[g2]) || !geom_box(m, g1, half1) || !geom_box(m, g2, half2))
    return false;
  const mjtNum slack = std::max(kBoxSlack, kBoxSlackPerMprTolerance * m->opt.mpr_tolerance);
  for (int k = 0; k < 3; ++k) {
    half1[k] += margin + slack;
    half2[k] += slack;
  }
  return true;
}

bool boxes_apart(const mjData* d, int g1, const mjtNum half1[3], int g2, const mjtNum half2[3]) {
  const mjtNum* r1 = d->geom_xmat + 9 * g1;  // row-major: column i is axis i in the world
  const mjtNum* r2 = d->geom_xmat + 9 * g2;
  mjtNum t[3];
  mju_sub3(t, d->geom_xpos + 3 * g2, d->geom_xpos + 3 * g1);
  // c(i, j) = axis i of box 1 . axis j of box 2
  mjtNum c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = r1[i] * r2[j] + r1[3 + i] * r2[3 + j] + r1[6 + i] * r2[6 + j];
  for (int i = 0; i < 3; ++i) {  // box 1's face normals
    const mjtNum along = std::abs(t[0] * r1[i] + t[1] * r1[3 + i] + t[2] * r1[6 + i]);
    const mjtNum reach = half1[i] + half2[0] * std::abs(c[i][0]) + half2[1] * std::abs(c[i][1]) + half2[2] * std::abs(c[i][2]);
    if (along > reach) return true;
  }
  for (int j = 0; j < 3; ++j) {  // box 2's
    const mjtNum along = std::abs(t[0] * r2[j] + t[1] * r2[3 + j] + t[2] * r2[6 + j]);
    const mjtNum reach = half2[j] + half1[0] * std::abs(c[0][j]) + half1[1] * std::abs(c[1][j]) + half1[2] * std::abs(c[2][j]);
    if (along > reach) return true;
  }
  return false;
}

}  // namespace detail

ContactPass::ContactPass(const mjModel* m)
    : disableflags_(m->opt.disableflags), enableflags_(m->opt.enableflags) {
  supported_ = m->opt.collision != mjCOL_PAIR && m->npair == 0 && !mjENABLED(mjENBL_OVERRIDE) &&
               m->opt.integrator == mjINT_EULER;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] != 0 && is_plane_or_hfield(m->geom_type[g])) supported_ = false;
  if (!supported_) return;

  // the bodies' balls, in their own frames
  balls_.assign(std::size_t(m->nbody), {});
  for (int b = 1; b < m->nbody; ++b) {
    const int first = m->body_geomadr[b], n = m->body_geomnum[b];
    if (n == 0) continue;
    mjtNum lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = m->geom_pos[3 * first + k];
    for (int g = first; g < first + n; ++g)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], m->geom_pos[3 * g + k]);
        hi[k] = std::max(hi[k], m->geom_pos[3 * g + k]);
      }
    BodyBall& ball = balls_[std::size_t(b)];
    for (int k = 0; k < 3; ++k) ball.centre[k] = 0.5 * (lo[k] + hi[k]);
    ball.radius = 0;
    bool bounded = true;  // MuJoCo skips its sphere test for a geom without a bounding sphere
    for (int g = first; g < first + n; ++g) {
      bounded = bounded && m->geom_rbound[g] > 0;
      ball.radius = std::max(ball.radius, mju_dist3(ball.centre, m->geom_pos + 3 * g) + m->geom_rbound[g] + m->geom_margin[g]);
    }
    ball.radius = bounded ? ball.radius + kBallSlack : -1;
  }

  // the body pairs mj_broadphase can return, in signature order, and their geom pairs
  const bool world_pairs_all = can_collide(m, 0);  // mj_broadphase: the world with geoms pairs with all
  for (int b1 = 0; b1 < m->nbody; ++b1) {
    for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
      if (b1 == 0) {
        if (!world_pairs_all) continue;
      } else if (!can_collide(m, b1) || !can_collide(m, b2) || single_geoms_incompatible(m, b1, b2)) {
        continue;
      }
      if (excluded(m, b1, b2)) continue;
      BodyPair bp{b1, b2, int(geom_pairs_.size()), 0};
      for (int i1 = m->body_geomadr[b1]; i1 < m->body_geomadr[b1] + m->body_geomnum[b1]; ++i1) {
        for (int i2 = m->body_geomadr[b2]; i2 < m->body_geomadr[b2] + m->body_geomnum[b2]; ++i2) {
          // mj_collideGeoms, up to the bounding-sphere test: all of it depends on the model only
          int g1 = i1, g2 = i2;
          if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);
          if (!mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]] || filtered(m, g1, g2)) continue;
          geom_pairs_.push_back(make_geom_pair(m, g1, g2));
        }
      }
      bp.last = int(geom_pairs_.size());
      if (bp.last > bp.first) body_pairs_.push_back(bp);
    }
  }
}

/// mj_collideGeoms' margin, gap, condim, friction, solref and solimp of a dynamic pair.
ContactPass::GeomPair ContactPass::make_geom_pair(const mjModel* m, int g1, int g2) {
  GeomPair p;
  p.g1 = g1;
  p.g2 = g2;
  const mjtNum margin = mju_max(m->geom_margin[g1], m->geom_margin[g2]);  // mj_assignMargin: no override
  const mjtNum gap = mju_max(m->geom_gap[g1], m->geom_gap[g2]);
  p.margin = margin;
  p.includemargin = margin - gap;
  p.sphere_test = m->geom_rbound[g1] > 0 && m->geom_rbound[g2] > 0;
  p.sphere_bound = m->geom_rbound[g1] + m->geom_rbound[g2] + margin;
  p.plane = m->geom_type[g1] == mjGEOM_PLANE ? 1 : m->geom_type[g2] == mjGEOM_PLANE ? 2 : 0;
  p.box_box = m->geom_type[g1] == mjGEOM_BOX && m->geom_type[g2] == mjGEOM_BOX;
  p.box_test = detail::pair_boxes(m, g1, g2, margin, p.half1, p.half2);
  mjtNum friction[5];
  if (m->geom_priority[g1] != m->geom_priority[g2]) {
    // the higher priority's
    const int gp = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
    p.condim = m->geom_condim[gp];
    for (int i = 0; i < 3; ++i) friction[2 * i] = m->geom_friction[3 * gp + i];
    mju_copy(p.solref, m->geom_solref + mjNREF * gp, mjNREF);
    mju_copy(p.solimp, m->geom_solimp + mjNIMP * gp, mjNIMP);
  } else {
    // the larger condim and friction, solref and solimp mixed by solmix
    p.condim = mjMAX(m->geom_condim[g1], m->geom_condim[g2]);
    for (int i = 0; i < 3; ++i) friction[2 * i] = mju_max(m->geom_friction[3 * g1 + i], m->geom_friction[3 * g2 + i]);
    const mjtNum s1 = m->geom_solmix[g1], s2 = m->geom_solmix[g2];
    mjtNum mix;
    if (s1 >= mjMINVAL && s2 >= mjMINVAL) {
      mix = s1 / (s1 + s2);
    } else if (s1 < mjMINVAL && s2 < mjMINVAL) {
      mix = 0.5;
    } else if (s1 < mjMINVAL) {
      mix = 0.0;
    } else {
      mix = 1.0;
    }
    if (m->geom_solref[mjNREF * g1] > 0 && m->geom_solref[mjNREF * g2] > 0) {
      for (int i = 0; i < mjNREF; ++i)
        p.solref[i] = mix * m->geom_solref[mjNREF * g1 + i] + (1 - mix) * m->geom_solref[mjNREF * g2 + i];
    } else {
      for (int i = 0; i < mjNREF; ++i) p.solref[i] = mju_min(m->geom_solref[mjNREF * g1 + i], m->geom_solref[mjNREF * g2 + i]);
    }
    mju_scl(p.solimp, m->geom_solimp + mjNIMP * g1, mix, mjNIMP);
    mju_addToScl(p.solimp, m->geom_solimp + mjNIMP * g2, 1 - mix, mjNIMP);
  }
  if (p.condim > 6 || p.condim < 0) mju_error("Invalid condim value");  // SHOULD NOT OCCUR (compiled)
  friction[1] = friction[0];  // unpack to 5D
  friction[3] = friction[4];
  for (int i = 0; i < 5; ++i) p.friction[i] = mju_max(mjMINMU, friction[i]);
  return p;
}

bool ContactPass::handles(const mjModel* m) const {
  return supported_ && m->opt.disableflags == disableflags_ && m->opt.enableflags == enableflags_ &&
         !mjcb_contactfilter;
}

void ContactPass::collide(const mjModel* m, mjData* d) const {
  if (handles(m)) {
    find_contacts(m, d);
  } else {
    mj_collision(m, d);
  }
}

void ContactPass::find_contacts(const mjModel* m, mjData* d) const {
  d->ncon = 0;
  if (mjDISABLED(mjDSBL_CONSTRAINT) || mjDISABLED(mjDSBL_CONTACT) || m->nconmax == 0 || m->nbody < 2) return;

  mjMARKSTACK;
  mjtNum* centres = mj_stackAlloc(d, 3 * m->nbody);  // the balls' centres in the world
  for (int b = 1; b < m->nbody; ++b) {
    const BodyBall& ball = balls_[std::size_t(b)];
    if (ball.radius < 0) continue;
    mju_rotVecMat(centres + 3 * b, ball.centre, d->xmat + 9 * b);
    mju_addTo3(centres + 3 * b, d->xpos + 3 * b);
  }
  for (const BodyPair& bp : body_pairs_) {
    // the bodies' balls apart: so is every geom pair's bounding sphere (MuJoCo's test below)
    const BodyBall &ball1 = balls_[std::size_t(bp.b1)], &ball2 = balls_[std::size_t(bp.b2)];
    if (ball1.radius >= 0 && ball2.radius >= 0) {
      const mjtNum reach = ball1.radius + ball2.radius;
      if (squared_distance(centres + 3 * bp.b1, centres + 3 * bp.b2) > reach * reach) continue;
    }
    for (int i = bp.first; i < bp.last; ++i) {
      const GeomPair& p = geom_pairs_[std::size_t(i)];
      if (p.sphere_test && spheres_apart(d->geom_xpos + 3 * p.g1, d->geom_xpos + 3 * p.g2, p.sphere_bound)) continue;
      if (p.box_test && detail::boxes_apart(d, p.g1, p.half1, p.g2, p.half2)) continue;
      collide_pair(m, d, p);
    }
  }
  mjFREESTACK;
}

/// mj_collideGeoms after its bounding-sphere test.
void ContactPass::collide_pair(const mjModel* m, mjData* d, const GeomPair& p) const {
  const int g1 = p.g1, g2 = p.g2;
  if (p.plane) {
    // plane_geom: the other geom's centre above the plane by more than its bound
    const int gp = p.plane == 1 ? g1 : g2, go = p.plane == 1 ? g2 : g1;
    if (m->geom_rbound[go] > 0) {
      const mjtNum* mat = d->geom_xmat + 9 * gp;
      const mjtNum normal[3] = {mat[2], mat[5], mat[8]};
      mjtNum dif[3];
      mju_sub3(dif, d->geom_xpos + 3 * go, d->geom_xpos + 3 * gp);
      if (mju_dot3(dif, normal) > p.margin + m->geom_rbound[go]) return;
    }
  }

  mjContact con[mjMAXCONPAIR];
  int num = mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]](m, d, con, g1, g2, p.margin);
  if (!num) return;
  if (num > mjMAXCONPAIR) mju_error("Too many contacts returned by collision function");

  if (p.box_box) {
    // remove repeated contacts
    for (int i = 0; i < num; ++i) con[i].dim = 0;
    for (int i = 0; i < num - 1; ++i)
      for (int j = i + 1; j < num; ++j)
        if (con[i].pos[0] == con[j].pos[0] && con[i].pos[1] == con[j].pos[1] && con[i].pos[2] == con[j].pos[2]) {
          con[i].dim = -1;
          break;
        }
    int kept = 0;
    for (int j = 0; j < num; ++j)
      if (con[j].dim == 0) {
        if (kept < j) con[kept] = con[j];
        ++kept;
      }
    num = kept;
  }

  for (int i = 0; i < num; ++i) {
    con[i].dim = p.condim;
    con[i].geom1 = g1;
    con[i].geom2 = g2;
    con[i].includemargin = p.includemargin;
    mju_copy(con[i].friction, p.friction, 5);
    mju_copy(con[i].solref, p.solref, mjNREF);  // mj_assignRef, mj_assignImp: no override
    mju_copy(con[i].solimp, p.solimp, mjNIMP);
    con[i].exclude = con[i].dist < con[i].includemargin ? 0 : 1;
    make_frame(con[i].frame);
    con[i].efc_address = -1;
    con[i].mu = 0;
    mju_zero(con[i].H, 36);
    if (mj_addContact(m, d, con + i)) return;
  }
}

void ContactPass::step(const mjModel* m, mjData* d) const {
  if (!handles(m)) {
    mj_step(m, d);
    return;
  }
  // mj_step: mj_checkPos, mj_checkVel, mj_forward, mj_checkAcc, the Euler integrator
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  // mj_fwdPosition
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
  mj_tendon(m, d);
  mj_transmission(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
  find_contacts(m, d);
  mj_makeConstraint(m, d);
  mj_projectConstraint(m, d);
  // the rest of mj_forwardSkip
  mj_sensorPos(m, d);
  if (mjENABLED(mjENBL_ENERGY)) mj_energyPos(m, d);
  mj_fwdVelocity(m, d);
  mj_sensorVel(m, d);
  if (mjENABLED(mjENBL_ENERGY)) mj_energyVel(m, d);
  if (mjcb_control) mjcb_control(m, d);
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  mj_sensorAcc(m, d);
  mj_checkAcc(m, d);
  if (mjENABLED(mjENBL_FWDINV)) mj_compareFwdInv(m, d);
  mj_Euler(m, d);
}

}  // namespace furrow::sim

// The contact rule (see contacts.h).
#include <furrow/sim/contacts.h>

#include <algorithm>
#include <cstdio>

#include "furrow/planner/format.h"

namespace furrow::sim {
namespace {

std::string geom_name(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n ? n : "geom " + std::to_string(g);
}

}  // namespace

const char* to_string(ContactKind kind) {
  switch (kind) {
    case ContactKind::kSelf: return "self";
    case ContactKind::kScene: return "scene";
    case ContactKind::kHeld: return "held";
  }
  return "?";
}

std::string ContactEvent::describe() const {
  std::string s = geom1 + " against " + geom2 + " (" + to_string(kind) + ", ";
  if (kind != ContactKind::kHeld) s += format_sig(force, 3) + " N, ";
  s += format_sig(depth * 1000.0, 3) + " mm deep, at t = " + format_sig(collision ? t_collision : t, 3) + " s)";
  return s;
}

ContactRule::ContactRule(const mjModel* m, int robot_root, const std::vector<int>& hand_bodies,
                         const std::vector<int>& object_of_body)
    : owner_(std::size_t(m->ngeom), Owner::kScene), object_(std::size_t(m->ngeom), -1) {
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    const auto gu = std::size_t(g);
    if (m->body_rootid[b] == robot_root) {
      const bool hand = std::find(hand_bodies.begin(), hand_bodies.end(), b) != hand_bodies.end();
      owner_[gu] = hand ? Owner::kHand : Owner::kRobot;
    } else if (object_of_body[std::size_t(m->body_rootid[b])] >= 0) {
      owner_[gu] = Owner::kObject;
      object_[gu] = object_of_body[std::size_t(m->body_rootid[b])];
    }
  }
}

void ContactRule::allow(int object, int geom) { allowed_.emplace_back(object, geom); }

void ContactRule::reset() {
  contacts_.clear();
  pair_.clear();
  step_force_.clear();
  recent_.clear();
  collided_ = false;
}

bool ContactRule::observe(const mjModel* m, const mjData* d, double t, int held) {
  bool found = false;
  std::fill(step_force_.begin(), step_force_.end(), 0.0);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist >= 0.0) continue;  // within the margin, not touching
    int g1 = con.geom1, g2 = con.geom2;
    Owner o1 = owner_[std::size_t(g1)], o2 = owner_[std::size_t(g2)];
    const auto is_robot = [](Owner o) { return o == Owner::kRobot || o == Owner::kHand; };
    const auto is_held = [&](int g) { return held >= 0 && object_[std::size_t(g)] == held; };
    // the judged geom first: the held object, else a robot geom
    if (is_held(g2) || (!is_held(g1) && !is_robot(o1))) {
      std::swap(g1, g2);
      std::swap(o1, o2);
    }
    ContactKind kind;
    if (is_held(g1)) {
      if (o2 == Owner::kHand) continue;  // the hand on what it holds
      if (std::find(allowed_.begin(), allowed_.end(), std::make_pair(held, g2)) != allowed_.end()) continue;
      kind = ContactKind::kHeld;
    } else if (is_robot(o1)) {
      kind = is_robot(o2) ? ContactKind::kSelf : ContactKind::kScene;
      if (kind == ContactKind::kSelf && g2 < g1) std::swap(g1, g2);
    } else {
      continue;  // free objects against the scene: physics
    }
    const auto key = std::make_pair(g1, g2);
    auto it = std::find(pair_.begin(), pair_.end(), key);
    if (it == pair_.end()) {
      pair_.push_back(key);
      step_force_.push_back(0.0);
      recent_.emplace_back();
      ContactEvent e;
      e.t = t;
      e.geom1 = geom_name(m, g1);
      e.geom2 = geom_name(m, g2);
      e.kind = kind;
      contacts_.push_back(e);
      it = pair_.end() - 1;
    }
    const std::size_t i = std::size_t(it - pair_.begin());
    ContactEvent& e = contacts_[i];
    e.depth = std::max(e.depth, -con.dist);
    if (kind == ContactKind::kHeld) {
      if (-con.dist > kHeldPenetration && !e.collision) {
        e.collision = true;
        e.t_collision = t;
        found = collided_ = true;
      }
    } else if (con.efc_address >= 0) {
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      step_force_[i] += f[0];
    }
  }
  // the force each robot pair held over the last kCollisionHold (its smallest over the steps
  // that span it)
  const std::size_t span = static_cast<std::size_t>(std::lround(kCollisionHold / m->opt.timestep)) + 1;
  for (std::size_t i = 0; i < pair_.size(); ++i) {
    ContactEvent& e = contacts_[i];
    if (e.kind == ContactKind::kHeld) continue;
    std::vector<double>& window = recent_[i];
    window.push_back(step_force_[i]);
    if (window.size() > span) window.erase(window.begin());
    if (window.size() < span) continue;
    const double held_force = *std::min_element(window.begin(), window.end());
    e.force = std::max(e.force, held_force);
    if (held_force > kCollisionForce && !e.collision) {
      e.collision = true;
      e.t_collision = t;
      found = collided_ = true;
    }
  }
  return found;
}

std::vector<ContactEvent> ContactRule::collisions() const {
  std::vector<ContactEvent> out;
  for (const ContactEvent& e : contacts_) {
    if (e.collision) out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ContactEvent& a, const ContactEvent& b) { return a.t_collision < b.t_collision; });
  return out;
}

}  // namespace furrow::sim

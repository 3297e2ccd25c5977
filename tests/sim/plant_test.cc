// Session 3's plant (models/scenes/harvesting_plant.xml): leaves yield under the hand, side stems
// are sprung hinges that a brushing hand bends and a hard push still fails as a collision, the
// stems rest at their home pose, and `replay` harvests every fruit for demonstrator seeds 1-3.
#include <furrow/sim/arm_ik.h>
#include <furrow/sim/contacts.h>
#include <furrow/sim/executor.h>
#include <furrow/sim/judge.h>
#include <furrow/sim/model.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/task_yaml.h"

namespace furrow::sim {
namespace {

/// The demonstrator seeds `replay` must pass on the plant (issue 13: seeds 1-3).
constexpr std::uint64_t kSeeds[] = {1, 2, 3};
/// The seed of the single-episode tests below.
constexpr std::uint64_t kDemoSeed = io::kDefaultDemoSeed;

/// The leaf that hangs in front of a fruit across the hand's approach, and that fruit.
constexpr const char* kFrontLeaf = "leaf_7";
constexpr int kLeafFruit = 0;

/// The stem the stem tests push: fruit 2's (the right edge, y -0.38), whose hand path on toward
/// the plant passes nothing else (the main stem and the stake lie ~0.2 m to its left).
constexpr int kStemFruit = 2;
/// From the grasp, the hand draws back this much along its approach [m] (its fingertips 3 cm
/// short of the pedicel's knuckle)...
constexpr double kDrawBack = 0.02;
/// ... and rises this much: the knuckle above the fruit's centre, the side stem's height [m].
constexpr double kRaise = 0.065;
/// Then it moves on along its approach, toward the plant, by one of these [m]: the side stem's
/// last 5 cm (radial, like the approach) pass between the open fingers, the finger on the
/// plant's side meets the stem where it turns toward the main stem (after ~7 cm) and bends it
/// aside (yaw), and the stem reaches its 0.3 rad stop after ~11.5 cm.
/// A brush: a bend of ~0.11 rad, 3.5 cm short of the stop.
constexpr double kBrushTravel = 0.08;
/// A push through the stem: 3.5 cm past the stop.
constexpr double kPushTravel = 0.15;
/// Durations of the draw-back-and-rise and of the move on, and the final hold [s] (a calm pace:
/// minimum jerk peaks at 15/8 of the mean speed, under 0.09 m/s here).
constexpr double kRiseTime = 1.5;
constexpr double kPushTime = 4.0;
constexpr double kHoldTime = 0.5;
/// A brushed stem bends at least this much [rad] (it is a spring, not a rigid post).
constexpr double kMinBend = 0.02;
/// The stems' stop: their joints' range (the scene's class side_stem says why) [rad].
constexpr double kStemRange = 0.3;
/// Undisturbed, a stem stays this close to its home pose over kRestTime [rad] (its springref
/// carries its weight).
constexpr double kRestTol = 1e-3;
constexpr double kRestTime = 2.0;
/// Frames recorded per simulated second where a test reads the stems' angles.
constexpr double kFps = 50.0;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool is_hand_geom(const std::string& g) { return starts_with(g, "gripper_"); }

/// The plant task, its scene, its fruits and the demonstrator's recording at each fruit.
struct Plant {
  TaskSpec task;
  kinematics::Chain chain;
  ModelPtr model;
  std::vector<Eigen::Vector3d> fruits;
  std::map<std::uint64_t, std::vector<Demonstration>> truth;  ///< by seed
};

const Plant& plant() {
  static const Plant p = [] {
    Plant q{episode::plant_task(io::load_task_by_name("harvesting")), io::load_tiago_chain(), nullptr, {}, {}};
    q.model = load_model(q.task.scene);
    q.fruits = episode::plant_fruits(q.model, q.task.scene);
    for (std::uint64_t seed : kSeeds) q.truth[seed] = episode::plant_truth(q.task, q.chain, q.fruits, seed);
    return q;
  }();
  return p;
}

std::string contacts_text(const ExecutionResult& r) {
  std::string out;
  for (const ContactEvent& c : r.contacts) out += "  " + c.describe() + (c.collision ? " COLLISION" : "") + "\n";
  return out.empty() ? "  (none)\n" : out;
}

int qpos_of(const ModelPtr& model, const std::string& joint) { return model->jnt_qposadr[joint_id(model, joint)]; }

/// Largest |angle| of a stem joint over the recorded frames [rad].
double max_bend(const ExecutionResult& r, const ModelPtr& model, const std::string& joint) {
  const int a = qpos_of(model, joint);
  double bend = 0.0;
  for (const StateFrame& f : r.frames) bend = std::max(bend, std::abs(f.qpos[std::size_t(a)]));
  return bend;
}

/// Minimum-jerk blend 0 -> 1.
double min_jerk(double s) { return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s); }

/// The recording at fruit kStemFruit up to its grasp, then, with the hand open around the fruit:
/// back kDrawBack along the approach and up kRaise, then `travel` on along the approach, then a
/// hold. Nothing is grasped. Empty if the arm cannot follow (`why` says where).
std::optional<JointPlan> stem_plan(double travel, std::string& why) {
  const Plant& p = plant();
  const Demonstration& demo = p.truth.at(kDemoSeed)[kStemFruit];
  const JointPlan recorded = plan_from_demonstration(demo);
  const int key = recorded.key_sample;
  const double dt = recorded.t(1) - recorded.t(0);
  const int n_rise = int(std::lround(kRiseTime / dt)), n_push = int(std::lround(kPushTime / dt)),
            n_hold = int(std::lround(kHoldTime / dt));
  const int n = key + 1 + n_rise + n_push + n_hold;

  JointPlan plan;
  plan.t = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) * dt);
  plan.q.resize(n, recorded.q.cols());
  plan.tool.resize(n, 3);
  plan.q.topRows(key + 1) = recorded.q.topRows(key + 1);
  plan.tool.topRows(key + 1) = recorded.tool.topRows(key + 1);

  kinematics::ChainData fk = p.chain.make_data();
  const int grasp_frame = p.chain.frame_index("gripper_grasping_frame");
  Eigen::VectorXd q = recorded.q.row(key).transpose();
  p.chain.forward(q, fk);
  const Eigen::Isometry3d at_grasp = p.chain.frame_pose(grasp_frame, fk);
  const Eigen::Vector3d approach = at_grasp.linear() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d p0 = at_grasp.translation();
  const Eigen::Vector3d p1 = p0 - kDrawBack * approach + kRaise * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d p2 = p1 + travel * approach;

  ArmIk ik(p.chain, dt);
  ik.set_posture(q);
  for (int i = key + 1; i < n; ++i) {
    const int k = i - key - 1;
    Eigen::Vector3d pos = p2;
    if (k < n_rise) {
      pos = p0 + min_jerk(double(k + 1) / n_rise) * (p1 - p0);
    } else if (k < n_rise + n_push) {
      pos = p1 + min_jerk(double(k - n_rise + 1) / n_push) * (p2 - p1);
    }
    Eigen::Isometry3d pose = at_grasp;
    pose.translation() = pos;
    const kinematics::IkStatus status = ik.follow(pose, q, q);
    if (!status.success) {
      why = "sample " + std::to_string(k) + " at (" + std::to_string(pos.x()) + ", " + std::to_string(pos.y()) + ", " +
            std::to_string(pos.z()) + "): residual " + std::to_string(status.position_residual) + " m, " +
            std::to_string(status.orientation_residual) + " rad";
      return std::nullopt;
    }
    plan.q.row(i) = q.transpose();
    p.chain.forward(q, fk);
    plan.tool.row(i) = p.chain.frame_pose(grasp_frame, fk).translation().transpose();
  }
  plan.segment_end = {n - 1};
  plan.key_sample = key;
  return plan;
}

ExecutionResult run_stem_plan(double travel) {
  const Plant& p = plant();
  std::string why;
  const std::optional<JointPlan> plan = stem_plan(travel, why);
  if (!plan) {
    ADD_FAILURE() << "the arm cannot follow the stem plan (travel " << travel << " m): " << why;
    return {};
  }
  Executor executor(p.task, p.model);
  executor.record_frames(kFps);
  return executor.run(*plan, p.fruits[kStemFruit]);
}

TEST(PlantTest, LeavesAreVisualOnly) {
  const ModelPtr& model = plant().model;
  int leaves = 0;
  for (int g = 0; g < model->ngeom; ++g) {
    const std::string name = object_name(model.get(), mjOBJ_GEOM, g);
    if (!starts_with(name, "leaf_")) continue;
    ++leaves;
    EXPECT_EQ(model->geom_contype[g], 0) << name;
    EXPECT_EQ(model->geom_conaffinity[g], 0) << name;
  }
  EXPECT_GT(leaves, 0);
}

TEST(PlantTest, ALeafInTheHandsWayYieldsWithoutFailingTheEpisode) {
  const Plant& p = plant();
  const JointPlan plan = plan_from_demonstration(p.truth.at(kDemoSeed)[kLeafFruit]);
  const Eigen::Vector3d& fruit = p.fruits[kLeafFruit];

  // the hand's path passes through the leaf: with the leaf made a rigid, collidable geom (a copy
  // of the model), the same replay touches it with the hand
  ModelPtr rigid(mj_copyModel(nullptr, p.model.get()), ModelDeleter{"harvesting_plant.xml, rigid leaf"});
  const int leaf = geom_id(rigid, kFrontLeaf);
  rigid->geom_contype[leaf] = 1;
  rigid->geom_conaffinity[leaf] = 1;
  Executor rigid_executor(p.task, rigid);
  const ExecutionResult touched = rigid_executor.run(plan, fruit);
  const bool hand_on_leaf = std::any_of(touched.contacts.begin(), touched.contacts.end(), [](const ContactEvent& c) {
    return c.geom2 == kFrontLeaf && is_hand_geom(c.geom1);
  });
  ASSERT_TRUE(hand_on_leaf) << "the replay at fruit " << kLeafFruit << " does not pass through " << kFrontLeaf
                            << "; contacts with a rigid leaf:\n"
                            << contacts_text(touched);

  // in the scene the leaf yields: no contact with any leaf, and the fruit is harvested
  Executor executor(p.task, p.model);
  const ExecutionResult r = executor.run(plan, fruit);
  for (const ContactEvent& c : r.contacts) EXPECT_FALSE(starts_with(c.geom2, "leaf_")) << c.describe();
  const Verdict v = judge(r);
  EXPECT_TRUE(v.success()) << v.reason << ": " << v.detail << "\n" << contacts_text(r);
}

TEST(PlantTest, SideStemsAreSprungHingesOfTheFixedPlant) {
  const ModelPtr& model = plant().model;
  const int plant_body = body_id(model, "plant");
  EXPECT_EQ(model->body_jntnum[plant_body], 0) << "the plant's base is fixed";
  for (int k = 0; k < episode::kPlantFruits; ++k) {
    const std::string stem = "side_stem_" + std::to_string(k);
    const int b = body_id(model, stem);
    EXPECT_EQ(model->body_rootid[b], plant_body) << stem;
    ASSERT_EQ(model->body_jntnum[b], 2) << stem;
    for (int j = model->body_jntadr[b]; j < model->body_jntadr[b] + 2; ++j) {
      EXPECT_EQ(model->jnt_type[j], mjJNT_HINGE) << stem;
      EXPECT_GT(model->jnt_stiffness[j], 0.0) << stem;
      EXPECT_GT(model->dof_damping[model->jnt_dofadr[j]], 0.0) << stem;
      EXPECT_TRUE(model->jnt_limited[j]) << stem;
      EXPECT_DOUBLE_EQ(model->jnt_range[2 * j + 1], kStemRange) << stem;
    }
    const int g = geom_id(model, stem);
    EXPECT_EQ(model->geom_bodyid[g], b);
    EXPECT_NE(model->geom_contype[g], 0) << stem << " collides";
  }
}

TEST(PlantTest, StemsRestAtTheirHomePose) {
  const ModelPtr& model = plant().model;
  DataPtr data = make_data(model);
  reset_to_keyframe(model, data.get(), "home");
  const int steps = int(std::lround(kRestTime / model->opt.timestep));
  for (int i = 0; i < steps; ++i) mj_step(model.get(), data.get());
  for (int k = 0; k < episode::kPlantFruits; ++k) {
    for (const char* axis : {"_pitch", "_yaw"}) {
      const std::string joint = "side_stem_" + std::to_string(k) + axis;
      EXPECT_NEAR(data->qpos[qpos_of(model, joint)], 0.0, kRestTol) << joint;
    }
  }
}

TEST(PlantTest, AHandBrushingAStemBendsItWithoutACollision) {
  const ModelPtr& model = plant().model;
  const ExecutionResult r = run_stem_plan(kBrushTravel);
  ASSERT_FALSE(r.unstable) << r.unstable_message;
  const std::string stem = "side_stem_" + std::to_string(kStemFruit);
  const auto touch = std::find_if(r.contacts.begin(), r.contacts.end(), [&](const ContactEvent& c) {
    return starts_with(c.geom2, stem) && is_hand_geom(c.geom1);
  });
  ASSERT_NE(touch, r.contacts.end()) << "the hand never touched " << stem << ":\n" << contacts_text(r);
  EXPECT_LT(touch->force, kCollisionForce) << touch->describe();
  EXPECT_TRUE(r.collisions.empty()) << contacts_text(r);
  const double bend = std::max(max_bend(r, model, stem + "_pitch"), max_bend(r, model, stem + "_yaw"));
  EXPECT_GT(bend, kMinBend) << stem << " did not bend";
  EXPECT_LT(bend, kStemRange) << stem << " reached its stop";
  // the episode fails only because nothing was harvested
  const Verdict v = judge(r);
  EXPECT_EQ(v.reason, "goal") << v.detail;
}

TEST(PlantTest, AHandPushingThroughAStemFailsAsACollisionNamingTheStem) {
  const ExecutionResult r = run_stem_plan(kPushTravel);
  ASSERT_FALSE(r.unstable) << r.unstable_message;
  const Verdict v = judge(r);
  EXPECT_EQ(v.reason, "collision") << v.detail << "\n" << contacts_text(r);
  ASSERT_FALSE(r.collisions.empty()) << contacts_text(r);
  const ContactEvent& first = r.collisions.front();
  const std::string stem = "side_stem_" + std::to_string(kStemFruit);
  EXPECT_TRUE(starts_with(first.geom2, stem)) << first.describe();
  EXPECT_TRUE(is_hand_geom(first.geom1)) << first.describe();
  EXPECT_EQ(first.kind, ContactKind::kScene) << first.describe();
  EXPECT_GT(first.force, kCollisionForce) << first.describe();
  EXPECT_NE(v.detail.find(stem), std::string::npos) << v.detail;
}

TEST(PlantTest, ReplayHarvestsEveryFruitForEverySeed) {
  const Plant& p = plant();
  for (std::uint64_t seed : kSeeds) {
    episode::EpisodeRunner runner(p.task, p.chain, io::record_task_demos(p.task, p.chain, seed), p.model);
    for (int f = 0; f < episode::kPlantFruits; ++f) {
      const episode::EpisodeResult r = runner.run_at(episode::MethodSpec(episode::kReplay),
                                                     p.fruits[std::size_t(f)], f, p.truth.at(seed)[std::size_t(f)]);
      EXPECT_TRUE(r.success) << "seed " << seed << ", fruit " << f << ": " << r.reason << ": " << r.detail;
    }
  }
}

}  // namespace
}  // namespace furrow::sim

// ContactPass (sim/collision.h) against MuJoCo's own code path: two mjData, one stepped by
// mj_step, one by ContactPass::step, under the same controls. At every step the contact lists
// must agree field for field, bit for bit, and so must the states: on each task's demonstration
// played in its scene, and on a pile of free boxes, capsules, cylinders and spheres (multi-geom
// bodies, an <exclude>, a parent-child pair) dropped onto a plane and a table. The box test the
// pass puts before the narrowphase never hides a contact the narrowphase finds. A model the pass
// does not handle (a <pair>) steps through MuJoCo itself.
#include <furrow/sim/collision.h>
#include <furrow/sim/executor.h>
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstring>
#include <random>
#include <utility>
#include <string>

#include "furrow/io/demos.h"
#include "furrow/io/task_yaml.h"

namespace furrow::sim {
namespace {

bool same_bits(const mjtNum* a, const mjtNum* b, int n) { return std::memcmp(a, b, sizeof(mjtNum) * std::size_t(n)) == 0; }

/// The first field in which two contacts differ, "" if none.
std::string contact_difference(const mjContact& a, const mjContact& b) {
  if (!same_bits(&a.dist, &b.dist, 1)) return "dist";
  if (!same_bits(a.pos, b.pos, 3)) return "pos";
  if (!same_bits(a.frame, b.frame, 9)) return "frame";
  if (!same_bits(&a.includemargin, &b.includemargin, 1)) return "includemargin";
  if (!same_bits(a.friction, b.friction, 5)) return "friction";
  if (!same_bits(a.solref, b.solref, mjNREF)) return "solref";
  if (!same_bits(a.solimp, b.solimp, mjNIMP)) return "solimp";
  if (!same_bits(&a.mu, &b.mu, 1)) return "mu";
  if (!same_bits(a.H, b.H, 36)) return "H";
  if (a.dim != b.dim) return "dim";
  if (a.geom1 != b.geom1 || a.geom2 != b.geom2) return "geoms";
  if (a.exclude != b.exclude) return "exclude";
  if (a.efc_address != b.efc_address) return "efc_address";
  return "";
}

/// Steps `reference` with mj_step and `data` with the pass, `steps` times, `drive` setting both
/// before each step; fails at the first step whose contacts or state differ. Returns the contacts
/// seen in all.
template <typename Drive>
long expect_same_steps(const mjModel* m, mjData* reference, mjData* data, int steps, Drive drive) {
  const ContactPass pass(m);
  EXPECT_TRUE(pass.handles(m));
  long contacts = 0;
  for (int k = 0; k < steps; ++k) {
    drive(reference);
    drive(data);
    mj_step(m, reference);
    pass.step(m, data);
    EXPECT_EQ(reference->ncon, data->ncon) << "step " << k;
    if (reference->ncon != data->ncon) return contacts;
    for (int c = 0; c < data->ncon; ++c) {
      const std::string diff = contact_difference(reference->contact[c], data->contact[c]);
      EXPECT_EQ(diff, "") << "step " << k << ", contact " << c;
      if (!diff.empty()) return contacts;
    }
    contacts += data->ncon;
    const bool same = same_bits(reference->qpos, data->qpos, m->nq) && same_bits(reference->qvel, data->qvel, m->nv) &&
                      same_bits(reference->qacc, data->qacc, m->nv);
    EXPECT_TRUE(same) << "state differs after step " << k;
    if (!same) return contacts;
  }
  return contacts;
}

class TaskCollisionTest : public ::testing::TestWithParam<std::string> {};

// The demonstration's joint targets with the robot gravity compensated (the task objects rest on
// their supports, the fruit falls), then a sweep of the lowered, outstretched arm across arm_1's
// range, through the scene: resting contacts at every step, the arm's contacts after the demo.
TEST_P(TaskCollisionTest, SameContactsAndStatesAsMujocoAtEveryStep) {
  const TaskSpec task = io::load_task_by_name(GetParam());
  const ModelPtr model = load_model(task.scene);
  const mjModel* m = model.get();
  const Demonstration demo = Demonstrator(task, io::load_tiago_chain()).record(task.middle_target, io::kDefaultDemoSeed);
  const JointPlan plan = plan_from_demonstration(demo);
  const DataPtr reference = make_data(model), data = make_data(model);
  for (mjData* d : {reference.get(), data.get()}) {
    reset_to_keyframe(model, d, "home");
    mj_forward(m, d);
  }
  const int n = int(plan.t.size()), joints = int(plan.q.cols());
  const double dt = plan.t(1) - plan.t(0), t_demo = plan.t(n - 1), t_sweep = 3.0;
  const int arm_1 = 1, arm_4 = 4;  // plan columns: torso, arm_1 .. arm_7
  const double* arm_1_range = m->jnt_range + 2 * mj_name2id(m, mjOBJ_JOINT, "arm_1_joint");
  const int robot = m->body_rootid[mj_name2id(m, mjOBJ_BODY, "base_link")];
  long robot_contacts = 0;  // the robot on itself or the scene
  const long contacts = expect_same_steps(m, reference.get(), data.get(), int((t_demo + t_sweep) / m->opt.timestep), [&](mjData* d) {
    const int i = std::min(int(d->time / dt), n - 1);
    for (int j = 0; j < joints; ++j) d->ctrl[j] = plan.q(i, j);
    if (d->time > t_demo) {
      const double s = (d->time - t_demo) / t_sweep;
      d->ctrl[0] = 0.0;
      d->ctrl[arm_4] = 0.0;
      d->ctrl[arm_1] = arm_1_range[0] + s * (arm_1_range[1] - arm_1_range[0]);
    }
    for (int j = 0; j < kRobotJoints; ++j) d->qfrc_applied[j] = d->qfrc_bias[j];
    if (d == data.get())
      for (int c = 0; c < d->ncon; ++c)
        robot_contacts += m->body_rootid[m->geom_bodyid[d->contact[c].geom1]] == robot ||
                          m->body_rootid[m->geom_bodyid[d->contact[c].geom2]] == robot;
  });
  EXPECT_GT(contacts, 0) << "the episode touched nothing: the comparison tested no contact";
  EXPECT_GT(robot_contacts, 0) << "the arm touched nothing";
}

INSTANTIATE_TEST_SUITE_P(Tasks, TaskCollisionTest, ::testing::Values("digging", "seeding", "irrigation", "harvesting"));

// Session 3's scene: the plant's jointed stems and leaves settle around the fruits from home.
TEST(ContactPassTest, SameContactsAsMujocoOnThePlant) {
  const ModelPtr model = load_model(std::string(FURROW_MODEL_DIR) + "/scenes/harvesting_plant.xml");
  const DataPtr reference = make_data(model), data = make_data(model);
  for (mjData* d : {reference.get(), data.get()}) reset_to_keyframe(model, d, "home");
  const long contacts = expect_same_steps(model.get(), reference.get(), data.get(), 2000, [&](mjData* d) {
    for (int j = 0; j < kRobotJoints; ++j) d->qfrc_applied[j] = d->qfrc_bias[j];
  });
  EXPECT_GT(contacts, 0) << "the plant settled without touching";
}

/// Free bodies of every primitive type (one in three of two geoms) over a plane and a table; a
/// hinged child (filtered against its parent) and an <exclude> between two of the free bodies.
std::string pile(const std::string& contact) {
  std::string bodies;
  // margins and gaps (contacts before touch, some excluded), a priority, solmix and friction
  const char* shapes[] = {R"(type="box" size="0.04 0.03 0.02")",
                          R"(type="capsule" size="0.02 0.04" margin="0.004" gap="0.002")",
                          R"(type="cylinder" size="0.03 0.03" condim="4")",
                          R"(type="sphere" size="0.03" priority="1" friction="0.5 0.01 0.001")",
                          R"(type="ellipsoid" size="0.03 0.02 0.04" solmix="2" solref="0.03 1")"};
  for (int i = 0; i < 12; ++i) {
    const double x = 0.07 * (i % 4) - 0.1, y = 0.07 * ((i / 4) % 3) - 0.07, z = 0.6 + 0.09 * i;
    bodies += "<body name=\"b" + std::to_string(i) + "\" pos=\"" + std::to_string(x) + " " + std::to_string(y) + " " +
              std::to_string(z) + "\" euler=\"" + std::to_string(17 * i) + " " + std::to_string(29 * i) + " 0\"><freejoint/>" +
              "<geom name=\"b" + std::to_string(i) + "_g\" " + shapes[i % 5] + "/>" + (i % 3 == 0 ? std::string("<geom ") + shapes[(i + 2) % 5] + " pos=\"0.04 0 0\"/>" : "") +
              "</body>";
  }
  return R"(<mujoco><worldbody><geom type="plane" size="2 2 0.1"/>
    <body name="table" pos="0 0 0.3"><geom type="box" size="0.12 0.12 0.02"/><geom type="box" size="0.02 0.02 0.15" pos="0 0 -0.15"/></body>
    <body name="arm" pos="0.05 0.02 0.5"><freejoint/><geom type="capsule" size="0.02 0.1" euler="0 90 0"/>
      <body name="forearm" pos="0.12 0 0"><joint type="hinge" axis="0 1 0"/><geom type="box" size="0.08 0.02 0.02" pos="0.08 0 0"/></body>
    </body>)" + bodies + "</worldbody><contact>" + contact + "</contact></mujoco>";
}

TEST(ContactPassTest, SameContactsAsMujocoOnAPileOfPrimitives) {
  const ModelPtr model = load_model_from_string(pile(R"(<exclude body1="b0" body2="b4"/>)"), "pile");
  const DataPtr reference = make_data(model), data = make_data(model);
  const long contacts = expect_same_steps(model.get(), reference.get(), data.get(), 1500, [](mjData*) {});
  EXPECT_GT(contacts, 1500) << "the pile settled without touching";
}

// The box test is sound: at random poses of two primitives, from overlapping to just past their
// bounding spheres, wherever the boxes are apart MuJoCo's narrowphase finds no contact, with and
// without a margin (and it finds contacts, and the boxes are apart, often enough to mean it).
TEST(ContactPassTest, WhereTheBoxesAreApartTheNarrowphaseFindsNothing) {
  constexpr int kPoses = 20000;  // per pair of types and margin
  const std::pair<int, const char*> shapes[] = {{mjGEOM_SPHERE, R"(type="sphere" size="0.04")"},
                                                {mjGEOM_CAPSULE, R"(type="capsule" size="0.02 0.06")"},
                                                {mjGEOM_ELLIPSOID, R"(type="ellipsoid" size="0.05 0.02 0.03")"},
                                                {mjGEOM_CYLINDER, R"(type="cylinder" size="0.03 0.05")"},
                                                {mjGEOM_BOX, R"(type="box" size="0.05 0.02 0.08")"}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), share(0.0, 1.2);
  long tested = 0;
  for (const auto& [type1, shape1] : shapes) {
    for (const auto& [type2, shape2] : shapes) {
      if (type1 > type2) continue;
      for (const double margin : {0.0, 0.01}) {
        const std::string m_attr = " margin=\"" + std::to_string(margin) + "\"";
        const ModelPtr model = load_model_from_string(
            "<mujoco><worldbody><body><freejoint/><geom " + std::string(shape1) + m_attr +
                "/></body><body><freejoint/><geom " + shape2 + m_attr + "/></body></worldbody></mujoco>",
            "two primitives");
        const mjModel* m = model.get();
        const DataPtr data = make_data(model);
        mjtNum half1[3], half2[3];
        if (!detail::pair_boxes(m, 0, 1, margin, half1, half2)) continue;
        const mjfCollision narrowphase = mjCOLLISIONFUNC[type1][type2];
        ASSERT_NE(narrowphase, nullptr);
        const double reach = m->geom_rbound[0] + m->geom_rbound[1] + margin;
        int apart = 0, touching = 0, wrong = 0;
        for (int k = 0; k < kPoses; ++k) {
          mjtNum* q = data->qpos;
          Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
          dir = dir.normalized() * share(rng) * reach;
          q[0] = q[1] = q[2] = 0.0;
          for (int i = 0; i < 3; ++i) q[7 + i] = dir(i);
          for (int body = 0; body < 2; ++body) {
            for (int i = 0; i < 4; ++i) q[7 * body + 3 + i] = unit(rng);
            mju_normalize4(q + 7 * body + 3);
          }
          mj_kinematics(m, data.get());
          mjContact con[mjMAXCONPAIR];
          const int found = narrowphase(m, data.get(), con, 0, 1, margin);
          const bool boxes_apart = detail::boxes_apart(data.get(), 0, half1, 1, half2);
          apart += boxes_apart;
          touching += found > 0;
          wrong += boxes_apart && found > 0;
        }
        EXPECT_EQ(wrong, 0) << shape1 << " and " << shape2 << ", margin " << margin;
        EXPECT_GT(apart, kPoses / 20) << shape1 << " and " << shape2 << ": the boxes were rarely apart";
        EXPECT_GT(touching, kPoses / 20) << shape1 << " and " << shape2 << ": the geoms rarely touched";
        ++tested;
      }
    }
  }
  EXPECT_EQ(tested, 2 * 12) << "every pair of types but sphere-sphere, sphere-capsule and capsule-capsule";
}

TEST(ContactPassTest, AModelWithPredefinedPairsStepsThroughMujoco) {
  const ModelPtr model = load_model_from_string(pile(R"(<pair geom1="b0_g" geom2="b1_g"/>)"), "pile with a pair");
  const ContactPass pass(model.get());
  ASSERT_FALSE(pass.handles(model.get()));
  const DataPtr reference = make_data(model), data = make_data(model);
  for (int k = 0; k < 500; ++k) {
    mj_step(model.get(), reference.get());
    pass.step(model.get(), data.get());
  }
  EXPECT_TRUE(same_bits(reference->qpos, data->qpos, model->nq));
}

}  // namespace
}  // namespace furrow::sim

#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>

namespace furrow::sim {

RobotIndex make_robot_index(const ModelPtr& model) {
  const mjModel* m = model.get();
  RobotIndex robot;
  for (int k = 0; k < kRobotJoints; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const int j = joint_id(model, kRobotJointNames[ku]);
    robot.joint_id[ku] = j;
    robot.joint_qpos_adr[ku] = m->jnt_qposadr[j];
    robot.joint_dof_adr[ku] = m->jnt_dofadr[j];
    // the servo is the actuator whose transmission is this joint
    robot.actuator_id[ku] = -1;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j) {
        robot.actuator_id[ku] = a;
      }
    }
    if (robot.actuator_id[ku] < 0) {
      throw furrow::Error(model_source(model) + ": joint '" + kRobotJointNames[ku] +
                          "' has no position servo");
    }
  }
  robot.grasp_site = site_id(model, "gripper_grasping_frame");
  robot.tool_site = site_id(model, "arm_tool_link");
  return robot;
}

void apply_gravity_compensation(const RobotIndex& robot, mjData* d) {
  for (int dof : robot.joint_dof_adr) d->qfrc_applied[dof] = d->qfrc_bias[dof];
}

void set_robot_configuration(const mjModel* m, const RobotIndex& robot,
                             const std::array<double, kRobotJoints>& q, mjData* d) {
  for (std::size_t k = 0; k < q.size(); ++k) {
    d->qpos[robot.joint_qpos_adr[k]] = q[k];
    d->qvel[robot.joint_dof_adr[k]] = 0.0;
    d->ctrl[robot.actuator_id[k]] = q[k];
  }
  mj_forward(m, d);
}

}  // namespace furrow::sim

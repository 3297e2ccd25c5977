#pragma once
/// \file robot.h
/// Addresses of the Tiago joints, servos and frames in a model that includes
/// models/tiago/tiago_body.xml, and gravity compensation.

#include <furrow/sim/engine.h>

#include <array>
#include <string>

namespace furrow::sim {

/// Number of actuated robot joints: torso, arm_1..arm_7, right and left finger.
inline constexpr int kRobotJoints = 10;

/// PAL joint names in furrow's qpos/ctrl order.
inline constexpr std::array<const char*, kRobotJoints> kRobotJointNames = {
    "torso_lift_joint",
    "arm_1_joint",
    "arm_2_joint",
    "arm_3_joint",
    "arm_4_joint",
    "arm_5_joint",
    "arm_6_joint",
    "arm_7_joint",
    "gripper_right_finger_joint",
    "gripper_left_finger_joint"};

/// The home posture: torso 0.15 m; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0 rad; fingers 0.02 m.
inline constexpr std::array<double, kRobotJoints> kRobotHome = {0.15,  0.20, -1.34, -0.20, 1.94,
                                                                -1.57, 1.37, 0.0,   0.02,  0.02};

/// Where the robot lives inside one model. Build once per model, share read-only.
struct RobotIndex {
  std::array<int, kRobotJoints> joint_id{};        ///< MuJoCo joint id per robot joint
  std::array<int, kRobotJoints> joint_qpos_adr{};  ///< qpos address per robot joint
  std::array<int, kRobotJoints> joint_dof_adr{};   ///< dof (qvel) address per robot joint
  std::array<int, kRobotJoints> actuator_id{};     ///< position servo driving each joint
  int grasp_site = -1;                             ///< site "gripper_grasping_frame"
  int tool_site = -1;                              ///< site "arm_tool_link"
};

/// Look the robot up in `model`.
/// \throws furrow::Error naming the model file and the missing joint/site, or a joint without
///   a servo.
RobotIndex make_robot_index(const ModelPtr& model);

/// Gravity (and Coriolis) compensation of the robot joints: qfrc_applied[dof] = qfrc_bias[dof]
/// for the robot dofs; other dofs are left untouched. qfrc_bias must be current (it is after
/// mj_forward or mj_step).
void apply_gravity_compensation(const RobotIndex& robot, mjData* d);

/// Set the robot's qpos and servo targets to `q` (kRobotJoints values, [m] or [rad]), zero its
/// velocities, then mj_forward. Other dofs are untouched.
void set_robot_configuration(const mjModel* m, const RobotIndex& robot,
                             const std::array<double, kRobotJoints>& q, mjData* d);

}  // namespace furrow::sim

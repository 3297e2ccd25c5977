#pragma once
/// \file chain.h
/// A serial kinematic chain read from a URDF: forward kinematics and geometric Jacobians.
///
/// Model/data split as in MuJoCo (mjModel/mjData) and pinocchio (Model/Data): `Chain` is
/// immutable after loading; `ChainData` holds the per-configuration results and is the only
/// thing the hot path writes. `Chain::forward` and `Chain::jacobian` never allocate.
///
/// Conventions
/// - Every pose is expressed in the frame of the chain's root link (e.g. `base_footprint`).
/// - q (n_joints x 1): revolute and continuous joints in [rad], prismatic joints in [m], in chain
///   order from root to tip.
/// - A joint's motion follows URDF: T_child = T_parent * origin * M(q), where M(q) is the
///   rotation by q about the joint axis (revolute, continuous) or the translation q * axis
///   (prismatic); the axis is given in the child frame (URDF `<axis>`, normalized on load).
/// - Fixed joints are folded into the next joint's origin; the links they carry stay
///   addressable as frames (e.g. `arm_tool_link`, `gripper_grasping_frame`).
/// - The geometric Jacobian J (6 x n_joints) maps qdot to the spatial velocity [v; w] of a point
///   on a frame, linear rows first then angular, both in the root frame (Siciliano et al.,
///   "Robotics: Modelling, Planning and Control", 2009, Eq. 3.30): column j is
///   [z_j x (p - o_j); z_j] for a revolute joint and [z_j; 0] for a prismatic one, with z_j
///   the joint axis and o_j the joint origin in the root frame.

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace furrow::kinematics {

/// Movable joint types (URDF `type`). Fixed joints never appear in a Chain.
enum class JointType { kRevolute, kContinuous, kPrismatic };

/// One movable joint of a chain, as read from the URDF.
struct JointInfo {
  std::string name;        ///< URDF joint name
  std::string child_link;  ///< URDF child link name (the frame that moves with this joint)
  JointType type = JointType::kRevolute;
  /// lower position limit [rad] or [m]; -infinity for continuous joints
  double lower = -std::numeric_limits<double>::infinity();
  /// upper position limit [rad] or [m]; +infinity for continuous joints
  double upper = std::numeric_limits<double>::infinity();
  double velocity = 0.0;  ///< velocity limit [rad/s] or [m/s] (URDF `velocity`; 0 if absent)
  double effort = 0.0;    ///< effort limit [N m] or [N] (URDF `effort`; 0 if absent)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in the child frame [-]
};

/// Per-configuration results of a chain (MuJoCo mjData). Sized once by `Chain::make_data`.
struct ChainData {
  /// segment_pose[0] = identity (root); segment_pose[j + 1] = pose of joint j's child frame in
  /// the root frame, for the configuration last passed to `Chain::forward` ((n_joints + 1) x 1)
  std::vector<Eigen::Isometry3d> segment_pose;
  Eigen::Matrix3Xd joint_axis;    ///< joint axes z_j in the root frame (3 x n_joints) [-]
  Eigen::Matrix3Xd joint_origin;  ///< joint origins o_j in the root frame (3 x n_joints) [m]
};

/// A serial chain between two links of a URDF (root -> tip), with every link on the path and
/// every link hung off the path by fixed joints as an addressable frame.
class Chain {
 public:
  /// Loads the chain from `root_link` to `tip_link` of the URDF file at `path`.
  /// Throws furrow::Error, with a message that starts with `path`, for a missing or
  /// unreadable file, malformed URDF (with urdfdom's message), an unknown link, a tip that is
  /// not a descendant of the root, an unsupported joint type (floating, planar) on the path,
  /// a zero joint axis, or lower > upper.
  static Chain from_urdf_file(const std::string& path, const std::string& root_link,
                              const std::string& tip_link);

  /// As `from_urdf_file`, from URDF text; `source_name` replaces the file name in messages.
  static Chain from_urdf_string(const std::string& urdf_xml, const std::string& root_link,
                                const std::string& tip_link,
                                const std::string& source_name = "<urdf string>");

  /// Number of movable joints n (the size of q).
  int n_joints() const { return static_cast<int>(joints_.size()); }
  const std::vector<JointInfo>& joints() const { return joints_; }      ///< (n_joints), root first
  std::vector<std::string> joint_names() const;                         ///< (n_joints)
  const Eigen::VectorXd& lower_limits() const { return lower_; }        ///< (n_joints) [rad]/[m]
  const Eigen::VectorXd& upper_limits() const { return upper_; }        ///< (n_joints) [rad]/[m]
  const Eigen::VectorXd& velocity_limits() const { return velocity_; }  ///< (n_joints) [/s]
  const Eigen::VectorXd& effort_limits() const { return effort_; }      ///< (n_joints) [N m]/[N]
  const std::string& root_link() const { return root_link_; }
  const std::string& tip_link() const { return tip_link_; }
  const std::string& source_name() const { return source_name_; }  ///< file name for messages

  /// True when every q_i is finite and lower_i <= q_i <= upper_i. q: (n_joints).
  bool within_limits(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Index of the frame named `link` (a link on the chain or fixed to it). Throws
  /// furrow::Error naming the source and the link when it is unknown or not on the chain.
  int frame_index(const std::string& link) const;
  /// Index of the tip frame.
  int tip_frame() const { return tip_frame_; }
  int n_frames() const { return static_cast<int>(frames_.size()); }
  const std::string& frame_name(int frame) const { return frames_.at(frame).name; }
  /// Number of leading joints that move `frame` (its Jacobian columns beyond are zero).
  int frame_n_moving_joints(int frame) const { return frames_.at(frame).segment; }

  /// A ChainData sized for this chain (allocates; do it once).
  ChainData make_data() const;

  /// Forward kinematics of every joint for q (n_joints) into `data`. No allocation.
  /// Precondition (asserted in debug builds): q.size() == n_joints(), data from make_data().
  void forward(const Eigen::Ref<const Eigen::VectorXd>& q, ChainData& data) const;

  /// Pose of `frame` in the root frame, from the last `forward` into `data`.
  Eigen::Isometry3d frame_pose(int frame, const ChainData& data) const {
    const Frame& f = frames_[static_cast<std::size_t>(frame)];
    return data.segment_pose[static_cast<std::size_t>(f.segment)] * f.offset;
  }

  /// Geometric Jacobian (6 x n_joints; rows [v; w], root frame) of the point `point_in_frame`
  /// [m] (given in `frame`'s coordinates; zero = the frame origin), from the last `forward`
  /// into `data`. No allocation. Columns of joints that do not move the frame are zero.
  void jacobian(int frame, const ChainData& data, Eigen::Ref<Eigen::Matrix<double, 6, -1>> jac,
                const Eigen::Vector3d& point_in_frame = Eigen::Vector3d::Zero()) const;

  /// Convenience: pose of the frame named `link` at q (n_joints). Allocates a ChainData;
  /// use forward + frame_pose in loops. Throws furrow::Error for a bad name or q size.
  Eigen::Isometry3d pose(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& link) const;

  /// Throws furrow::Error naming `what` when q is not (n_joints) or has a non-finite entry.
  void check_configuration(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const std::string& what) const;

 private:
  struct Frame {
    std::string name;
    int segment = 0;  ///< index into ChainData::segment_pose (0 = root, j + 1 = joint j)
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< segment -> frame
  };

  std::string source_name_, root_link_, tip_link_;
  std::vector<JointInfo> joints_;
  /// fixed transform from the previous segment frame to joint j's frame at q_j = 0 (n_joints)
  std::vector<Eigen::Isometry3d> joint_origin_;
  std::vector<Frame> frames_;
  std::map<std::string, int> frame_by_name_;
  /// links of the URDF that are not frames of this chain -> why (for error messages)
  std::map<std::string, std::string> off_chain_links_;
  int tip_frame_ = 0;
  Eigen::VectorXd lower_, upper_, velocity_, effort_;

  friend class ChainBuilder;
};

}  // namespace furrow::kinematics

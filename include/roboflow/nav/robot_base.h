#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "roboflow/nav/geometry2d.h"

namespace roboflow::nav {

// A model the navigation stack cannot drive or map (missing base joints or
// actuators, an unsupported geom); the message names what is wrong. Thrown
// while a navigator is being set up, never during a run.
class NavConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How an actuator moves its base joint.
enum class BaseDrive {
  kVelocity,  // <velocity>: ctrl is the joint's target velocity
  kPosition,  // <position>: ctrl is the joint's target position
};

// One of the three planar base joints and the same-named actuator on it.
struct BaseAxis {
  std::string name;
  int joint = -1;
  int qpos = -1;
  int dof = -1;
  int actuator = -1;
  BaseDrive drive = BaseDrive::kVelocity;
  double ctrl_min = -mjMAXVAL;  // ctrlrange when limited
  double ctrl_max = mjMAXVAL;
};

struct BaseOptions {
  // The joints the base moves on: slide along world x, slide along world y,
  // hinge about world z (the PR2 model's names).
  std::array<std::string, 3> joint_names = {"base_x", "base_y", "base_yaw"};
  // Bodies that belong to the robot: the subtree of `robot_root` (default:
  // the child of the world that carries the base joints), plus these.
  std::string robot_root;
  std::vector<std::string> extra_robot_bodies;
};

// The planar base, resolved from a compiled model.
struct BaseLayout {
  std::array<BaseAxis, 3> axes;  // x, y, yaw
  int base_body = -1;            // body of the yaw joint: its frame is the base frame B
  int root_body = -1;            // topmost robot body (child of the world)
  std::vector<bool> robot_body;  // per body id: part of the robot

  // X_MB from the base joints through forward kinematics already computed in
  // `data` (mj_kinematics / mj_step1): the robot's odometry. The yaw is the
  // hinge's own angle plus its zero offset, so it stays continuous over turns.
  Pose2d Pose(const mjData* data) const;
  // Velocity of B in the map: (x dot, y dot, yaw rate), from the joint rates.
  Eigen::Vector3d Velocity(const mjData* data) const;
  // Geoms of the robot's bodies.
  std::vector<int> RobotGeoms(const mjModel* model) const;

  double yaw_offset = 0.0;  // yaw of B minus the hinge's qpos
};

// Throws NavConfigError when a joint or its actuator is missing, an axis is
// not the expected world axis, an actuator is neither a velocity nor a
// position servo, or the yaw hinge precedes a slide (the slides would then
// turn with the base). `data` must hold kinematics (mj_forward).
BaseLayout ResolveBase(const mjModel* model, const mjData* data, const BaseOptions& options = {});

}  // namespace roboflow::nav

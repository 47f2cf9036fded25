#pragma once

#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "roboflow/control/controller.h"
#include "roboflow/nav/geometry2d.h"
#include "roboflow/nav/planner.h"
#include "roboflow/nav/robot_base.h"

namespace roboflow::nav {

// PR2 base controller limits (fact table S7).
struct BaseLimits {
  double max_speed = 1.0;      // m/s, norm of the planar velocity
  double max_yaw_rate = 2.0;   // rad/s
  double max_accel = 2.0;      // m/s^2, norm of the planar acceleration
  double max_yaw_accel = 2.0;  // rad/s^2
};

// One instant of a trajectory: the reference pose and its rate.
struct TrajectorySample {
  Pose2d pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // x dot, y dot, yaw rate
  int segment = 0;                                     // index of the path segment (waypoint i to i + 1)
};

// A path timed under velocity and acceleration limits. Each segment is driven
// along one progress variable s (translation and turn in proportion, so the
// base moves straight while turning steadily), with s measured so that
// ds/dt <= max_speed keeps both the speed and the yaw rate within limits.
// Speed at each waypoint is limited so that the change of direction there,
// done at the acceleration limit, leaves the reference by at most
// `corner_deviation` (m) and `corner_yaw_deviation` (rad); then forward and
// backward passes make every segment a trapezoid (or triangle) profile.
// At each interior waypoint the velocity change is spread over a window
// centred on the corner (a parabolic blend at the acceleration limit), so the
// reference itself is smooth and cuts the corner by that deviation.
class Trajectory {
 public:
  Trajectory() = default;
  // `initial_velocity` (x dot, y dot, yaw rate): the base's velocity now; its
  // component along the first segment is the profile's starting speed.
  Trajectory(const Path& path, const BaseLimits& limits, const Eigen::Vector3d& initial_velocity,
             double corner_deviation = 0.005, double corner_yaw_deviation = 0.01);

  // t in seconds since the start; clamped to [0, duration()].
  TrajectorySample At(double t) const;
  double duration() const { return duration_; }
  const Path& path() const { return path_; }
  bool empty() const { return path_.waypoints.empty(); }

 private:
  struct Segment {
    Pose2d from;
    Pose2d to;
    double length = 0.0;   // progress units
    double accel = 0.0;    // progress units / s^2
    double v_start = 0.0;  // progress rate at the ends and at the top
    double v_end = 0.0;
    double v_peak = 0.0;
    double lead = 0.0;  // progress driven at v_start / v_end for the corner blends
    double tail = 0.0;
    double t_lead = 0.0;
    double t_accel = 0.0;
    double t_cruise = 0.0;
    double t_decel = 0.0;
    double t_tail = 0.0;
    double t0 = 0.0;   // start time
    int waypoint = 0;  // index of `from` in the path
  };
  struct Blend {
    double time = 0.0;  // when the unblended reference passes the corner
    double window = 0.0;
    Eigen::Vector3d jump = Eigen::Vector3d::Zero();  // velocity change
  };
  Path path_;
  std::vector<Segment> segments_;
  std::vector<Blend> blends_;
  double duration_ = 0.0;
};

struct FollowerOptions {
  BaseLimits limits;
  // The reference uses this share of each limit; the rest is headroom for
  // the feedback that corrects tracking errors.
  double profile_fraction = 0.85;
  double corner_deviation = 0.005;
  double corner_yaw_deviation = 0.01;
  double position_gain = 3.0;  // 1/s: velocity per metre of error
  double yaw_gain = 3.0;       // 1/s
  // Arrived: (nearly) at rest and either within the tight `arrive_*`
  // bounds or, after `settle_time` at rest, within the tolerance (a base
  // that cannot settle closer, e.g. pressed against something, still counts).
  double position_tolerance = 0.05;
  double yaw_tolerance = 0.05;
  double arrive_position = 0.005;
  double arrive_yaw = 0.005;
  double settle_time = 0.5;
  double settle_speed = 0.02;     // m/s
  double settle_yaw_rate = 0.05;  // rad/s
  // Velocity servos respond with a lag tau = M / kv (M: the joint's inertia
  // from the mass matrix). Adding tau times the command's rate of change to
  // ctrl cancels it, so the base moves as commanded and stays on the path
  // at corners.
  bool lag_compensation = true;
  // Position-servo bases: how far the integrated set point may run ahead of
  // the measured joint.
  double max_setpoint_lead = 0.2;
};

enum class FollowerState {
  kIdle,      // holding the base where it stopped
  kTracking,  // following a trajectory
  kArrived,   // trajectory done, within tolerance and at rest; holding there
  kStopping,  // braking at the acceleration limit, then kIdle
};

// Holonomic path following for the planar base, as a control::Controller
// (register it with the stepping loop; it runs between mj_step1 and mj_step2).
// Command = reference velocity + proportional feedback on the pose error, in
// the map frame; then clamped to the speed limits and rate-limited against the
// previous command so that the commanded acceleration never exceeds the
// limits. Velocity servos get the command as ctrl, position servos an
// integrated set point. The pose comes from the base joints (odometry).
class PathFollower : public control::Controller {
 public:
  PathFollower(const BaseLayout& base, FollowerOptions options = {});

  // Starts following `path` now (data->time) from the current state. The
  // path should begin at the current pose; its first waypoint is used as is.
  void Follow(const Path& path, const mjData* data);
  // Brakes to a stop and holds there.
  void Stop(const mjData* data);
  void Update(const mjModel* model, mjData* data) override;

  FollowerState state() const { return state_; }
  const Trajectory& trajectory() const { return trajectory_; }
  // Reference time since Follow(); the trajectory's duration once done.
  double elapsed(const mjData* data) const;
  // Segment of the path currently tracked.
  int segment() const { return segment_; }
  // Last command: x dot, y dot, yaw rate in the map frame.
  const Eigen::Vector3d& command() const { return command_; }
  const FollowerOptions& options() const { return options_; }
  const BaseLayout& base() const { return base_; }

 private:
  void Write(const mjModel* model, mjData* data, const Eigen::Vector3d& command);
  void StartFromMeasured(const mjData* data);

  BaseLayout base_;
  FollowerOptions options_;
  FollowerState state_ = FollowerState::kIdle;
  Trajectory trajectory_;
  double start_time_ = 0.0;
  int segment_ = 0;
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d command_rate_ = Eigen::Vector3d::Zero();
  bool have_command_ = false;
  double still_since_ = -1.0;
  bool hold_valid_ = false;
  Pose2d hold_;
  Eigen::Vector3d setpoint_ = Eigen::Vector3d::Zero();  // position servos: joint targets
  bool setpoint_valid_ = false;
};

}  // namespace roboflow::nav

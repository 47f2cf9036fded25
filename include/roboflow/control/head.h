#pragma once

#include <mujoco/mujoco.h>

#include "roboflow/control/controller.h"
#include "roboflow/control/pose.h"
#include "roboflow/control/robot.h"

namespace roboflow::control {

struct HeadOptions {
  double speed = 1.0;          // rad/s of the larger of the two joint moves
  double min_duration = 0.2;   // s
  double tolerance = 0.01;     // rad: settled when both joints are this close
  double settle_speed = 0.05;  // rad/s: ... and this slow
};

struct HeadCommand {
  double pan = 0.0;  // the target actually commanded (clamped to the joint ranges)
  double tilt = 0.0;
  bool clamped = false;   // the request was outside the PR2's limits
  double duration = 0.0;  // s of the planned move
};

// Points the head: smooth pan/tilt moves tracked by the head's position
// servos. Register it with the Stepper.
class HeadController : public Controller {
 public:
  HeadController(const mjModel* model, HeadLayout head, HeadOptions options = {});

  // Starts a move to (pan, tilt) rad, now (data->time); out-of-range values
  // are clamped into the joint ranges and reported.
  HeadCommand LookAt(const mjData* data, double pan, double tilt);
  // The move has ended and the head is on target and still.
  bool Settled(const mjData* data) const;

  const HeadLayout& head() const { return head_; }
  void Update(const mjModel* model, mjData* data) override;

 private:
  HeadLayout head_;
  HeadOptions options_;
  bool active_ = false;
  double start_time_ = 0.0;
  double duration_ = 0.0;
  double start_pan_ = 0.0, start_tilt_ = 0.0;
  double goal_pan_ = 0.0, goal_tilt_ = 0.0;
};

// X_WC of the head camera (MuJoCo camera frame: x right, y up, looking along
// -z) from the kinematics in `data`: the pose the renderer draws from.
Pose HeadCameraPose(const mjData* data, const HeadLayout& head);

}  // namespace roboflow::control

#include "roboflow/control/head.h"

#include <algorithm>
#include <cmath>

namespace roboflow::control {

HeadController::HeadController(const mjModel* model, HeadLayout head, HeadOptions options)
    : head_(std::move(head)), options_(options) {
  if (head_.pan.actuator < 0 || head_.tilt.actuator < 0 || head_.pan.actuator >= model->nu ||
      head_.tilt.actuator >= model->nu) {
    throw RobotModelError("the head joints need position actuators");
  }
}

HeadCommand HeadController::LookAt(const mjData* data, double pan, double tilt) {
  HeadCommand command;
  command.pan = head_.pan.Clamp(pan);
  command.tilt = head_.tilt.Clamp(tilt);
  command.clamped = command.pan != pan || command.tilt != tilt;
  start_pan_ = data->qpos[head_.pan.qpos];
  start_tilt_ = data->qpos[head_.tilt.qpos];
  goal_pan_ = command.pan;
  goal_tilt_ = command.tilt;
  const double largest = std::max(std::abs(goal_pan_ - start_pan_), std::abs(goal_tilt_ - start_tilt_));
  duration_ = std::max(options_.min_duration, largest / options_.speed);
  start_time_ = data->time;
  active_ = true;
  command.duration = duration_;
  return command;
}

bool HeadController::Settled(const mjData* data) const {
  if (!active_) return false;
  if (data->time < start_time_ + duration_) return false;
  const bool on_target = std::abs(data->qpos[head_.pan.qpos] - goal_pan_) <= options_.tolerance &&
                         std::abs(data->qpos[head_.tilt.qpos] - goal_tilt_) <= options_.tolerance;
  const bool still = std::abs(data->qvel[head_.pan.dof]) <= options_.settle_speed &&
                     std::abs(data->qvel[head_.tilt.dof]) <= options_.settle_speed;
  return on_target && still;
}

void HeadController::Update(const mjModel* /*model*/, mjData* data) {
  if (!active_) return;
  const double s = duration_ > 0.0 ? std::clamp((data->time - start_time_) / duration_, 0.0, 1.0) : 1.0;
  const double blend = s * s * (3.0 - 2.0 * s);
  data->ctrl[head_.pan.actuator] = start_pan_ + (goal_pan_ - start_pan_) * blend;
  data->ctrl[head_.tilt.actuator] = start_tilt_ + (goal_tilt_ - start_tilt_) * blend;
}

Pose HeadCameraPose(const mjData* data, const HeadLayout& head) { return CameraPose(data, head.camera); }

}  // namespace roboflow::control

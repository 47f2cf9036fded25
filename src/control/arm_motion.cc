#include "roboflow/control/arm_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace roboflow::control {

double MoveDuration(const Pose& from, const Pose& to) {
  const double translation = (to.p - from.p).norm();
  const double alignment = std::min(1.0, std::abs(from.q.normalized().dot(to.q.normalized())));
  const double d = std::max(translation, 0.2 * (1.0 - alignment));
  return std::max(d / 0.2, 0.5);
}

ArmJoints JointTrajectory::At(double time) const {
  const double s = duration > 0.0 ? std::clamp((time - start_time) / duration, 0.0, 1.0) : 1.0;
  // Cubic ease: zero velocity at both ends, so the servos are not kicked.
  const double blend = s * s * (3.0 - 2.0 * s);
  ArmJoints q{};
  for (size_t i = 0; i < q.size(); ++i) q[i] = start[i] + (goal[i] - start[i]) * blend;
  return q;
}

ArmController::ArmController(const mjModel* model, ArmLayout arm, MotionOptions options)
    : arm_(std::move(arm)), options_(options) {
  for (size_t i = 0; i < arm_.joints.size(); ++i) {
    const JointInfo& joint = arm_.joints[i];
    if (joint.actuator < 0 || joint.actuator >= model->nu) {
      throw RobotModelError("arm joint '" + joint.name + "' has no position actuator");
    }
    // Terminal speed: the servo's largest force against the joint damping.
    const double damping = model->dof_damping[joint.dof];
    const bool force_limited = model->actuator_forcelimited[joint.actuator] != 0;
    const double force = force_limited
                             ? std::min(std::abs(model->actuator_forcerange[2 * joint.actuator]),
                                        std::abs(model->actuator_forcerange[2 * joint.actuator + 1]))
                             : 0.0;
    top_speed_[i] = force_limited && damping > 0.0 ? options_.speed_fraction * force / damping
                                                   : std::numeric_limits<double>::infinity();
  }
  stall_since_.fill(-1.0);
}

double ArmController::FeasibleDuration(const ArmJoints& start, const ArmJoints& goal) const {
  // The cubic ease peaks at 1.5x the mean speed.
  double duration = 0.0;
  for (size_t i = 0; i < start.size(); ++i) {
    duration = std::max(duration, 1.5 * std::abs(goal[i] - start[i]) / top_speed_[i]);
  }
  return duration;
}

double ArmController::MoveTo(const mjData* data, const ArmJoints& goal, double duration) {
  for (size_t i = 0; i < goal.size(); ++i) {
    if (!std::isfinite(goal[i])) {
      throw std::invalid_argument("arm goal for '" + arm_.joints[i].name + "' is not a number");
    }
  }
  if (!std::isfinite(duration)) throw std::invalid_argument("arm move duration is not a number");
  trajectory_.start = ReadArmJoints(data, arm_);
  for (size_t i = 0; i < goal.size(); ++i) {
    const JointInfo& joint = arm_.joints[i];
    trajectory_.goal[i] =
        joint.limited
            ? joint.Clamp(goal[i])
            : trajectory_.start[i] + std::remainder(goal[i] - trajectory_.start[i], 2.0 * std::numbers::pi);
  }
  trajectory_.start_time = data->time;
  requested_duration_ = std::max(0.0, duration);
  trajectory_.duration = std::max(requested_duration_, FeasibleDuration(trajectory_.start, trajectory_.goal));
  command_ = trajectory_.start;
  has_command_ = true;
  phase_ = Phase::kMoving;
  stall_since_.fill(-1.0);
  report_.reset();
  return trajectory_.duration;
}

void ArmController::Hold(const mjData* data) {
  command_ = ReadArmJoints(data, arm_);
  has_command_ = true;
  phase_ = Phase::kIdle;
}

void ArmController::Command(mjData* data) const {
  for (size_t i = 0; i < command_.size(); ++i) data->ctrl[arm_.joints[i].actuator] = command_[i];
}

void ArmController::Finish(const mjData* data, MotionOutcome outcome, int worst, double error) {
  MotionReport report;
  report.outcome = outcome;
  report.requested_duration = requested_duration_;
  report.planned_duration = trajectory_.duration;
  report.time_taken = data->time - trajectory_.start_time;
  report.worst_joint = worst;
  report.worst_joint_name = arm_.joints[static_cast<size_t>(worst)].name;
  report.worst_error = error;
  report.goal = trajectory_.goal;
  report.final_joints = ReadArmJoints(data, arm_);
  report_ = report;
  phase_ = Phase::kIdle;
  if (outcome == MotionOutcome::kObstructed) {
    // Stop pushing: the servos hold where the arm is now, not where it was
    // told to go.
    command_ = report.final_joints;
  }
}

void ArmController::Update(const mjModel* /*model*/, mjData* data) {
  if (!has_command_) return;
  const double now = data->time;
  if (phase_ == Phase::kMoving) {
    command_ = trajectory_.At(now);
    if (now >= trajectory_.end_time()) {
      command_ = trajectory_.goal;
      phase_ = Phase::kSettling;
    }
  }
  if (phase_ == Phase::kMoving || phase_ == Phase::kSettling) {
    const ArmJoints q = ReadArmJoints(data, arm_);
    // A joint far behind its command that has stopped moving is blocked.
    for (size_t i = 0; i < q.size(); ++i) {
      const double lag = std::abs(command_[i] - q[i]);
      const double speed = std::abs(data->qvel[arm_.joints[i].dof]);
      if (lag > options_.stall_error && speed < options_.stall_velocity) {
        if (stall_since_[i] < 0.0) stall_since_[i] = now;
        if (now - stall_since_[i] >= options_.stall_time) {
          Finish(data, MotionOutcome::kObstructed, static_cast<int>(i), lag);
          Command(data);
          return;
        }
      } else {
        stall_since_[i] = -1.0;
      }
    }
    if (phase_ == Phase::kSettling) {
      int worst = 0;
      double worst_error = 0.0;
      for (size_t i = 0; i < q.size(); ++i) {
        const double error = std::abs(trajectory_.goal[i] - q[i]);
        if (error > worst_error) {
          worst_error = error;
          worst = static_cast<int>(i);
        }
      }
      if (worst_error <= options_.joint_tolerance) {
        Finish(data, MotionOutcome::kReached, worst, worst_error);
      } else if (now >= trajectory_.end_time() + options_.settle_window) {
        Finish(data, MotionOutcome::kObstructed, worst, worst_error);
      }
    }
  }
  Command(data);
}

}  // namespace roboflow::control

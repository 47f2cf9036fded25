#include "roboflow/control/arm_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "roboflow/control/model_query.h"

namespace roboflow::control {
namespace {}  // namespace

std::string_view ObstructionCauseName(ObstructionCause cause) {
  switch (cause) {
    case ObstructionCause::kNone:
      return "none";
    case ObstructionCause::kStalled:
      return "stalled";
    case ObstructionCause::kContact:
      return "contact";
    case ObstructionCause::kMissedTarget:
      return "missed_target";
  }
  return "none";
}

std::string DescribeObstruction(const MotionReport& report) {
  std::string contacts;
  for (const ArmContact& contact : report.contacts) {
    contacts += fmt::format("{}{} touches {} ({:.1f} N)", contacts.empty() ? "" : ", ", contact.link,
                            contact.other, contact.force);
  }
  switch (report.cause) {
    case ObstructionCause::kContact:
      return contacts;
    case ObstructionCause::kStalled:
      return fmt::format("{} stalled {:.3f} rad behind its command{}{}", report.worst_joint_name,
                         report.worst_error, contacts.empty() ? "" : "; ", contacts);
    case ObstructionCause::kMissedTarget:
      return fmt::format("the tool stopped {:.3f} m / {:.3f} rad from its target, {} off by {:.3f} rad",
                         report.tool_position_error, report.tool_orientation_error, report.worst_joint_name,
                         report.worst_error);
    case ObstructionCause::kNone:
      break;
  }
  return "reached";
}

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
    : model_(model), arm_(std::move(arm)), options_(options), scratch_(core::MakeData(model)) {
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
  // The tool's kinematic chain: every joint from the tool body to the world
  // (arm, torso, base). Only these are copied for forward kinematics.
  for (int b = arm_.tool_body; b > 0; b = model->body_parentid[b]) {
    for (int j = model->body_jntadr[b]; j >= 0 && j < model->body_jntadr[b] + model->body_jntnum[b]; ++j) {
      const int type = model->jnt_type[j];
      const int width = type == mjJNT_FREE ? 7 : type == mjJNT_BALL ? 4 : 1;
      for (int k = 0; k < width; ++k) chain_qpos_.push_back(model->jnt_qposadr[j] + k);
    }
  }
  // The arm's links: the subtree of its first joint's body; the hand: the
  // subtree of the tool body; the robot: every body of the base's tree.
  const int arm_root = model->jnt_bodyid[arm_.joints[0].joint];
  const int robot_root = model->body_rootid[arm_root];
  arm_geom_.assign(static_cast<size_t>(model->ngeom), 0);
  robot_geom_.assign(static_cast<size_t>(model->ngeom), false);
  for (int g = 0; g < model->ngeom; ++g) {
    const int body = model->geom_bodyid[g];
    robot_geom_[g] = model->body_rootid[body] == robot_root && robot_root != 0;
    if (InSubtreeOf(model, body, arm_.tool_body)) {
      arm_geom_[g] = 2;
    } else if (InSubtreeOf(model, body, arm_root)) {
      arm_geom_[g] = 1;
    }
  }
}

Pose ArmController::ToolPose(const mjData* data, const ArmJoints& joints) const {
  for (int address : chain_qpos_) scratch_->qpos[address] = data->qpos[address];
  for (size_t i = 0; i < joints.size(); ++i) scratch_->qpos[arm_.joints[i].qpos] = joints[i];
  mj_kinematics(model_, scratch_.get());
  return SitePose(scratch_.get(), arm_.tool_site);
}

std::vector<ArmContact> ArmController::ForeignContacts(const mjModel* model, const mjData* data) const {
  // What the hand touches that moves (not welded to the world) is what it is
  // handling: the object it grasps, holds or pushes. The arm may touch that
  // object anywhere; anything else it touches is in its way.
  std::vector<int> handled;  // weld bodies
  auto other_of = [&](const mjContact& contact, unsigned char kind) {
    if (arm_geom_[contact.geom1] >= kind && !robot_geom_[contact.geom2]) return contact.geom2;
    if (arm_geom_[contact.geom2] >= kind && !robot_geom_[contact.geom1]) return contact.geom1;
    return -1;
  };
  for (int c = 0; c < data->ncon && contact_rule_ == ContactRule::kHandMayHandle; ++c) {
    const int other = other_of(data->contact[c], 2);
    if (other < 0) continue;
    const int weld = model->body_weldid[model->geom_bodyid[other]];
    if (weld != 0 && std::find(handled.begin(), handled.end(), weld) == handled.end())
      handled.push_back(weld);
  }
  std::vector<ArmContact> contacts;
  std::vector<std::pair<int, int>> pairs;  // (arm body, other body), parallel to contacts
  for (int c = 0; c < data->ncon; ++c) {
    const mjContact& contact = data->contact[c];
    const int other = other_of(contact, 1);
    if (other < 0) continue;
    const int weld = model->body_weldid[model->geom_bodyid[other]];
    if (weld != 0 && std::find(handled.begin(), handled.end(), weld) != handled.end()) continue;
    mjtNum force[6];
    mj_contactForce(model, data, c, force);  // contact frame: force[0] is the normal
    const int link = model->geom_bodyid[other == contact.geom1 ? contact.geom2 : contact.geom1];
    const std::pair<int, int> key(link, model->geom_bodyid[other]);
    const auto at = std::find(pairs.begin(), pairs.end(), key);
    if (at == pairs.end()) {
      pairs.push_back(key);
      const char* link_name = mj_id2name(model, mjOBJ_BODY, link);
      contacts.push_back({link_name != nullptr ? link_name : fmt::format("body {}", link),
                          GeomOwnerName(model, other), force[0], weld != 0});
    } else {
      contacts[static_cast<size_t>(at - pairs.begin())].force += force[0];
    }
  }
  std::erase_if(contacts, [&](const ArmContact& contact) { return contact.force < options_.contact_force; });
  return contacts;
}

double ArmController::FeasibleDuration(const ArmJoints& start, const ArmJoints& goal) const {
  // The cubic ease peaks at 1.5x the mean speed.
  double duration = 0.0;
  for (size_t i = 0; i < start.size(); ++i) {
    duration = std::max(duration, 1.5 * std::abs(goal[i] - start[i]) / top_speed_[i]);
  }
  return duration;
}

double ArmController::MoveTo(const mjData* data, const ArmJoints& goal, double duration,
                             const std::optional<Pose>& X_WTool_target) {
  return MoveAlong(data, std::span<const ArmJoints>(&goal, 1), duration, X_WTool_target);
}

double ArmController::MoveAlong(const mjData* data, std::span<const ArmJoints> waypoints, double duration,
                                const std::optional<Pose>& X_WTool_target) {
  if (waypoints.empty()) throw std::invalid_argument("arm move without a goal");
  for (const ArmJoints& waypoint : waypoints) {
    for (size_t i = 0; i < waypoint.size(); ++i) {
      if (!std::isfinite(waypoint[i])) {
        throw std::invalid_argument("arm goal for '" + arm_.joints[i].name + "' is not a number");
      }
    }
  }
  if (!std::isfinite(duration)) throw std::invalid_argument("arm move duration is not a number");
  requested_duration_ = std::max(0.0, duration);
  // The segments: each from the previous waypoint (the first from the
  // arm's joints now), continuous joints the short way round.
  segments_.clear();
  ArmJoints from = ReadArmJoints(data, arm_);
  std::vector<double> lengths;
  double total_length = 0.0;
  for (const ArmJoints& waypoint : waypoints) {
    JointTrajectory segment;
    segment.start = from;
    double length = 0.0;
    for (size_t i = 0; i < waypoint.size(); ++i) {
      const JointInfo& joint = arm_.joints[i];
      segment.goal[i] = joint.limited
                            ? joint.Clamp(waypoint[i])
                            : from[i] + std::remainder(waypoint[i] - from[i], 2.0 * std::numbers::pi);
      length = std::max(length, std::abs(segment.goal[i] - from[i]));
    }
    lengths.push_back(length);
    total_length += length;
    segments_.push_back(segment);
    from = segment.goal;
  }
  // A detour is driven at the joint speed the straight move would have had
  // (the requested duration over the straight path's largest joint change),
  // not squeezed into the straight move's time.
  double straight_length = 0.0;
  for (size_t i = 0; i < kArmDofs; ++i) {
    straight_length =
        std::max(straight_length, std::abs(segments_.back().goal[i] - segments_.front().start[i]));
  }
  const double reference_length = std::max(straight_length, 1e-9);
  double start_time = data->time;
  for (size_t k = 0; k < segments_.size(); ++k) {
    JointTrajectory& segment = segments_[k];
    const double share = segments_.size() == 1 ? 1.0
                         : total_length > 0.0  ? lengths[k] / std::min(reference_length, total_length)
                                               : 0.0;
    segment.start_time = start_time;
    segment.duration = std::max(requested_duration_ * share, FeasibleDuration(segment.start, segment.goal));
    start_time = segment.end_time();
  }
  segment_ = 0;
  trajectory_ = segments_.front();
  X_WTool_target_ = X_WTool_target ? *X_WTool_target : ToolPose(data, segments_.back().goal);
  foreign_contact_since_ = -1.0;
  sensed_contacts_.clear();
  command_ = trajectory_.start;
  has_command_ = true;
  phase_ = Phase::kMoving;
  stall_since_.fill(-1.0);
  report_.reset();
  return PlannedDuration();
}

double ArmController::PlannedDuration() const {
  double total = 0.0;
  for (const JointTrajectory& segment : segments_) total += segment.duration;
  return total;
}

void ArmController::Hold(const mjData* data) {
  command_ = ReadArmJoints(data, arm_);
  has_command_ = true;
  phase_ = Phase::kIdle;
}

void ArmController::Command(mjData* data) const {
  for (size_t i = 0; i < command_.size(); ++i) data->ctrl[arm_.joints[i].actuator] = command_[i];
}

void ArmController::Finish(const mjData* data, ObstructionCause cause, int worst, double error,
                           std::vector<ArmContact> contacts) {
  MotionReport report;
  report.outcome = cause == ObstructionCause::kNone ? MotionOutcome::kReached : MotionOutcome::kObstructed;
  report.cause = cause;
  report.requested_duration = requested_duration_;
  report.planned_duration = PlannedDuration();
  report.time_taken = data->time - segments_.front().start_time;
  report.worst_joint = worst;
  report.worst_joint_name = arm_.joints[static_cast<size_t>(worst)].name;
  report.worst_error = error;
  report.goal = segments_.back().goal;
  report.final_joints = ReadArmJoints(data, arm_);
  const Pose X_WTool = ToolPose(data, report.final_joints);
  report.tool_position_error = (X_WTool.p - X_WTool_target_.p).norm();
  report.tool_orientation_error = RotationAngle(X_WTool.q, X_WTool_target_.q);
  report.contacts = std::move(contacts);
  phase_ = Phase::kIdle;
  if (report.outcome == MotionOutcome::kObstructed) {
    // Stop pushing: the servos hold where the arm is now, not where it was
    // told to go.
    command_ = report.final_joints;
  }
  report_ = std::move(report);
}

void ArmController::AfterStep(const mjModel* model, const mjData* data) {
  if (phase_ == Phase::kMoving || phase_ == Phase::kSettling) {
    sensed_contacts_ = ForeignContacts(model, data);
  } else {
    sensed_contacts_.clear();
  }
}

void ArmController::Update(const mjModel* /*model*/, mjData* data) {
  if (!has_command_) return;
  const double now = data->time;
  if (phase_ == Phase::kMoving) {
    // On to the next segment once this one has ended (the segments are
    // back to back, so no step is lost between them).
    while (now >= trajectory_.end_time() && segment_ + 1 < segments_.size()) {
      trajectory_ = segments_[++segment_];
    }
    command_ = trajectory_.At(now);
    if (now >= trajectory_.end_time()) {
      command_ = trajectory_.goal;
      phase_ = Phase::kSettling;
    }
  }
  if (phase_ == Phase::kMoving || phase_ == Phase::kSettling) {
    const ArmJoints q = ReadArmJoints(data, arm_);
    // The contacts of the last step with their forces, as the arm's links
    // felt them (AfterStep).
    std::vector<ArmContact> contacts = sensed_contacts_;
    // A joint far behind its command that has stopped moving is blocked.
    int worst_lag_joint = 0;
    double worst_lag = 0.0;
    for (size_t i = 0; i < q.size(); ++i) {
      const double lag = std::abs(command_[i] - q[i]);
      if (lag > worst_lag) {
        worst_lag = lag;
        worst_lag_joint = static_cast<int>(i);
      }
      const double speed = std::abs(data->qvel[arm_.joints[i].dof]);
      if (lag > options_.stall_error && speed < options_.stall_velocity) {
        if (stall_since_[i] < 0.0) stall_since_[i] = now;
        if (now - stall_since_[i] >= options_.stall_time) {
          Finish(data, ObstructionCause::kStalled, static_cast<int>(i), lag, std::move(contacts));
          Command(data);
          return;
        }
      } else {
        stall_since_[i] = -1.0;
      }
    }
    // An arm link pressing on something for a while: going on would shove
    // it, or the robot.
    if (contacts.empty()) {
      foreign_contact_since_ = -1.0;
    } else {
      if (foreign_contact_since_ < 0.0) foreign_contact_since_ = now;
      const bool object_touched = contact_rule_ == ContactRule::kTouchNothing &&
                                  std::any_of(contacts.begin(), contacts.end(),
                                              [](const ArmContact& contact) { return contact.movable; });
      if (object_touched || now - foreign_contact_since_ >= options_.contact_time) {
        Finish(data, ObstructionCause::kContact, worst_lag_joint, worst_lag, std::move(contacts));
        Command(data);
        return;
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
      bool on_target = false;
      if (worst_error <= options_.joint_tolerance) {
        const Pose X_WTool = ToolPose(data, q);
        on_target = (X_WTool.p - X_WTool_target_.p).norm() <= options_.position_tolerance &&
                    RotationAngle(X_WTool.q, X_WTool_target_.q) <= options_.orientation_tolerance;
      }
      if (on_target) {
        if (contacts.empty()) {
          Finish(data, ObstructionCause::kNone, worst, worst_error);
        } else {
          Finish(data, ObstructionCause::kContact, worst, worst_error, std::move(contacts));
        }
      } else if (now >= trajectory_.end_time() + options_.settle_window) {
        Finish(data, contacts.empty() ? ObstructionCause::kMissedTarget : ObstructionCause::kContact, worst,
               worst_error, std::move(contacts));
      }
    }
  }
  Command(data);
}

}  // namespace roboflow::control

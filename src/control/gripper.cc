#include "roboflow/control/gripper.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace roboflow::control {
namespace {

bool Contains(const std::vector<int>& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

std::string_view SlipReasonName(SlipReason reason) {
  switch (reason) {
    case SlipReason::kContactLost:
      return "contact_lost";
    case SlipReason::kGapClosed:
      return "gap_closed";
    case SlipReason::kObjectChanged:
      return "object_changed";
  }
  return "contact_lost";
}

GripperController::GripperController(const mjModel* model, GripperLayout gripper, GripperOptions options)
    : model_(model), gripper_(std::move(gripper)), options_(options) {
  const int a = gripper_.actuator;
  if (a < 0 || a >= model->nu) throw RobotModelError("gripper actuator id out of range");
  // Force limiting inverts force = gain * ctrl + bias(length, velocity):
  // that needs a fixed gain and an affine (or no) bias, as position servos have.
  const bool fixed_gain =
      model->actuator_gaintype[a] == mjGAIN_FIXED && model->actuator_gainprm[a * mjNGAIN] != 0.0;
  const bool affine_bias =
      model->actuator_biastype[a] == mjBIAS_AFFINE || model->actuator_biastype[a] == mjBIAS_NONE;
  if (!fixed_gain || !affine_bias || model->actuator_dyntype[a] != mjDYN_NONE) {
    throw RobotModelError(fmt::format("gripper actuator '{}' must be a position or motor actuator",
                                      mj_id2name(model, mjOBJ_ACTUATOR, a)));
  }
  const bool ctrl_limited = model->actuator_ctrllimited[a] != 0;
  closed_ctrl_ = ctrl_limited ? model->actuator_ctrlrange[2 * a] : 0.0;
  open_ctrl_ = ctrl_limited ? model->actuator_ctrlrange[2 * a + 1] : gripper_.max_gap;
  max_force_ = options_.default_force;
  if (model->actuator_forcelimited[a] != 0) {
    max_force_ = std::min(max_force_, std::abs(model->actuator_forcerange[2 * a]));
  }
}

double GripperController::Gap(const mjData* data) const {
  double gap = 0.0;
  for (size_t i = 0; i < 2; ++i) {
    const JointInfo& finger = gripper_.fingers[i];
    const double q = data->qpos[finger.qpos];
    gap += gripper_.opening_sign[i] > 0.0 ? q - finger.lower : finger.upper - q;
  }
  return gap;
}

PadContacts GripperController::ReadPadContacts(const mjModel* model, const mjData* data) const {
  PadContacts contacts;
  std::array<int, 2> count = {0, 0};
  for (int c = 0; c < data->ncon; ++c) {
    const mjContact& contact = data->contact[c];
    for (size_t i = 0; i < 2; ++i) {
      int other = -1;
      if (Contains(gripper_.pad_geoms[i], contact.geom1)) other = contact.geom2;
      if (Contains(gripper_.pad_geoms[i], contact.geom2)) other = contact.geom1;
      if (other < 0 || Contains(gripper_.pad_geoms[0], other) || Contains(gripper_.pad_geoms[1], other))
        continue;
      contacts.touching[i] = true;
      std::vector<int>& touched = contacts.touched_geoms[i];
      if (!Contains(touched, other))
        touched.insert(std::upper_bound(touched.begin(), touched.end(), other), other);
      // Where on the pad it touches: the contact point in the finger's frame.
      const int body = model->jnt_bodyid[gripper_.fingers[i].joint];
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WF(data->xmat + 9 * body);
      const Eigen::Map<const Eigen::Vector3d> p_WF(data->xpos + 3 * body);
      const Eigen::Map<const Eigen::Vector3d> p_WContact(contact.pos);
      contacts.p_FingerContact[i] += R_WF.transpose() * (p_WContact - p_WF);
      ++count[i];
    }
  }
  for (size_t i = 0; i < 2; ++i) {
    if (count[i] > 0) contacts.p_FingerContact[i] /= count[i];
  }
  return contacts;
}

void GripperController::Open(const mjData* data) {
  phase_ = Phase::kOpening;
  command_time_ = data->time;
  slow_since_ = -1.0;
  grasp_.reset();
  slip_.reset();
}

void GripperController::Close(const mjData* data, double max_force) {
  phase_ = Phase::kClosing;
  command_time_ = data->time;
  slow_since_ = -1.0;
  max_force_ = max_force > 0.0 ? max_force : options_.default_force;
  const int a = gripper_.actuator;
  if (model_->actuator_forcelimited[a] != 0) {
    max_force_ = std::min(max_force_, std::abs(model_->actuator_forcerange[2 * a]));
  }
  grasp_.reset();
  slip_.reset();
  contact_lost_since_ = {-1.0, -1.0};
}

double GripperController::ForceLimitedCtrl(const mjData* data, double target, double max_force) const {
  const int a = gripper_.actuator;
  const double gain = model_->actuator_gainprm[a * mjNGAIN];
  const mjtNum* bias_parameters = model_->actuator_biasprm + a * mjNBIAS;
  double bias = 0.0;
  if (model_->actuator_biastype[a] == mjBIAS_AFFINE) {
    bias = bias_parameters[0] + bias_parameters[1] * data->actuator_length[a] +
           bias_parameters[2] * data->actuator_velocity[a];
  }
  const double force = std::clamp(gain * target + bias, -max_force, max_force);
  double ctrl = (force - bias) / gain;
  if (model_->actuator_ctrllimited[a] != 0) {
    ctrl = std::clamp(ctrl, model_->actuator_ctrlrange[2 * a], model_->actuator_ctrlrange[2 * a + 1]);
  }
  return ctrl;
}

void GripperController::Settle(const mjModel* model, const mjData* data) {
  const double now = data->time;
  double gap_speed = 0.0;
  for (size_t i = 0; i < 2; ++i) gap_speed += gripper_.opening_sign[i] * data->qvel[gripper_.fingers[i].dof];
  if (std::abs(gap_speed) < options_.settle_speed) {
    if (slow_since_ < 0.0) slow_since_ = now;
  } else {
    slow_since_ = -1.0;
  }
  const bool stopped = slow_since_ >= 0.0 && now - slow_since_ >= options_.settle_time;
  const bool timed_out = now - command_time_ >= options_.timeout;
  if (!stopped && !timed_out) return;
  if (phase_ == Phase::kOpening) {
    phase_ = Phase::kIdle;
    return;
  }
  GraspReport report;
  report.gap = Gap(data);
  report.stopped_early = report.gap > options_.closed_gap;
  report.contacts = ReadPadContacts(model, data);
  report.time_taken = now - command_time_;
  report.timed_out = !stopped;
  report.outcome =
      report.stopped_early && report.contacts.both() ? GraspOutcome::kObject : GraspOutcome::kEmpty;
  grasp_ = report;
  phase_ = report.outcome == GraspOutcome::kObject ? Phase::kHolding : Phase::kClosedEmpty;
  contact_lost_since_ = {-1.0, -1.0};
}

void GripperController::CheckSlip(const mjModel* model, const mjData* data) {
  if (slip_ || !grasp_) return;
  const double now = data->time;
  const PadContacts contacts = ReadPadContacts(model, data);
  for (size_t i = 0; i < 2; ++i) {
    if (!contacts.touching[i]) {
      if (contact_lost_since_[i] < 0.0) contact_lost_since_[i] = now;
      const double lost_for = now - contact_lost_since_[i];
      // A contact can flicker for a step while the object settles; a pad
      // that stays bare has let go.
      if (lost_for >= options_.slip_contact_loss) {
        slip_ = SlipReport{SlipReason::kContactLost, now, static_cast<int>(i), lost_for};
        return;
      }
      continue;
    }
    contact_lost_since_[i] = -1.0;
    const std::vector<int>& grasped = grasp_->contacts.touched_geoms[i];
    const bool still_on_grasped =
        std::any_of(contacts.touched_geoms[i].begin(), contacts.touched_geoms[i].end(),
                    [&](int geom) { return Contains(grasped, geom); });
    if (!still_on_grasped) {
      slip_ = SlipReport{SlipReason::kObjectChanged, now, static_cast<int>(i), 0.0};
      return;
    }
  }
  const double closed_by = grasp_->gap - Gap(data);
  if (closed_by > options_.slip_gap_closing) {
    slip_ = SlipReport{SlipReason::kGapClosed, now, 0, closed_by};
  }
}

void GripperController::Update(const mjModel* model, mjData* data) {
  switch (phase_) {
    case Phase::kIdle:
      return;
    case Phase::kOpening:
      data->ctrl[gripper_.actuator] = open_ctrl_;
      Settle(model, data);
      return;
    case Phase::kClosing:
      data->ctrl[gripper_.actuator] = ForceLimitedCtrl(data, closed_ctrl_, max_force_);
      Settle(model, data);
      return;
    case Phase::kHolding:
      data->ctrl[gripper_.actuator] = ForceLimitedCtrl(data, closed_ctrl_, max_force_);
      CheckSlip(model, data);
      return;
    case Phase::kClosedEmpty:
      data->ctrl[gripper_.actuator] = ForceLimitedCtrl(data, closed_ctrl_, max_force_);
      return;
  }
}

}  // namespace roboflow::control

#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "roboflow/control/controller.h"
#include "roboflow/control/robot.h"

namespace roboflow::control {

struct GripperOptions {
  // Squeeze force limit (N, actuator force along the gap tendon) for Close
  // when the caller gives none; never above the actuator's forcerange.
  double default_force = 30.0;
  // A command has finished when the gap moves slower than `settle_speed`
  // for `settle_time`, or after `timeout`.
  double settle_speed = 0.004;  // m/s
  double settle_time = 0.1;     // s
  double timeout = 2.0;         // s
  // Closed on nothing: the gap ended within this of fully closed.
  double closed_gap = 0.004;  // m
  // Slip while holding (any of):
  double slip_gap_closing = 0.005;  // m the gap closed further than at the grasp
  double slip_contact_loss = 0.05;  // s a pad went without contact
};

// What each finger pad touches now: the gripper's touch sensing, read from
// d->contact (contacts of the pad geoms with anything but this gripper).
struct PadContacts {
  std::array<bool, 2> touching = {false, false};
  // Every geom each pad touches (sorted, no repeats).
  std::array<std::vector<int>, 2> touched_geoms;
  std::array<double, 2> normal_force = {0.0, 0.0};  // N, summed over the pad's contacts
  // Mean contact point in the finger body's frame (valid when touching).
  std::array<Eigen::Vector3d, 2> p_FingerContact = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  bool both() const { return touching[0] && touching[1]; }
};

enum class GraspOutcome {
  kObject,  // the fingers stopped before closing and both pads touch something
  kEmpty,   // anything else: closed fully, or stopped without both pads touching
};

struct GraspReport {
  GraspOutcome outcome = GraspOutcome::kEmpty;
  double gap = 0.0;  // m, where the fingers stopped
  bool stopped_early = false;
  PadContacts contacts;
  double time_taken = 0.0;  // s from the close command until the fingers settled
  bool timed_out = false;   // settled by the timeout rather than by stopping
};

// kContactLost: a pad touched nothing for GripperOptions::slip_contact_loss;
// kGapClosed: the fingers closed further than at the grasp (the object slid
// out from between them or was squeezed through); kObjectChanged: a pad now
// touches only other things than it grasped (the object slid off the pad onto,
// say, the table). The contact point itself is no slip signal: on pads smaller
// than the object's face it jumps about as the contact set changes.
enum class SlipReason { kContactLost, kGapClosed, kObjectChanged };
std::string_view SlipReasonName(SlipReason reason);

struct SlipReport {
  SlipReason reason = SlipReason::kContactLost;
  double time = 0.0;   // d->time when detected
  int pad = 0;         // the finger (0 or 1, as in GripperLayout::fingers) that noticed
  double value = 0.0;  // s without contact (kContactLost), m closed (kGapClosed), 0 otherwise
};

// Opens and closes one gripper and judges grasps from its own sensing
// (finger encoders and pad contacts). Register it with the Stepper.
class GripperController : public Controller {
 public:
  GripperController(const mjModel* model, GripperLayout gripper, GripperOptions options = {});

  void Open(const mjData* data);
  // Closes with at most `max_force` N of squeeze (default_force when <= 0).
  void Close(const mjData* data, double max_force = 0.0);

  // A command is still settling.
  bool busy() const { return phase_ == Phase::kOpening || phase_ == Phase::kClosing; }
  // The report of the last close, once it settled; cleared by Open.
  const std::optional<GraspReport>& grasp() const { return grasp_; }
  // Closed on an object and no slip detected since.
  bool holding() const { return phase_ == Phase::kHolding && !slip_; }
  // The first slip since the grasp; cleared by Open / Close.
  const std::optional<SlipReport>& slip() const { return slip_; }

  // Current gap (m) between the pads, from the finger encoders.
  double Gap(const mjData* data) const;
  PadContacts ReadPadContacts(const mjModel* model, const mjData* data) const;
  const GripperLayout& gripper() const { return gripper_; }

  void Update(const mjModel* model, mjData* data) override;

 private:
  enum class Phase { kIdle, kOpening, kClosing, kHolding, kClosedEmpty };
  void Settle(const mjModel* model, const mjData* data);
  void CheckSlip(const mjModel* model, const mjData* data);
  double ForceLimitedCtrl(const mjData* data, double target, double max_force) const;

  const mjModel* model_;
  GripperLayout gripper_;
  GripperOptions options_;
  double open_ctrl_ = 0.0;
  double closed_ctrl_ = 0.0;
  double max_force_ = 0.0;
  Phase phase_ = Phase::kIdle;
  double command_time_ = 0.0;
  double slow_since_ = -1.0;
  std::optional<GraspReport> grasp_;
  std::optional<SlipReport> slip_;
  std::array<double, 2> contact_lost_since_ = {-1.0, -1.0};
};

}  // namespace roboflow::control

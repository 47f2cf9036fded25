#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "roboflow/control/controller.h"
#include "roboflow/control/robot.h"

namespace roboflow::control {

enum class SimStatus {
  kOk,
  // MuJoCo raised a warning counter (bad qacc, contact buffer full, ...) or an
  // error: the state cannot be trusted and the stepper refuses to go on.
  kUnstable,
};

enum class RunOutcome { kConditionMet, kTimedOut, kUnstable };

struct RunResult {
  RunOutcome outcome = RunOutcome::kTimedOut;
  double elapsed = 0.0;  // simulated seconds this call advanced
};

// The one loop that advances the simulation:
//   mj_step1; gravity compensation; every controller in registration order;
//   mj_step2; warning check.
// It does not own model, data or controllers; they must outlive it (or be
// removed first). Time is counted by the stepper itself (steps x timestep), so
// it stays right even when MuJoCo resets d->time on an instability.
class Stepper {
 public:
  // Gravity compensation on `compensated_dofs` (qfrc_applied = qfrc_bias).
  Stepper(const mjModel* model, mjData* data, std::vector<int> compensated_dofs);
  // Compensates RobotLayout::GravityCompensatedDofs().
  Stepper(const mjModel* model, mjData* data, const RobotLayout& robot);

  // Registered controllers run every step, in the order they were added.
  // Adding one twice is a no-op; removing one that is not there is a no-op.
  void AddController(Controller* controller);
  void RemoveController(Controller* controller);

  // One physics step. Once unstable, returns kUnstable without stepping.
  SimStatus Step();
  // Steps until `seconds` of simulated time have passed (rounded to whole steps).
  RunResult RunFor(double seconds);
  // Steps until `done()` holds (checked before the first and after every
  // step) or `timeout` seconds have passed.
  RunResult RunUntil(const std::function<bool()>& done, double timeout);

  SimStatus status() const { return status_; }
  // Why the simulation became unstable, e.g.
  // "simulation unstable at t=1.234 s (step 617): bad qvel (x1, info 3)".
  const std::string& failure() const { return failure_; }
  double time() const { return static_cast<double>(steps_) * model_->opt.timestep; }
  std::int64_t steps() const { return steps_; }
  const mjModel* model() const { return model_; }
  mjData* data() const { return data_; }

  void set_gravity_compensation(bool enabled);
  bool gravity_compensation() const { return gravity_compensation_; }

 private:
  void Fail(const std::string& what);

  const mjModel* model_;
  mjData* data_;
  std::vector<int> compensated_dofs_;
  std::vector<Controller*> controllers_;
  bool gravity_compensation_ = true;
  SimStatus status_ = SimStatus::kOk;
  std::string failure_;
  std::int64_t steps_ = 0;
};

}  // namespace roboflow::control

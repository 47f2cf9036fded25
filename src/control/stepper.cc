#include "roboflow/control/stepper.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "roboflow/core/mujoco.h"

namespace roboflow::control {

Stepper::Stepper(const mjModel* model, mjData* data, std::vector<int> compensated_dofs)
    : model_(model), data_(data), compensated_dofs_(std::move(compensated_dofs)) {
  core::InstallMujocoHandlers();
  for (int dof : compensated_dofs_) {
    if (dof < 0 || dof >= model->nv) {
      throw std::invalid_argument(
          fmt::format("gravity compensation dof {} outside 0..{}", dof, model->nv - 1));
    }
  }
}

Stepper::Stepper(const mjModel* model, mjData* data, const RobotLayout& robot)
    : Stepper(model, data, robot.GravityCompensatedDofs()) {}

void Stepper::AddController(Controller* controller) {
  if (std::find(controllers_.begin(), controllers_.end(), controller) == controllers_.end()) {
    controllers_.push_back(controller);
  }
}

void Stepper::RemoveController(Controller* controller) {
  controllers_.erase(std::remove(controllers_.begin(), controllers_.end(), controller), controllers_.end());
}

void Stepper::set_gravity_compensation(bool enabled) {
  gravity_compensation_ = enabled;
  // The last step's compensation would otherwise stay applied for ever.
  if (!enabled) {
    for (int dof : compensated_dofs_) data_->qfrc_applied[dof] = 0.0;
  }
}

void Stepper::Fail(const std::string& what) {
  status_ = SimStatus::kUnstable;
  failure_ = fmt::format("simulation unstable at t={:.3f} s (step {}): {}", time(), steps_, what);
}

SimStatus Stepper::Step() {
  if (status_ != SimStatus::kOk) return status_;
  try {
    mj_step1(model_, data_);
    // Bias forces (gravity, Coriolis) of this step's state, from mj_step1.
    if (gravity_compensation_) {
      for (int dof : compensated_dofs_) data_->qfrc_applied[dof] = data_->qfrc_bias[dof];
    }
    for (Controller* controller : controllers_) controller->Update(model_, data_);
    mj_step2(model_, data_);
    for (Controller* controller : controllers_) controller->AfterStep(model_, data_);
  } catch (const core::MujocoError& error) {
    ++steps_;
    Fail(error.what());
    return status_;
  }
  ++steps_;
  // MuJoCo resets the data on a bad qpos/qvel/qacc and only bumps a counter:
  // without this check a blown-up run would silently start again from qpos0.
  if (std::optional<std::string> warnings = core::DescribeDataWarnings(data_)) Fail(*warnings);
  return status_;
}

RunResult Stepper::RunFor(double seconds) {
  RunResult result;
  const double start = time();
  const auto steps = static_cast<std::int64_t>(std::llround(std::max(0.0, seconds) / model_->opt.timestep));
  for (std::int64_t i = 0; i < steps; ++i) {
    if (Step() != SimStatus::kOk) {
      result.outcome = RunOutcome::kUnstable;
      result.elapsed = time() - start;
      return result;
    }
  }
  result.outcome = RunOutcome::kConditionMet;
  result.elapsed = time() - start;
  return result;
}

RunResult Stepper::RunUntil(const std::function<bool()>& done, double timeout) {
  RunResult result;
  const double start = time();
  const auto limit = static_cast<std::int64_t>(std::llround(std::max(0.0, timeout) / model_->opt.timestep));
  for (std::int64_t i = 0;; ++i) {
    if (status_ != SimStatus::kOk) {
      result.outcome = RunOutcome::kUnstable;
      break;
    }
    if (done()) {
      result.outcome = RunOutcome::kConditionMet;
      break;
    }
    if (i >= limit) {
      result.outcome = RunOutcome::kTimedOut;
      break;
    }
    Step();
  }
  result.elapsed = time() - start;
  return result;
}

}  // namespace roboflow::control

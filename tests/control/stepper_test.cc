#include "roboflow/control/stepper.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pr2_fixture.h"
#include "roboflow/control/arm_motion.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/test_support/mujoco_warnings.h"
#include "test_models.h"

namespace roboflow::control {
namespace {

// Records what it saw, to check the order and the moment controllers run.
class Probe : public Controller {
 public:
  Probe(std::vector<std::string>* log, std::string name) : log_(log), name_(std::move(name)) {}
  void Update(const mjModel* model, mjData* data) override {
    log_->push_back(name_);
    // Between mj_step1 and mj_step2: bias forces are this step's, and the
    // gravity compensation has been applied already.
    const int dof = model->nv - 1;
    saw_compensation = data->qfrc_applied[dof] == data->qfrc_bias[dof];
  }
  bool saw_compensation = false;

 private:
  std::vector<std::string>* log_;
  std::string name_;
};

class SmallArmStepper : public ::testing::Test {
 protected:
  SmallArmStepper()
      : model_(core::LoadModelFromXml(fixtures::SevenDofArmXml())),
        data_(core::MakeData(model_.get())),
        robot_(ResolveRobot(model_.get())) {
    const ArmLayout& arm = robot_.arm(Arm::kRight);
    const ArmJoints posture = {-0.4, 0.5, 0.0, -1.2, 0.0, -0.5, 0.0};
    for (size_t i = 0; i < kArmDofs; ++i) data_->qpos[arm.joints[i].qpos] = posture[i];
    mj_forward(model_.get(), data_.get());
    HoldCurrentPosture(model_.get(), data_.get(), robot_);
  }

  double ArmDrift(const ArmJoints& from) const {
    const ArmJoints now = ReadArmJoints(data_.get(), robot_.arm(Arm::kRight));
    double drift = 0.0;
    for (size_t i = 0; i < kArmDofs; ++i) drift = std::max(drift, std::abs(now[i] - from[i]));
    return drift;
  }

  core::ModelPtr model_;
  core::DataPtr data_;
  RobotLayout robot_;
};

TEST_F(SmallArmStepper, ControllersRunEveryStepInRegistrationOrder) {
  Stepper stepper(model_.get(), data_.get(), robot_);
  std::vector<std::string> log;
  Probe first(&log, "first");
  Probe second(&log, "second");
  stepper.AddController(&first);
  stepper.AddController(&second);
  stepper.AddController(&first);  // no-op
  ASSERT_EQ(stepper.Step(), SimStatus::kOk);
  ASSERT_EQ(stepper.Step(), SimStatus::kOk);
  EXPECT_EQ(log, (std::vector<std::string>{"first", "second", "first", "second"}));
  EXPECT_TRUE(first.saw_compensation);
  stepper.RemoveController(&first);
  stepper.Step();
  EXPECT_EQ(log.back(), "second");
  EXPECT_EQ(log.size(), 5u);
}

TEST_F(SmallArmStepper, CountsSimulatedTimeInWholeSteps) {
  Stepper stepper(model_.get(), data_.get(), robot_);
  const RunResult run = stepper.RunFor(0.5);
  EXPECT_EQ(run.outcome, RunOutcome::kConditionMet);
  EXPECT_EQ(stepper.steps(), 250);
  EXPECT_DOUBLE_EQ(stepper.time(), 0.5);
  EXPECT_DOUBLE_EQ(run.elapsed, 0.5);
  EXPECT_NEAR(data_->time, 0.5, 1e-9);
}

TEST_F(SmallArmStepper, RunUntilStopsWhenTheConditionHoldsOrTimesOut) {
  Stepper stepper(model_.get(), data_.get(), robot_);
  const RunResult met = stepper.RunUntil([&] { return data_->time >= 0.1 - 1e-9; }, 1.0);
  EXPECT_EQ(met.outcome, RunOutcome::kConditionMet);
  EXPECT_EQ(stepper.steps(), 50);
  const RunResult timed_out = stepper.RunUntil([] { return false; }, 0.2);
  EXPECT_EQ(timed_out.outcome, RunOutcome::kTimedOut);
  EXPECT_EQ(stepper.steps(), 150);
  EXPECT_NEAR(timed_out.elapsed, 0.2, 1e-12);
}

TEST_F(SmallArmStepper, GravityCompensationHoldsTheArmWhereTheServosPutIt) {
  const ArmJoints start = ReadArmJoints(data_.get(), robot_.arm(Arm::kRight));
  Stepper stepper(model_.get(), data_.get(), robot_);
  stepper.RunFor(1.0);
  const double compensated_drift = ArmDrift(start);
  EXPECT_LT(compensated_drift, 1e-3);

  // Without it the position servos alone sag under the arm's weight.
  stepper.set_gravity_compensation(false);
  for (int dof : robot_.GravityCompensatedDofs()) EXPECT_EQ(data_->qfrc_applied[dof], 0.0);
  stepper.RunFor(1.0);
  EXPECT_GT(ArmDrift(start), 10 * compensated_drift + 5e-3);
}

TEST_F(SmallArmStepper, NanStateEndsTheRunWithAnUnstableStatusNotAnException) {
  test_support::AllowMujocoWarnings allow;
  Stepper stepper(model_.get(), data_.get(), robot_);
  ASSERT_EQ(stepper.RunFor(0.01).outcome, RunOutcome::kConditionMet);
  const int dof = robot_.arm(Arm::kRight).joints[3].dof;
  data_->qvel[dof] = std::numeric_limits<double>::quiet_NaN();
  const RunResult run = stepper.RunFor(1.0);
  EXPECT_EQ(run.outcome, RunOutcome::kUnstable);
  EXPECT_EQ(stepper.status(), SimStatus::kUnstable);
  EXPECT_EQ(stepper.steps(), 6);
  EXPECT_EQ(stepper.failure(),
            "simulation unstable at t=0.012 s (step 6): bad qvel (x1, info " + std::to_string(dof) + ")");
  // MuJoCo reset the state and said so.
  EXPECT_FALSE(core::TakeMujocoWarnings().empty());
  // It stays stopped: no more steps are taken.
  EXPECT_EQ(stepper.Step(), SimStatus::kUnstable);
  EXPECT_EQ(stepper.RunUntil([] { return false; }, 1.0).outcome, RunOutcome::kUnstable);
  EXPECT_EQ(stepper.steps(), 6);
}

TEST_F(SmallArmStepper, RejectsCompensatedDofsOutsideTheModel) {
  try {
    Stepper stepper(model_.get(), data_.get(), std::vector<int>{0, model_->nv});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "gravity compensation dof " + std::to_string(model_->nv) +
                                             " outside 0.." + std::to_string(model_->nv - 1));
  }
}

TEST_F(SmallArmStepper, SameStartSameControllersSameRunBitForBit) {
  const core::DataPtr twin = core::MakeData(model_.get());
  mj_copyData(twin.get(), model_.get(), data_.get());
  const ArmJoints goal = {0.2, 0.1, -0.5, -0.4, 1.0, -1.0, 0.5};
  std::vector<std::vector<mjtNum>> finals;
  for (mjData* data : {data_.get(), twin.get()}) {
    Stepper stepper(model_.get(), data, robot_);
    ArmController arm(model_.get(), robot_.arm(Arm::kRight));
    stepper.AddController(&arm);
    arm.MoveTo(data, goal, 0.6);
    stepper.RunFor(1.5);
    finals.emplace_back(data->qpos, data->qpos + model_->nq);
    finals.emplace_back(data->qvel, data->qvel + model_->nv);
  }
  EXPECT_EQ(finals[0], finals[2]);
  EXPECT_EQ(finals[1], finals[3]);
}

class Pr2Stepper : public fixtures::Pr2Test {
 protected:
  void SetUp() override { SetUpScene(); }
};

TEST_F(Pr2Stepper, TheWholeRobotStandsStillUnderGravityCompensation) {
  const std::vector<mjtNum> start(data_->qpos, data_->qpos + model_->nq);
  ASSERT_EQ(stepper_->RunFor(2.0).outcome, RunOutcome::kConditionMet);
  double drift = 0.0;
  for (int i = 0; i < model_->nq; ++i)
    drift = std::max(drift, std::abs(data_->qpos[i] - start[static_cast<size_t>(i)]));
  EXPECT_LT(drift, 2e-3);
}

}  // namespace
}  // namespace roboflow::control

#include "roboflow/control/ik.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "test_models.h"

namespace roboflow::control {
namespace {

class SmallArmIk : public ::testing::Test {
 protected:
  SmallArmIk()
      : model_(core::LoadModelFromXml(testing::SevenDofArmXml())),
        data_(core::MakeData(model_.get())),
        robot_(ResolveRobot(model_.get())) {
    mj_forward(model_.get(), data_.get());
  }

  ArmJoints RandomInRange(std::mt19937_64& rng) const {
    ArmJoints q{};
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (size_t i = 0; i < q.size(); ++i) {
      const JointInfo& joint = robot_.arm(Arm::kRight).joints[i];
      q[i] = joint.limited ? joint.lower + unit(rng) * (joint.upper - joint.lower)
                           : (2.0 * unit(rng) - 1.0) * std::numbers::pi;
    }
    return q;
  }

  core::ModelPtr model_;
  core::DataPtr data_;
  RobotLayout robot_;
};

TEST_F(SmallArmIk, SolvesPosesFromForwardKinematicsOfRandomConfigurations) {
  IkSolver solver(model_.get(), robot_.arm(Arm::kRight));
  std::mt19937_64 poses(7);
  std::mt19937_64 restarts(11);
  int solved = 0;
  int iterations = 0;
  int attempts = 0;
  double worst_position = 0.0;
  double worst_orientation = 0.0;
  const int count = 200;
  for (int i = 0; i < count; ++i) {
    const Pose X_WTool = solver.ForwardKinematics(data_.get(), RandomInRange(poses));
    const IkResult result = solver.SolveWorld(data_.get(), X_WTool, std::nullopt, restarts);
    iterations += result.iterations;
    attempts += result.attempts;
    if (result.success) {
      ++solved;
      worst_position = std::max(worst_position, result.position_error);
      worst_orientation = std::max(worst_orientation, result.orientation_error);
      EXPECT_LE(result.position_error, 0.01);
      EXPECT_LE(result.orientation_error, 0.05);
      // The returned joints really put the tool there.
      const Pose X_WCheck = solver.ForwardKinematics(data_.get(), result.joints);
      EXPECT_NEAR((X_WCheck.p - X_WTool.p).norm(), result.position_error, 1e-9);
    }
  }
  std::printf(
      "IK on the small arm: %d of %d solved, %.2f attempts and %.1f iterations per pose, worst %.2e m %.2e "
      "rad\n",
      solved, count, static_cast<double>(attempts) / count, static_cast<double>(iterations) / count,
      worst_position, worst_orientation);
  EXPECT_GE(solved, count * 99 / 100) << solved << " of " << count;
}

}  // namespace
}  // namespace roboflow::control

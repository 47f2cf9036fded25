// The holonomic base: its velocity servos enforce the S7 limits, and a
// simple profile-following controller drives it 1 m and turns it 90 degrees.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <Eigen/Core>

#include "pr2_test_util.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"

namespace roboflow::model_test {
namespace {

constexpr double kMaxSpeed = 1.0;     // m/s, S7
constexpr double kMaxYawRate = 2.0;   // rad/s, S7
constexpr double kMaxAccel = 2.0;     // m/s^2, S7 (the controller's job)
constexpr double kMaxYawAccel = 2.0;  // rad/s^2, S7

// Trapezoidal (or triangular) profile over `distance` >= 0.
struct Profile {
  double distance, v_max, a_max;
  double accel_time() const { return std::min(v_max / a_max, std::sqrt(distance / a_max)); }
  double peak() const { return a_max * accel_time(); }
  double cruise_time() const { return (distance - peak() * accel_time()) / peak(); }
  double duration() const { return 2.0 * accel_time() + cruise_time(); }
  // Position and velocity at time t.
  std::pair<double, double> At(double t) const {
    const double ta = accel_time(), tc = cruise_time(), v = peak();
    if (t <= 0) return {0.0, 0.0};
    if (t < ta) return {0.5 * a_max * t * t, a_max * t};
    if (t < ta + tc) return {0.5 * v * ta + v * (t - ta), v};
    if (t < duration()) {
      const double r = duration() - t;
      return {distance - 0.5 * a_max * r * r, a_max * r};
    }
    return {distance, 0.0};
  }
};

class Pr2BaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = core::LoadModelFromFile(core::ModelPath("pr2/pr2_scene.xml").string());
    data_ = core::MakeData(model_.get());
    Reset();
    for (int i = 0; i < 3; ++i) {
      const char* name = kAxes[static_cast<size_t>(i)];
      const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, name);
      qpos_[i] = model_->jnt_qposadr[joint];
      dof_[i] = model_->jnt_dofadr[joint];
      actuator_[i] = mj_name2id(model_.get(), mjOBJ_ACTUATOR, name);
      ASSERT_GE(actuator_[i], 0) << name;
    }
    dofs_ = GravityCompensatedDofs(model_.get());
  }

  void Reset() {
    mj_resetDataKeyframe(model_.get(), data_.get(), mj_name2id(model_.get(), mjOBJ_KEY, "untucked"));
    mj_forward(model_.get(), data_.get());
    max_speed_ = max_yaw_rate_ = 0.0;
  }

  Eigen::Vector3d Pose() const {
    return {data_->qpos[qpos_[0]], data_->qpos[qpos_[1]], data_->qpos[qpos_[2]]};
  }

  void Step() {
    StepCompensated(model_.get(), data_.get(), dofs_);
    max_speed_ = std::max(max_speed_, std::hypot(data_->qvel[dof_[0]], data_->qvel[dof_[1]]));
    max_yaw_rate_ = std::max(max_yaw_rate_, std::abs(data_->qvel[dof_[2]]));
  }

  // Follows a world-frame pose reference with velocity feed-forward plus a
  // proportional correction, clamped to the S7 limits (translation by norm).
  void Track(const Eigen::Vector3d& pose_ref, const Eigen::Vector3d& velocity_ref) {
    Eigen::Vector3d command = velocity_ref + 8.0 * (pose_ref - Pose());
    const double speed = command.head<2>().norm();
    if (speed > kMaxSpeed) command.head<2>() *= kMaxSpeed / speed;
    command.z() = std::clamp(command.z(), -kMaxYawRate, kMaxYawRate);
    for (int i = 0; i < 3; ++i) data_->ctrl[actuator_[i]] = command[i];
    Step();
  }

  static constexpr std::array<const char*, 3> kAxes = {"base_x", "base_y", "base_yaw"};
  core::ModelPtr model_;
  core::DataPtr data_;
  std::array<int, 3> qpos_{}, dof_{}, actuator_{};
  std::vector<int> dofs_;
  double max_speed_ = 0.0, max_yaw_rate_ = 0.0;
};

TEST_F(Pr2BaseTest, ActuatorsEnforceTheVelocityLimits) {
  // Commands far beyond the limits, one axis at a time: ctrlrange clamps
  // each servo's target. (Turning while translating adds the centripetal
  // load of the off-axis centre of mass, which a velocity servo follows with
  // an error of about 0.7 % at full speed and full turn rate.)
  struct Case {
    int axis;
    double command, limit;
  };
  for (const Case& c : {Case{0, 5.0, kMaxSpeed}, Case{1, -5.0, kMaxSpeed}, Case{2, -10.0, kMaxYawRate}}) {
    SCOPED_TRACE(kAxes[static_cast<size_t>(c.axis)]);
    Reset();
    data_->ctrl[actuator_[c.axis]] = c.command;
    for (int i = 0; i < 1000; ++i) Step();
    const double steady = std::abs(data_->qvel[dof_[c.axis]]);
    EXPECT_LE(steady, c.limit + 1e-6);
    EXPECT_GT(steady, 0.99 * c.limit) << "the base must actually move";
    // A step command (no acceleration limit) makes the untucked arms sway
    // and push the base a little past its target while they settle.
    const double peak = c.axis == 2 ? max_yaw_rate_ : max_speed_;
    EXPECT_LE(peak, 1.01 * c.limit);
    std::printf("[ measured ] %s step command: peak %.4f, steady %.6f (limit %.1f)\n",
                kAxes[static_cast<size_t>(c.axis)], peak, steady, c.limit);
  }
}

TEST_F(Pr2BaseTest, DrivesOneMetreAndTurnsNinetyDegrees) {
  const double dt = model_->opt.timestep;
  const Profile drive{1.0, kMaxSpeed, kMaxAccel};
  for (double t = 0; t < drive.duration(); t += dt) {
    const auto [s, v] = drive.At(t + dt);
    Track({s, 0.0, 0.0}, {v, 0.0, 0.0});
  }
  const Profile turn{M_PI / 2, kMaxYawRate, kMaxYawAccel};
  for (double t = 0; t < turn.duration(); t += dt) {
    const auto [a, w] = turn.At(t + dt);
    Track({1.0, 0.0, a}, {0.0, 0.0, w});
  }
  for (int i = 0; i < 250; ++i) Track({1.0, 0.0, M_PI / 2}, Eigen::Vector3d::Zero());  // 0.5 s to settle
  const Eigen::Vector3d pose = Pose();
  EXPECT_NEAR(pose.x(), 1.0, 0.01);
  EXPECT_NEAR(pose.y(), 0.0, 0.01);
  EXPECT_NEAR(pose.z(), M_PI / 2, 0.02);
  EXPECT_LE(max_speed_, kMaxSpeed + 1e-3);
  EXPECT_LE(max_yaw_rate_, kMaxYawRate + 1e-3);
  EXPECT_FALSE(core::DescribeDataWarnings(data_.get()).has_value());
  std::printf(
      "[ measured ] base 1 m + 90 deg in %.2f s: error x %.4f m y %.4f m yaw %.4f rad; max %.3f m/s %.3f "
      "rad/s\n",
      data_->time, pose.x() - 1.0, pose.y(), pose.z() - M_PI / 2, max_speed_, max_yaw_rate_);
}

}  // namespace
}  // namespace roboflow::model_test

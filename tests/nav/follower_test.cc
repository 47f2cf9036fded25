#include "roboflow/nav/follower.h"

#include <cmath>

#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "scenes.h"

namespace roboflow::nav {
namespace {

// Distance from p to the polyline through the path's waypoints.
double DistanceToPath(const Path& path, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const Eigen::Vector2d a = path.waypoints[i].position();
    const Eigen::Vector2d b = path.waypoints[i + 1].position();
    const double t =
        (b - a).squaredNorm() > 0 ? std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * (b - a))).norm());
  }
  return best;
}

TEST(TrajectoryTest, TrapezoidOnAStraightLine) {
  const Path path{{{0, 0, 0}, {3, 0, 0}}};
  const BaseLimits limits{0.8, 2.0, 1.6, 2.0};
  const Trajectory trajectory(path, limits, Eigen::Vector3d::Zero());
  // 0.5 s up to 0.8 m/s, cruise, 0.5 s down: 3 / 0.8 + 0.5 = 4.25 s.
  EXPECT_NEAR(trajectory.duration(), 4.25, 1e-9);
  EXPECT_NEAR(trajectory.At(0.25).velocity.x(), 0.4, 1e-9);
  EXPECT_NEAR(trajectory.At(2.0).velocity.x(), 0.8, 1e-9);
  EXPECT_NEAR(trajectory.At(2.0).pose.x, 0.2 + 0.8 * 1.5, 1e-9);
  EXPECT_DOUBLE_EQ(trajectory.At(10.0).pose.x, 3.0);
  EXPECT_EQ(trajectory.At(10.0).velocity, Eigen::Vector3d::Zero());
}

TEST(TrajectoryTest, TurnsAreBoundByTheYawLimitsAndCornersSlowDown) {
  const BaseLimits limits{1.0, 2.0, 2.0, 2.0};
  // Turning on the spot by pi: 1 s up to 2 rad/s (1 rad), cruise, 1 s down.
  const Trajectory spin(Path{{{0, 0, 0}, {0, 0, M_PI}}}, limits, Eigen::Vector3d::Zero());
  EXPECT_NEAR(spin.duration(), 2.0 + (M_PI - 2.0) / 2.0, 1e-9);
  // A right angle: the speed at the corner is capped so that turning the
  // velocity (a jump of sqrt(2) v) at the acceleration limit cuts the corner
  // by 5 mm: v = sqrt(8 a 5 mm) / sqrt(2).
  const Trajectory corner(Path{{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}}, limits, Eigen::Vector3d::Zero());
  double closest = 10.0;
  double slowest = 10.0;
  for (double t = 0; t < corner.duration(); t += 0.0005) {
    const TrajectorySample s = corner.At(t);
    closest = std::min(closest, (s.pose.position() - Eigen::Vector2d(2, 0)).norm());
    if (s.pose.x > 1.9 && s.pose.y < 0.1) slowest = std::min(slowest, s.velocity.head<2>().norm());
    EXPECT_LE(s.velocity.head<2>().norm(), 1.0 + 1e-9);
  }
  EXPECT_NEAR(closest, 0.005, 2e-4);
  // Mid-blend the velocity is the mean of the two directions: v cos 45 deg.
  EXPECT_NEAR(slowest, 0.2 * std::sqrt(0.5), 1e-3);
}

class FollowerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model = core::LoadModelFromXml(testing::Scene(""));
    data = core::MakeData(model.get());
    mj_forward(model.get(), data.get());
    base = ResolveBase(model.get(), data.get());
  }
  core::ModelPtr model;
  core::DataPtr data;
  BaseLayout base;
};

// Follows a path with a right-angle corner and a quarter turn, within the
// PR2 limits, close to the path, ending within a few millimetres.
TEST_F(FollowerTest, TracksACornerWithinLimits) {
  PathFollower follower(base);
  const Path path{{{0, 0, 0}, {2, 0, 0}, {2, 1.5, M_PI / 2}}};
  follower.Follow(path, data.get());
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  double worst_speed = 0, worst_accel = 0, worst_rate = 0, worst_yaw_accel = 0, worst_offset = 0,
         worst_lag = 0;
  const double dt = model->opt.timestep;
  for (int step = 0; step < 6000 && follower.state() != FollowerState::kArrived; ++step) {
    mj_step1(model.get(), data.get());
    follower.Update(model.get(), data.get());
    mj_step2(model.get(), data.get());
    const Eigen::Vector3d& c = follower.command();
    worst_speed = std::max(worst_speed, c.head<2>().norm());
    worst_rate = std::max(worst_rate, std::abs(c.z()));
    worst_accel = std::max(worst_accel, (c - previous).head<2>().norm() / dt);
    worst_yaw_accel = std::max(worst_yaw_accel, std::abs(c.z() - previous.z()) / dt);
    worst_offset = std::max(worst_offset, DistanceToPath(path, base.Pose(data.get()).position()));
    const Pose2d reference = follower.trajectory().At(data->time).pose;
    worst_lag = std::max(worst_lag, (reference.position() - base.Pose(data.get()).position()).norm());
    previous = c;
  }
  ASSERT_EQ(follower.state(), FollowerState::kArrived);
  const Pose2d end = base.Pose(data.get());
  EXPECT_NEAR(end.x, 2.0, 0.01);
  EXPECT_NEAR(end.y, 1.5, 0.01);
  EXPECT_NEAR(end.yaw, M_PI / 2, 0.01);
  EXPECT_LE(worst_speed, 1.0 + 1e-9);
  EXPECT_LE(worst_rate, 2.0 + 1e-9);
  EXPECT_LE(worst_accel, 2.0 + 1e-6);
  EXPECT_LE(worst_yaw_accel, 2.0 + 1e-6);
  // The reference cuts the corner by 5 mm (3.5 mm from either leg); the base
  // stays within a few millimetres of the reference.
  EXPECT_LT(worst_offset, 0.006);
  EXPECT_LT(worst_lag, 0.004);
  EXPECT_LT(data->time, follower.trajectory().duration() + 1.0);
}

TEST_F(FollowerTest, StopBrakesAtTheAccelerationLimitAndHolds) {
  PathFollower follower(base);
  follower.Follow(Path{{{0, 0, 0}, {8, 0, 0}}}, data.get());
  while (data->time < 1.5) {
    mj_step1(model.get(), data.get());
    follower.Update(model.get(), data.get());
    mj_step2(model.get(), data.get());
  }
  const double speed = base.Velocity(data.get()).x();
  EXPECT_GT(speed, 0.8);
  const double x0 = base.Pose(data.get()).x;
  follower.Stop(data.get());
  while (data->time < 3.5) {
    mj_step1(model.get(), data.get());
    follower.Update(model.get(), data.get());
    mj_step2(model.get(), data.get());
  }
  EXPECT_EQ(follower.state(), FollowerState::kIdle);
  EXPECT_NEAR(base.Velocity(data.get()).x(), 0.0, 1e-3);
  // v^2 / 2a at a = 2 m/s^2, plus the servo's lag.
  EXPECT_NEAR(base.Pose(data.get()).x - x0, speed * speed / 4.0, 0.06);
}

TEST(FollowerPositionServoTest, DrivesAPositionServoBase) {
  std::string xml = testing::Scene("");
  const std::string velocity_actuators = testing::BoxRobotActuators();
  xml.replace(xml.find(velocity_actuators), velocity_actuators.size(), R"(
  <actuator>
    <position name="base_x" joint="base_x" kp="20000"/>
    <position name="base_y" joint="base_y" kp="20000"/>
    <position name="base_yaw" joint="base_yaw" kp="2000"/>
  </actuator>)");
  xml.replace(xml.find(R"(<joint name="base_x" type="slide" axis="1 0 0"/>)"), 48,
              R"(<joint name="base_x" type="slide" axis="1 0 0" damping="4000"/>)");
  xml.replace(xml.find(R"(<joint name="base_y" type="slide" axis="0 1 0"/>)"), 48,
              R"(<joint name="base_y" type="slide" axis="0 1 0" damping="4000"/>)");
  xml.replace(xml.find(R"(<joint name="base_yaw" type="hinge" axis="0 0 1"/>)"), 50,
              R"(<joint name="base_yaw" type="hinge" axis="0 0 1" damping="300"/>)");
  core::ModelPtr model = core::LoadModelFromXml(xml);
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  const BaseLayout base = ResolveBase(model.get(), data.get());
  ASSERT_EQ(base.axes[0].drive, BaseDrive::kPosition);
  PathFollower follower(base);
  follower.Follow(Path{{{0, 0, 0}, {1.5, -1.0, -1.0}}}, data.get());
  const testing::RunStats stats = testing::Run(
      model.get(), data.get(), {&follower}, [&] { return follower.state() == FollowerState::kArrived; }, 8.0,
      base.robot_body);
  ASSERT_TRUE(stats.done);
  const Pose2d end = base.Pose(data.get());
  EXPECT_NEAR(end.x, 1.5, 0.02);
  EXPECT_NEAR(end.y, -1.0, 0.02);
  EXPECT_NEAR(end.yaw, -1.0, 0.02);
}

}  // namespace
}  // namespace roboflow::nav

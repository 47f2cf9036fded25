#pragma once

// Small MJCF scenes for the navigation tests: a box "robot" with the PR2's
// planar base (slides base_x, base_y, hinge base_yaw with same-named velocity
// servos, a base_laser site at the PR2's height), static boxes as furniture,
// and a mocap obstacle that a test can teleport in mid-run.

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "roboflow/control/controller.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/nav/static_map.h"

namespace roboflow::nav::testing {

// A static box standing on the floor: centre (x, y), half sizes, height.
inline std::string FloorBox(const std::string& name, double x, double y, double hx, double hy, double height,
                            double yaw = 0.0) {
  return fmt::format(
      "<body name=\"{0}\" pos=\"{1} {2} 0\" euler=\"0 0 {6}\">"
      "<geom name=\"{0}\" type=\"box\" size=\"{3} {4} {5}\" pos=\"0 0 {5}\" rgba=\"0.6 0.5 0.4 "
      "1\"/></body>\n",
      name, x, y, hx, hy, 0.5 * height, yaw);
}

// A table: a top at 0.72-0.75 m on four legs.
inline std::string Table(const std::string& name, double x, double y, double hx, double hy) {
  std::string legs;
  for (int i = 0; i < 4; ++i) {
    const double lx = (i & 1 ? 1 : -1) * (hx - 0.03);
    const double ly = (i & 2 ? 1 : -1) * (hy - 0.03);
    legs += fmt::format("<geom type=\"box\" size=\"0.025 0.025 0.36\" pos=\"{} {} 0.36\"/>", lx, ly);
  }
  return fmt::format(
      "<body name=\"{0}\" pos=\"{1} {2} 0\"><geom name=\"{0}_top\" type=\"box\" size=\"{3} {4} 0.015\" "
      "pos=\"0 0 0.735\"/>{5}</body>\n",
      name, x, y, hx, hy, legs);
}

// The box robot: 0.668 m square, 0.3 m tall, its bottom 2 cm above the floor,
// with a mast at the back reaching 1.12 m. (No contact margin: MuJoCo 2.2.2's
// box-box collision reports bogus deep contacts for boxes within margin.)
inline std::string BoxRobot() {
  return R"(
    <body name="base_footprint">
      <joint name="base_x" type="slide" axis="1 0 0"/>
      <joint name="base_y" type="slide" axis="0 1 0"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1"/>
      <geom name="robot_base" type="box" size="0.334 0.334 0.15" pos="0 0 0.17" mass="150"
            contype="2" conaffinity="1" rgba="0.8 0.8 0.8 1"/>
      <body name="robot_mast" pos="-0.2 0 0.32">
        <geom name="robot_mast" type="box" size="0.1 0.15 0.4" pos="0 0 0.4" mass="20"
              contype="2" conaffinity="1"/>
      </body>
      <site name="base_laser" pos="0.275 0 0.303"/>
    </body>)";
}

inline std::string BoxRobotActuators() {
  return R"(
  <actuator>
    <velocity name="base_x" joint="base_x" kv="5000" ctrlrange="-1 1" forcerange="-600 600"/>
    <velocity name="base_y" joint="base_y" kv="5000" ctrlrange="-1 1" forcerange="-600 600"/>
    <velocity name="base_yaw" joint="base_yaw" kv="1000" ctrlrange="-2 2" forcerange="-60 60"/>
  </actuator>)";
}

// A mocap box parked 5 m under the floor until a test moves it in.
inline std::string MocapObstacle(const std::string& name, double hx, double hy, double height) {
  return fmt::format(
      "<body name=\"{0}\" mocap=\"true\" pos=\"0 0 -5\"><geom name=\"{0}\" type=\"box\" size=\"{1} {2} {3}\" "
      "pos=\"0 0 {3}\" rgba=\"0.9 0.2 0.2 1\"/></body>\n",
      name, hx, hy, 0.5 * height);
}

// A scene: floor (which the robot does not collide with), `world` bodies and
// the box robot.
inline std::string Scene(const std::string& world) {
  return fmt::format(R"(
<mujoco model="nav_test">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.002"/>
  <size nconmax="300" njmax="1200"/>
  <worldbody>
    <geom name="floor" type="plane" size="20 20 0.1" contype="4" conaffinity="5"/>
    {}
    {}
  </worldbody>
  {}
</mujoco>)",
                     world, BoxRobot(), BoxRobotActuators());
}

// Deepest penetration (negative distance) between a robot geom and any
// other geom among the current contacts; +infinity when they do not touch.
inline double RobotContactDistance(const mjModel* model, const mjData* data,
                                   const std::vector<bool>& robot_body) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& c = data->contact[i];
    const bool r1 = robot_body[model->geom_bodyid[c.geom1]];
    const bool r2 = robot_body[model->geom_bodyid[c.geom2]];
    if (r1 != r2) nearest = std::min(nearest, c.dist);
  }
  return nearest;
}

struct RunStats {
  double min_distance = std::numeric_limits<double>::infinity();  // contact distance, robot to anything else
  double end_time = 0.0;
  int steps = 0;
  bool done = false;
};

// Steps the simulation (mj_step1, controllers, mj_step2) until `done()` or
// `timeout` seconds pass, calling `event(data)` before and `observe(data)`
// after every step, and recording the deepest contact between the robot and
// anything that is not the robot.
inline RunStats Run(const mjModel* model, mjData* data, const std::vector<control::Controller*>& controllers,
                    const std::function<bool()>& done, double timeout, const std::vector<bool>& robot_body,
                    const std::function<void(mjData*)>& event = {},
                    const std::function<void(const mjData*)>& observe = {}) {
  RunStats stats;
  const double end = data->time + timeout;
  while (data->time < end) {
    if (done()) {
      stats.done = true;
      break;
    }
    if (event) event(data);
    mj_step1(model, data);
    stats.min_distance = std::min(stats.min_distance, RobotContactDistance(model, data, robot_body));
    for (control::Controller* controller : controllers) controller->Update(model, data);
    mj_step2(model, data);
    if (observe) observe(data);
    ++stats.steps;
  }
  if (!stats.done) stats.done = done();
  stats.end_time = data->time;
  return stats;
}

// A map of width x height metres (origin 0, 0; 5 cm cells) holding
// axis-aligned boxes {x0, y0, x1, y1}, named "box 0", "box 1", ...
inline StaticMap BoxMap(double width, double height, const std::vector<std::array<double, 4>>& boxes,
                        double resolution = 0.05) {
  GridSpec spec;
  spec.resolution = resolution;
  spec.width = static_cast<int>(std::lround(width / resolution));
  spec.height = static_cast<int>(std::lround(height / resolution));
  std::vector<StaticObstacle> obstacles;
  for (size_t i = 0; i < boxes.size(); ++i) {
    StaticObstacle obstacle;
    obstacle.shape = AxisAlignedBox(boxes[i][0], boxes[i][1], boxes[i][2], boxes[i][3]);
    obstacle.name = fmt::format("box {}", i);
    obstacle.z_max = 1.0;
    obstacles.push_back(obstacle);
  }
  return MakeStaticMap(spec, std::move(obstacles));
}

}  // namespace roboflow::nav::testing

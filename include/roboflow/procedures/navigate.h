#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "roboflow/nav/navigator.h"
#include "roboflow/nav/robot_base.h"
#include "roboflow/nav/static_map.h"
#include "roboflow/procedures/sim_robot.h"

namespace roboflow::procedures {

// navigate (docs/procedures.md): drive the base to a goal with a
// nav::Navigator (static map, laser, arms tucked through the robot's own arm
// controllers), then bring the arms back to where they were before the
// drive. One object per run: the static map is built at the first
// navigation and kept, and the navigator of the last navigation stays
// registered (holding the base) until the next one replaces it.
class Navigation {
 public:
  // `cover`: the places the static map must include besides the furniture
  // and the robot (the scenario's locations); every goal is added too.
  Navigation(SimRobot& robot, std::vector<Eigen::Vector2d> cover);
  ~Navigation();  // detaches the navigator from the robot's stepping loop
  Navigation(const Navigation&) = delete;
  Navigation& operator=(const Navigation&) = delete;

  // output::kSuccess when the base arrived and the arms are back;
  // output::kFailure with `failed_check` the navigator's outcome (no_path,
  // blocked, timeout) or failed_check::kUntuck, and a `reason`. Details:
  // goal, navigation (nav::ToJson), path_length, untuck. Throws
  // RunEndedError when the world cannot go on.
  std::string Navigate(double x, double y, double yaw, nlohmann::json& details);

 private:
  // The static map, (re)built when the goal lies off it.
  void CoverGoal(const Eigen::Vector2d& goal);
  // Registers a navigator to the goal (replacing the last one) and steps
  // until it is done; the goal goes into `details`.
  const nav::NavReport& Drive(double x, double y, double yaw, nlohmann::json& details);
  // The reverse of the navigator's tuck plan, stage by stage, into
  // `stages`; the message of the first obstructed stage, if any.
  std::optional<std::string> Untuck(const std::array<std::optional<control::ArmJoints>, 2>& before,
                                    nlohmann::json& stages);

  SimRobot& robot_;
  std::vector<Eigen::Vector2d> cover_;
  std::optional<nav::BaseLayout> base_;
  std::optional<nav::StaticMap> map_;
  std::vector<Eigen::Vector2d> map_goals_;  // pose goals the map was rebuilt to cover
  std::unique_ptr<nav::Navigator> navigator_;
};

}  // namespace roboflow::procedures

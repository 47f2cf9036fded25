#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/control/arm_motion.h"
#include "roboflow/control/gripper.h"
#include "roboflow/control/ik.h"
#include "roboflow/control/pose.h"
#include "roboflow/perception/markers.h"
#include "roboflow/perception/objects.h"

// What the procedures write into a trace record's `details`
// (docs/procedures.md lists the fields): poses, perceived objects and
// markers, IK results, arm motions and grasps. Numbers are rounded so that
// traces read well; rounding is deterministic, so a rerun writes the same
// bytes.
namespace roboflow::procedures {

// Rounds to `digits` decimals; never gives -0 (a trace shows 0).
double Round(double value, int digits = 6);

// The vector's entries, each rounded.
template <typename Vector>
nlohmann::json Rounded(const Vector& v, int digits = 6) {
  nlohmann::json list = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(v.size()); ++i) list.push_back(Round(v[i], digits));
  return list;
}

// {position: [x, y, z], orientation: [w, x, y, z]}, rounded to 1e-6.
nlohmann::json PoseJson(const control::Pose& pose);

// [{index, dims, position, yaw, symmetric, complete, on_support, color,
// pixels}], positions and yaw in the base frame.
nlohmann::json ObjectsJson(const std::vector<perception::PerceivedObject>& objects);
// [{index, id, position, distance}].
nlohmann::json MarkersJson(const std::vector<perception::PerceivedMarker>& markers);
// {reachable, position_error, orientation_error, within_limits, attempts,
// iterations, joints}.
nlohmann::json IkJson(const control::IkResult& ik);
// {outcome: reached | obstructed, requested_duration, planned_duration,
// time_taken, worst_joint, worst_error}.
nlohmann::json MotionJson(const control::MotionReport& report);
// {outcome: object | empty, gap, stopped_early, pads_touching, time_taken,
// timed_out}.
nlohmann::json GraspJson(const control::GraspReport& grasp);

}  // namespace roboflow::procedures

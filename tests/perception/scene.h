#pragma once

// Small MJCF scenes for the perception tests and benchmark: the PR2 (from
// models/pr2/pr2.xml, arms tucked) in front of a table with blocks, hollow
// cups, bottles, open boxes and ArUco markers, built the way src/world builds
// them (several geoms per hollow object). Ground truth for the tests comes
// from the simulator: body poses are read back from mjData, dims are the
// bounding boxes the objects were built with.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "roboflow/core/mujoco.h"

namespace roboflow::perception::testing {

enum class ObjectKind { kBlock, kCup, kBottle, kOpenBox };

struct SceneObject {
  ObjectKind kind = ObjectKind::kBlock;
  std::string name;
  // Bounding box in the object's own frame, x y z (cup and bottle: 2r, 2r, h).
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.05);
  Eigen::Vector2d xy_W = Eigen::Vector2d::Zero();  // bounding-box centre
  double yaw = 0.0;
  double bottom_z = 0.0;  // height of the bottom face in W; the table top when 0
  std::string rgba = "0.8 0.1 0.1 1";
};

// A fiducial: a thin box whose +z face carries the marker texture (black
// square of side `side` inside a white quiet zone of one cell).
struct SceneMarker {
  int id = 0;
  double side = 0.06;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  // x right, y up, z out of the face
};

struct Table {
  Eigen::Vector2d xy_W{1.2, 0.0};
  Eigen::Vector3d size{0.8, 1.4, 0.75};  // length (x), width (y), height
};

struct Scene {
  Table table;
  std::vector<SceneObject> objects;
  std::vector<SceneMarker> markers;
  // Base pose of the robot (x, y, yaw) and torso lift.
  std::array<double, 3> base{0.0, 0.0, 0.0};
  double torso = 0.0;
  // Extra MJCF put into the worldbody verbatim (walls, clutter).
  std::string extra_worldbody;

  double TableTop() const { return table.size.z(); }
  std::string Xml() const;
  std::vector<core::VirtualFile> Files() const;
};

// A compiled scene with its data, head aimed by AimHead.
struct Loaded {
  core::ModelPtr model;
  core::DataPtr data;
};

Loaded Load(const Scene& scene);

// Turns the head (pan, tilt) so that the head camera's optical axis passes
// through p_WTarget, then runs mj_forward. Returns the remaining angle error
// (radians).
double AimHead(const mjModel& model, mjData& data, const Eigen::Vector3d& p_WTarget);

// Pose of the robot base (base_footprint) in W from the simulator.
Eigen::Isometry3d BasePose(const mjModel& model, const mjData& data);
// Pose of a body in W from the simulator.
Eigen::Isometry3d BodyPose(const mjModel& model, const mjData& data, const std::string& body);

// The PNG texture of a marker (DICT_4X4_50, quiet zone of one cell).
std::string MarkerPng(int id);

}  // namespace roboflow::perception::testing

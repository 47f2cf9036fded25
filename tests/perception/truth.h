#pragma once

// Ground truth for the perception tests, read from the simulator, and the
// comparison of perceived objects against it.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "roboflow/perception/objects.h"
#include "scene.h"

namespace roboflow::perception::testing {

struct TrueObject {
  std::string name;
  std::array<double, 3> dims{};                            // sorted
  Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();  // body frame (box centre) in B
  Eigen::Vector2d long_axis_B = Eigen::Vector2d::UnitX();  // horizontal, any sign
  double distance = 0.0;                                   // camera to centre, m
};

std::vector<TrueObject> TrueObjects(const Scene& scene, const Loaded& loaded);

struct ObjectError {
  std::string name;
  double centre = 0.0;   // m, 3-D
  double dims = 0.0;     // m, largest over the three sorted dims
  double yaw_deg = 0.0;  // x-axis direction, non-symmetric objects only (else 0)
  double distance = 0.0;
  bool symmetric = false;
};

// The perceived object nearest to each true one (within `radius` of its
// centre), with errors; the unmatched true objects and perceived objects
// are listed by name / index.
struct Comparison {
  std::vector<ObjectError> errors;
  std::vector<std::string> missed;
  std::vector<int> phantoms;
};

Comparison Compare(const std::vector<TrueObject>& truth, const std::vector<PerceivedObject>& perceived,
                   double radius = 0.06);

}  // namespace roboflow::perception::testing

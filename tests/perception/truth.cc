#include "truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace roboflow::perception::testing {

std::vector<TrueObject> TrueObjects(const Scene& scene, const Loaded& loaded) {
  const Eigen::Isometry3d X_WB = BasePose(*loaded.model, *loaded.data);
  const int camera = mj_name2id(loaded.model.get(), mjOBJ_CAMERA, "head_camera");
  const Eigen::Vector3d p_WC(loaded.data->cam_xpos[3 * camera], loaded.data->cam_xpos[3 * camera + 1],
                             loaded.data->cam_xpos[3 * camera + 2]);
  std::vector<TrueObject> truth;
  for (const SceneObject& object : scene.objects) {
    TrueObject t;
    t.name = object.name;
    const Eigen::Isometry3d X_WO = BodyPose(*loaded.model, *loaded.data, object.name);
    t.X_BO = X_WB.inverse() * X_WO;
    const double x = object.size.x(), y = object.size.y();
    t.dims = {std::min(x, y), std::max(x, y), object.size.z()};
    const Eigen::Vector3d axis_B = t.X_BO.linear().col(x >= y ? 0 : 1);
    t.long_axis_B = axis_B.head<2>().normalized();
    t.distance = (X_WO.translation() - p_WC).norm();
    truth.push_back(t);
  }
  return truth;
}

Comparison Compare(const std::vector<TrueObject>& truth, const std::vector<PerceivedObject>& perceived,
                   double radius) {
  Comparison comparison;
  std::vector<bool> used(perceived.size(), false);
  for (const TrueObject& t : truth) {
    int best = -1;
    double best_distance = radius;
    for (std::size_t i = 0; i < perceived.size(); ++i) {
      const double d = (perceived[i].X_BL.translation() - t.X_BO.translation()).norm();
      if (!used[i] && d < best_distance) {
        best_distance = d;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) {
      comparison.missed.push_back(t.name);
      continue;
    }
    used[static_cast<std::size_t>(best)] = true;
    const PerceivedObject& p = perceived[static_cast<std::size_t>(best)];
    ObjectError e;
    e.name = t.name;
    e.centre = best_distance;
    for (int k = 0; k < 3; ++k) e.dims = std::max(e.dims, std::abs(p.dims[k] - t.dims[k]));
    e.distance = t.distance;
    e.symmetric = p.symmetric;
    if (!p.symmetric) {
      // The expected x axis: the true long side, pointing away from the robot.
      const Eigen::Isometry3d expected = LandmarkFrame(t.X_BO.translation(), t.long_axis_B, t.dims, 0.85);
      const double c = std::clamp(expected.linear().col(0).dot(p.X_BL.linear().col(0)), -1.0, 1.0);
      e.yaw_deg = std::acos(c) * 180.0 / std::numbers::pi;
    }
    comparison.errors.push_back(e);
  }
  for (std::size_t i = 0; i < perceived.size(); ++i) {
    if (!used[i]) comparison.phantoms.push_back(static_cast<int>(i));
  }
  return comparison;
}

}  // namespace roboflow::perception::testing

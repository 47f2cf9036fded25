#include "scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "roboflow/core/files.h"
#include "roboflow/core/paths.h"

namespace roboflow::perception::testing {
namespace {

std::string Quat(const Eigen::Quaterniond& q) {
  return fmt::format("{} {} {} {}", q.w(), q.x(), q.y(), q.z());
}

std::string YawQuat(double yaw) { return fmt::format("{} 0 0 {}", std::cos(yaw / 2), std::sin(yaw / 2)); }

// Parts of each object, in its body frame (origin at the bounding-box centre),
// mirroring src/world/builders.cc: open boxes are a floor and four walls, cups
// a ring of tilted wall segments over a recessed bottom disc, bottles three
// stacked cylinders.
std::string ObjectGeoms(const SceneObject& object) {
  const double hx = object.size.x() / 2, hy = object.size.y() / 2, hz = object.size.z() / 2;
  const std::string& rgba = object.rgba;
  std::string out;
  switch (object.kind) {
    case ObjectKind::kBlock:
      out += fmt::format(R"(<geom type="box" size="{} {} {}" rgba="{}"/>)", hx, hy, hz, rgba);
      break;
    case ObjectKind::kOpenBox: {
      const double wall =
          std::min(0.006, 0.15 * std::min({object.size.x(), object.size.y(), object.size.z()}));
      const double wall_half_z = (object.size.z() - wall) / 2;
      const double wall_z = -hz + wall + wall_half_z;
      out += fmt::format(R"(<geom type="box" size="{} {} {}" pos="0 0 {}" rgba="{}"/>)", hx, hy, wall / 2,
                         -hz + wall / 2, rgba);
      for (double s : {1.0, -1.0}) {
        out += fmt::format(R"(<geom type="box" size="{} {} {}" pos="{} 0 {}" rgba="{}"/>)", wall / 2, hy,
                           wall_half_z, s * (hx - wall / 2), wall_z, rgba);
        out += fmt::format(R"(<geom type="box" size="{} {} {}" pos="0 {} {}" rgba="{}"/>)", hx - wall,
                           wall / 2, wall_half_z, s * (hy - wall / 2), wall_z, rgba);
      }
      break;
    }
    case ObjectKind::kCup: {
      const double top = hx, bottom = 0.72 * hx, height = object.size.z();
      const double wall = std::min(0.0025, 0.1 * top);
      const double slope = std::atan2(top - bottom, height);
      const double slant = std::hypot(height, top - bottom);
      const int n = 16;
      const double half_width = top * std::tan(std::numbers::pi / n);
      const double mid_radius = (top + bottom) / 2;
      for (int i = 0; i < n; ++i) {
        const double theta = 2 * std::numbers::pi * i / n;
        const double c = std::cos(theta), s = std::sin(theta);
        const double radial = mid_radius - wall / 2 * std::cos(slope);
        const double z = wall / 2 * std::sin(slope);
        out += fmt::format(
            R"(<geom type="box" size="{} {} {}" pos="{} {} {}" xyaxes="{} {} {} {} {} 0" rgba="{}"/>)",
            wall / 2, half_width, slant / 2, radial * c, radial * s, z, std::cos(slope) * c,
            std::cos(slope) * s, -std::sin(slope), -s, c, rgba);
      }
      out += fmt::format(R"(<geom type="cylinder" size="{} {}" pos="0 0 {}" rgba="{}"/>)", bottom - wall,
                         wall / 2, -height / 2 + 0.003 + wall / 2, rgba);
      break;
    }
    case ObjectKind::kBottle: {
      const double r = hx, h = object.size.z(), bottom = -h / 2;
      const double neck = std::min(r, std::max(0.38 * r, 0.01));
      struct Part {
        double radius, from, to;
      };
      const Part parts[] = {{r, 0.0, 0.70}, {std::max(0.7 * r, neck), 0.70, 0.80}, {neck, 0.80, 1.0}};
      for (const Part& part : parts) {
        const double from = part.from == 0.0 ? 0.001 : part.from * h;
        const double to = part.to * h;
        out += fmt::format(R"(<geom type="cylinder" size="{} {}" pos="0 0 {}" rgba="{}"/>)", part.radius,
                           (to - from) / 2, bottom + (from + to) / 2, rgba);
      }
      break;
    }
  }
  return out;
}

}  // namespace

std::string MarkerPng(int id) {
  const int cell = 16;
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), id, 6 * cell, marker, 1);
  cv::Mat image;
  cv::copyMakeBorder(marker, image, cell, cell, cell, cell, cv::BORDER_CONSTANT, cv::Scalar(255));
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("PNG encoding failed");
  return {bytes.begin(), bytes.end()};
}

std::string Scene::Xml() const {
  std::string assets;
  std::string bodies;
  const double top = TableTop();
  const double slab = 0.03, leg = 0.05;
  const double tx = table.xy_W.x(), ty = table.xy_W.y(), lx = table.size.x() / 2, ly = table.size.y() / 2;
  bodies += fmt::format(R"(<body name="table" pos="{} {} 0">)", tx, ty);
  bodies += fmt::format(
      R"(<geom name="table_top" type="box" size="{} {} {}" pos="0 0 {}" rgba="0.55 0.42 0.3 1"/>)", lx, ly,
      slab / 2, top - slab / 2);
  for (double sx : {1.0, -1.0}) {
    for (double sy : {1.0, -1.0}) {
      bodies +=
          fmt::format(R"(<geom type="box" size="{} {} {}" pos="{} {} {}" rgba="0.45 0.34 0.25 1"/>)", leg / 2,
                      leg / 2, (top - slab) / 2, sx * (lx - leg), sy * (ly - leg), (top - slab) / 2);
    }
  }
  bodies += "</body>\n";
  for (const SceneObject& object : objects) {
    const double bottom = object.bottom_z > 0 ? object.bottom_z : top;
    bodies +=
        fmt::format(R"(<body name="{}" pos="{} {} {}" quat="{}">{}</body>)", object.name, object.xy_W.x(),
                    object.xy_W.y(), bottom + object.size.z() / 2, YawQuat(object.yaw), ObjectGeoms(object));
    bodies += "\n";
  }
  for (const SceneMarker& marker : markers) {
    const std::string name = fmt::format("marker_{}", marker.id);
    assets += fmt::format(R"(<texture name="{0}" type="2d" file="{0}.png"/>)", name);
    assets += fmt::format(R"(<material name="{0}" texture="{0}" specular="0" shininess="0"/>)", name);
    const double half = marker.side * 8.0 / 6.0 / 2.0;
    const Eigen::Vector3d p = marker.X_WM.translation();
    // The texture face is the box's +z face; the box is 1 mm thick, so its
    // centre sits half a millimetre behind the face.
    const Eigen::Vector3d centre = p - 0.0005 * marker.X_WM.linear().col(2);
    bodies += fmt::format(
        R"(<body name="{0}" pos="{1} {2} {3}" quat="{4}"><geom type="box" size="{5} {5} 0.0005" material="{0}"/></body>)",
        name, centre.x(), centre.y(), centre.z(), Quat(Eigen::Quaterniond(marker.X_WM.linear())), half);
    bodies += "\n";
  }
  return fmt::format(R"(
<mujoco model="perception_test">
  <include file="pr2.xml"/>
  <!-- These scenes are only rendered, never stepped: a small arena keeps
       compiling and mj_makeData fast (pr2.xml sizes it for busy physics;
       njmax enters mjData squared). -->
  <size nstack="200000" njmax="200" nconmax="100"/>
  <statistic center="1 0 0.6" extent="3"/>
  <asset>
    <texture name="floor_grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.26 0.28 0.3" width="256" height="256"/>
    <material name="floor" texture="floor_grid" texrepeat="6 6" reflectance="0"/>
    {0}
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="1 0 5" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <light name="fill" directional="true" castshadow="false" pos="1 0 5" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
    <geom name="floor" type="plane" size="6 6 0.05" material="floor"/>
    {1}
    {2}
  </worldbody>
</mujoco>)",
                     assets, bodies, extra_worldbody);
}

std::vector<core::VirtualFile> Scene::Files() const {
  std::vector<core::VirtualFile> files;
  files.push_back({"pr2.xml", core::ReadExistingFile(core::ModelPath("pr2/pr2.xml"))});
  for (const SceneMarker& marker : markers)
    files.push_back({fmt::format("marker_{}.png", marker.id), MarkerPng(marker.id)});
  return files;
}

namespace {

void SetJoint(const mjModel& model, mjData& data, const char* name, double value) {
  const int joint = mj_name2id(&model, mjOBJ_JOINT, name);
  if (joint < 0) throw std::runtime_error(fmt::format("no joint {}", name));
  data.qpos[model.jnt_qposadr[joint]] = value;
}

}  // namespace

Loaded Load(const Scene& scene) {
  Loaded loaded;
  loaded.model = core::LoadModelFromXml(scene.Xml(), scene.Files());
  loaded.data = core::MakeData(loaded.model.get());
  const mjModel& m = *loaded.model;
  mjData& d = *loaded.data;
  SetJoint(m, d, "base_x", scene.base[0]);
  SetJoint(m, d, "base_y", scene.base[1]);
  SetJoint(m, d, "base_yaw", scene.base[2]);
  SetJoint(m, d, "torso_lift_joint", scene.torso);
  // The "tucked" keyframe of models/pr2/pr2_scene.xml: arms folded below the
  // head camera's view.
  const char* joints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "upper_arm_roll_joint",
                          "elbow_flex_joint",   "forearm_roll_joint",  "wrist_flex_joint",
                          "wrist_roll_joint"};
  const double right[] = {-0.023593, 1.10728, -1.5566882, -2.124408, -1.4175, -1.8417, 0.21436};
  const double left[] = {0.06024, 1.248526, 1.78907, -1.683386, -1.7343417, -0.0962141, -0.0864407};
  for (int i = 0; i < 7; ++i) {
    SetJoint(m, d, fmt::format("r_{}", joints[i]).c_str(), right[i]);
    SetJoint(m, d, fmt::format("l_{}", joints[i]).c_str(), left[i]);
  }
  mj_forward(&m, &d);
  return loaded;
}

Eigen::Isometry3d BodyPose(const mjModel& model, const mjData& data, const std::string& body) {
  const int id = mj_name2id(&model, mjOBJ_BODY, body.c_str());
  if (id < 0) throw std::runtime_error("no body " + body);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(data.xpos[3 * id], data.xpos[3 * id + 1], data.xpos[3 * id + 2]);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = data.xmat[9 * id + 3 * r + c];
  }
  X.linear() = R;
  return X;
}

Eigen::Isometry3d BasePose(const mjModel& model, const mjData& data) {
  return BodyPose(model, data, "base_footprint");
}

double AimHead(const mjModel& model, mjData& data, const Eigen::Vector3d& p_WTarget) {
  const int camera = mj_name2id(&model, mjOBJ_CAMERA, "head_camera");
  const int pan = model.jnt_qposadr[mj_name2id(&model, mjOBJ_JOINT, "head_pan_joint")];
  const int tilt = model.jnt_qposadr[mj_name2id(&model, mjOBJ_JOINT, "head_tilt_joint")];
  double error = 0.0;
  // The camera is offset from both head axes, so aim by fixed-point
  // iteration: turn by the angle between the optical axis and the target,
  // seen in the base frame's azimuth / elevation.
  for (int iteration = 0; iteration < 30; ++iteration) {
    mj_forward(&model, &data);
    const Eigen::Vector3d p_WC(data.cam_xpos[3 * camera], data.cam_xpos[3 * camera + 1],
                               data.cam_xpos[3 * camera + 2]);
    // MuJoCo cameras look along -z of cam_xmat.
    const Eigen::Vector3d forward(-data.cam_xmat[9 * camera + 2], -data.cam_xmat[9 * camera + 5],
                                  -data.cam_xmat[9 * camera + 8]);
    const Eigen::Vector3d wanted = (p_WTarget - p_WC).normalized();
    const double azimuth_error = std::atan2(wanted.y(), wanted.x()) - std::atan2(forward.y(), forward.x());
    const double elevation_error = std::asin(wanted.z()) - std::asin(forward.z());
    data.qpos[pan] += std::remainder(azimuth_error, 2 * std::numbers::pi);
    data.qpos[tilt] -= elevation_error;  // the tilt joint's +y axis tilts the head down
    error = std::acos(std::clamp(forward.dot(wanted), -1.0, 1.0));
  }
  mj_forward(&model, &data);
  return error;
}

}  // namespace roboflow::perception::testing

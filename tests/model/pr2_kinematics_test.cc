// Checks models/pr2/pr2.xml against the PR2 fact table (a copy of the
// project's reference data, models/pr2/pr2_kinematics.yaml): joint axes and
// ranges, forward kinematics computed independently from the table's joint
// origins and axes, the head camera, masses.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pr2_test_util.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"

namespace roboflow::model_test {
namespace {

// One joint of the fact table: child frame = parent frame * origin * motion.
struct TableJoint {
  std::string name, type, parent, child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool has_limits = false;
  double lower = 0.0, upper = 0.0;
};

Eigen::Vector3d Vec3(const YAML::Node& node) {
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

// URDF rpy: fixed-axis roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d Origin(const YAML::Node& origin) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (!origin) return X;
  const Eigen::Vector3d rpy = Vec3(origin["rpy"]);
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Vec3(origin["xyz"]);
  return X;
}

std::string Reprefix(const std::string& text, const std::string& prefix) {
  return text.rfind("l_", 0) == 0 ? prefix + text.substr(2) : text;
}

// `fallback_name`: for joints the table keys by name instead of listing it.
TableJoint ParseJoint(const YAML::Node& node, const std::string& prefix = "",
                      const std::string& fallback_name = "") {
  TableJoint joint;
  joint.name = node["name"] ? node["name"].as<std::string>() : fallback_name;
  joint.type = node["type"] ? node["type"].as<std::string>() : "fixed";  // camera frames omit it
  joint.parent = node["parent"].as<std::string>();
  joint.child = node["child"].as<std::string>();
  if (!prefix.empty()) {
    joint.name = Reprefix(joint.name, prefix);
    joint.parent = Reprefix(joint.parent, prefix);
    joint.child = Reprefix(joint.child, prefix);
  }
  joint.origin = Origin(node["origin"]);
  if (node["axis"]) joint.axis = Vec3(node["axis"]);
  if (node["limits"] && node["limits"]["lower"]) {
    joint.has_limits = true;
    joint.lower = node["limits"]["lower"].as<double>();
    joint.upper = node["limits"]["upper"].as<double>();
  }
  return joint;
}

// The fact table's kinematic tree, indexed by child link.
class FactTable {
 public:
  FactTable() : root_(YAML::LoadFile(core::ModelPath("pr2/pr2_kinematics.yaml").string())) {
    Add(ParseJoint(root_["base"]["base_footprint_joint"], "", "base_footprint_joint"));
    Add(ParseJoint(root_["base"]["base_laser"]["joint"]));
    for (const YAML::Node& joint : root_["torso"]["joints"]) Add(ParseJoint(joint));
    for (const YAML::Node& joint : root_["head"]["joints"]) Add(ParseJoint(joint));
    const YAML::Node kinect = root_["cameras"]["kinect_head_mount"];
    Add(ParseJoint(kinect["mount_joint"]));
    Add(ParseJoint(kinect["ir_joint"]));
    Add(ParseJoint(kinect["rgb_joint"]));
    for (const char* side : {"left", "right"}) {
      for (const YAML::Node& joint : root_["arms"][side]["joints"]) Add(ParseJoint(joint));
    }
    // The gripper section lists the left gripper; the right one differs only
    // in its prefix.
    for (const YAML::Node& joint : root_["gripper"]["joints"]) {
      Add(ParseJoint(joint, "l_"));
      Add(ParseJoint(joint, "r_"));
    }
  }

  const YAML::Node& root() const { return root_; }
  const TableJoint& joint(const std::string& name) const {
    for (const auto& [child, joint] : by_child_) {
      if (joint.name == name) return joint;
    }
    throw std::runtime_error("fact table has no joint " + name);
  }
  bool has_link(const std::string& link) const { return by_child_.count(link) > 0; }

  // X_FootprintLink for joint values q (by joint name; missing = 0).
  Eigen::Isometry3d Fk(const std::string& link, const std::map<std::string, double>& q) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    std::string current = link;
    while (current != "base_footprint") {
      const TableJoint& joint = by_child_.at(current);
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      const auto value = q.find(joint.name);
      const double v = value == q.end() ? 0.0 : value->second;
      if (joint.type == "revolute" || joint.type == "continuous") {
        motion.linear() = Eigen::AngleAxisd(v, joint.axis.normalized()).toRotationMatrix();
      } else if (joint.type == "prismatic") {
        motion.translation() = v * joint.axis;
      }
      X = joint.origin * motion * X;
      current = joint.parent;
    }
    return X;
  }

 private:
  void Add(const TableJoint& joint) { by_child_[joint.child] = joint; }
  YAML::Node root_;
  std::map<std::string, TableJoint> by_child_;
};

// The joints the rest of the project codes against (docs/model.md).
std::vector<std::string> ActuatedTableJoints() {
  std::vector<std::string> names = {"torso_lift_joint", "head_pan_joint", "head_tilt_joint"};
  for (const char* prefix : {"r_", "l_"}) {
    for (std::string_view joint : kArmJoints) names.push_back(prefix + std::string(joint));
  }
  return names;
}

class Pr2KinematicsTest : public ::testing::Test {
 protected:
  // One model, data and parsed table for the suite: each test resets the
  // data (Pose), and loading them is most of the suite's cost.
  static void SetUpTestSuite() {
    shared_table_ = new FactTable();
    shared_model_ = core::LoadModelFromFile(core::ModelPath("pr2/pr2_scene.xml").string()).release();
    shared_data_ = core::MakeData(shared_model_).release();
  }
  static void TearDownTestSuite() {
    core::DataPtr(shared_data_).reset();
    core::ModelPtr(shared_model_).reset();
    delete shared_table_;
  }

  int Id(mjtObj type, const std::string& name) const {
    const int id = mj_name2id(model_, type, name.c_str());
    EXPECT_GE(id, 0) << name;
    return id;
  }

  // Sets the model to the joint values `q` (base pose via base_x/y/yaw) and
  // runs kinematics.
  void Pose(const std::map<std::string, double>& q) {
    mj_resetData(model_, data_);
    for (const auto& [name, value] : q) data_->qpos[model_->jnt_qposadr[Id(mjOBJ_JOINT, name)]] = value;
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);
    mj_camlight(model_, data_);  // camera poses
  }

  Eigen::Isometry3d X_WB(int body) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * body);
    X.translation() = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * body);
    return X;
  }

  // Compares every body and site that stands for a fact-table link with the
  // table's forward kinematics, base pose included.
  void ExpectMatchesTable(const std::map<std::string, double>& q) {
    Pose(q);
    auto value = [&](const char* name) { return q.count(name) ? q.at(name) : 0.0; };
    Eigen::Isometry3d X_WFootprint = Eigen::Isometry3d::Identity();
    X_WFootprint.translation() = Eigen::Vector3d(value("base_x"), value("base_y"), 0.0);
    X_WFootprint.linear() = Eigen::AngleAxisd(value("base_yaw"), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    int compared = 0;
    for (int body = 1; body < model_->nbody; ++body) {
      const std::string name = mj_id2name(model_, mjOBJ_BODY, body);
      // Finger bodies are slides in the model, hinges in the table.
      if (!table_.has_link(name) || name.find("finger") != std::string::npos) continue;
      const Eigen::Isometry3d expected = X_WFootprint * table_.Fk(name, q);
      const Eigen::Isometry3d actual = X_WB(body);
      EXPECT_LT((expected.translation() - actual.translation()).norm(), 1e-9) << name;
      EXPECT_LT((expected.linear() - actual.linear()).norm(), 1e-9) << name;
      ++compared;
    }
    EXPECT_EQ(compared, 24);  // base_link, torso, head pan/tilt, 2 x (9 arm links + palm)
    for (const char* prefix : {"r_", "l_"}) {
      const std::string link = std::string(prefix) + "gripper_tool_frame";
      const int site = Id(mjOBJ_SITE, link);
      const Eigen::Isometry3d expected = X_WFootprint * table_.Fk(link, q);
      EXPECT_LT((expected.translation() - SitePosition(data_, site)).norm(), 1e-9) << link;
      EXPECT_LT((expected.linear() - SiteRotation(data_, site)).norm(), 1e-9) << link;
    }
    const Eigen::Isometry3d X_WLaser = X_WFootprint * table_.Fk("base_laser_link", q);
    EXPECT_LT((X_WLaser.translation() - SitePosition(data_, Id(mjOBJ_SITE, "base_laser"))).norm(), 1e-9);

    // Head camera at the Kinect RGB frame; MJCF cameras look along their -z
    // with +y up, the RGB link looks along +x with +z up.
    const Eigen::Isometry3d X_WRgb = X_WFootprint * table_.Fk("head_mount_kinect_rgb_link", q);
    const int camera = Id(mjOBJ_CAMERA, "head_camera");
    const Eigen::Vector3d p_WC = Eigen::Map<const Eigen::Vector3d>(data_->cam_xpos + 3 * camera);
    const Eigen::Matrix3d R_WC =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->cam_xmat + 9 * camera);
    EXPECT_LT((X_WRgb.translation() - p_WC).norm(), 1e-6);
    EXPECT_LT((-R_WC.col(2) - X_WRgb.linear().col(0)).norm(), 1e-9) << "camera must look along the link's +x";
    EXPECT_LT((R_WC.col(1) - X_WRgb.linear().col(2)).norm(), 1e-9) << "camera up must be the link's +z";
    const int camera_site = Id(mjOBJ_SITE, "head_camera");
    EXPECT_LT((SitePosition(data_, camera_site) - p_WC).norm(), 1e-9);
    EXPECT_LT((SiteRotation(data_, camera_site) - R_WC).norm(), 1e-9);
  }

  static inline FactTable* shared_table_ = nullptr;
  static inline mjModel* shared_model_ = nullptr;
  static inline mjData* shared_data_ = nullptr;
  const FactTable& table_ = *shared_table_;
  mjModel* const model_ = shared_model_;
  mjData* const data_ = shared_data_;
};

TEST_F(Pr2KinematicsTest, JointAxesRangesAndOriginsMatchTheFactTable) {
  for (const std::string& name : ActuatedTableJoints()) {
    SCOPED_TRACE(name);
    const TableJoint& expected = table_.joint(name);
    const int joint = Id(mjOBJ_JOINT, name);
    ASSERT_GE(joint, 0);
    EXPECT_EQ(model_->jnt_type[joint], expected.type == "prismatic" ? mjJNT_SLIDE : mjJNT_HINGE);
    // Every body frame is aligned with its parent (all origins have rpy 0),
    // so the joint axis in the body frame is the table's axis.
    const Eigen::Vector3d axis = Eigen::Map<const Eigen::Vector3d>(model_->jnt_axis + 3 * joint);
    EXPECT_LT((axis - expected.axis).norm(), 1e-12);
    EXPECT_EQ(model_->jnt_limited[joint] != 0, expected.has_limits);
    if (expected.has_limits) {
      EXPECT_DOUBLE_EQ(model_->jnt_range[2 * joint], expected.lower);
      EXPECT_DOUBLE_EQ(model_->jnt_range[2 * joint + 1], expected.upper);
    }
    // The joint sits at its body's origin, which is the table's origin in
    // the parent link, or the parent's merged fixed child.
    const int body = model_->jnt_bodyid[joint];
    const Eigen::Vector3d p_PB = Eigen::Map<const Eigen::Vector3d>(model_->body_pos + 3 * body);
    EXPECT_LT((p_PB - expected.origin.translation()).norm(), 1e-12);
    EXPECT_LT(Eigen::Map<const Eigen::Vector3d>(model_->jnt_pos + 3 * joint).norm(), 1e-12);
    // Same-named position servo with the joint's range as ctrlrange.
    const int actuator = Id(mjOBJ_ACTUATOR, name);
    ASSERT_GE(actuator, 0);
    EXPECT_EQ(model_->actuator_trnid[2 * actuator], joint);
    EXPECT_EQ(model_->actuator_ctrllimited[actuator] != 0, expected.has_limits);
    if (expected.has_limits) {
      EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator], expected.lower);
      EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator + 1], expected.upper);
    }
  }
}

TEST_F(Pr2KinematicsTest, BaseJointsAndVelocityLimits) {
  const YAML::Node limits = table_.root()["summary"]["base_velocity_limits"];
  struct Expected {
    const char* name;
    int type;
    Eigen::Vector3d axis;
    double limit;
  };
  for (const Expected& e :
       {Expected{"base_x", mjJNT_SLIDE, Eigen::Vector3d::UnitX(), limits["translational"].as<double>()},
        Expected{"base_y", mjJNT_SLIDE, Eigen::Vector3d::UnitY(), limits["translational"].as<double>()},
        Expected{"base_yaw", mjJNT_HINGE, Eigen::Vector3d::UnitZ(), limits["rotational"].as<double>()}}) {
    SCOPED_TRACE(e.name);
    const int joint = Id(mjOBJ_JOINT, e.name);
    EXPECT_EQ(model_->jnt_type[joint], e.type);
    EXPECT_EQ(model_->jnt_bodyid[joint], Id(mjOBJ_BODY, "base_footprint"));
    EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(model_->jnt_axis + 3 * joint) - e.axis).norm(), 1e-12);
    EXPECT_FALSE(model_->jnt_limited[joint]);
    const int actuator = Id(mjOBJ_ACTUATOR, e.name);
    EXPECT_EQ(model_->actuator_trnid[2 * actuator], joint);
    // A velocity servo: gain kv on ctrl, bias -kv on the joint velocity.
    EXPECT_EQ(model_->actuator_biastype[actuator], mjBIAS_AFFINE);
    EXPECT_GT(model_->actuator_gainprm[mjNGAIN * actuator], 0.0);
    EXPECT_DOUBLE_EQ(model_->actuator_biasprm[mjNBIAS * actuator + 2],
                     -model_->actuator_gainprm[mjNGAIN * actuator]);
    EXPECT_TRUE(model_->actuator_ctrllimited[actuator]);
    EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator], -e.limit);
    EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator + 1], e.limit);
  }
  // base_link rides 0.051 above base_footprint, which sits on the floor.
  const int base_link = Id(mjOBJ_BODY, "base_link");
  EXPECT_EQ(model_->body_parentid[base_link], Id(mjOBJ_BODY, "base_footprint"));
  EXPECT_DOUBLE_EQ(model_->body_pos[3 * base_link + 2],
                   table_.joint("base_footprint_joint").origin.translation().z());
}

TEST_F(Pr2KinematicsTest, GripperFingersOpenToTheTableGap) {
  const double max_gap = table_.root()["summary"]["gripper_max_opening"].as<double>();
  for (const char* prefix : {"r_", "l_"}) {
    SCOPED_TRACE(prefix);
    double total = 0.0;
    for (const char* finger : {"gripper_l_finger_joint", "gripper_r_finger_joint"}) {
      const int joint = Id(mjOBJ_JOINT, std::string(prefix) + finger);
      EXPECT_EQ(model_->jnt_type[joint], mjJNT_SLIDE);
      EXPECT_DOUBLE_EQ(model_->jnt_range[2 * joint], 0.0);
      total += model_->jnt_range[2 * joint + 1];
    }
    EXPECT_NEAR(total, max_gap, 1e-12);
    const int actuator = Id(mjOBJ_ACTUATOR, std::string(prefix) + "gripper");
    EXPECT_EQ(model_->actuator_trntype[actuator], mjTRN_TENDON);
    EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator], 0.0);
    EXPECT_NEAR(model_->actuator_ctrlrange[2 * actuator + 1], max_gap, 1e-12);
    EXPECT_TRUE(model_->actuator_forcelimited[actuator]);
  }
}

TEST_F(Pr2KinematicsTest, ToolFramesAtTheZeroPose) {
  for (double lift : {0.0, 0.2, 0.33}) {
    SCOPED_TRACE(lift);
    Pose({{"torso_lift_joint", lift}});
    const Eigen::Vector3d p_right = SitePosition(data_, Id(mjOBJ_SITE, "r_gripper_tool_frame"));
    const Eigen::Vector3d p_left = SitePosition(data_, Id(mjOBJ_SITE, "l_gripper_tool_frame"));
    EXPECT_LT((p_right - Eigen::Vector3d(0.951, -0.188, 0.790675 + lift)).norm(), 1e-3);
    EXPECT_LT((p_left - Eigen::Vector3d(0.951, 0.188, 0.790675 + lift)).norm(), 1e-3);
    // Axis-aligned at the zero pose: x out of the hand, fingers close along y.
    EXPECT_LT(
        (SiteRotation(data_, Id(mjOBJ_SITE, "r_gripper_tool_frame")) - Eigen::Matrix3d::Identity()).norm(),
        1e-12);
  }
  // The tool frame is 0.18 ahead of the wrist roll axis, between the pads.
  const int site = Id(mjOBJ_SITE, "r_gripper_tool_frame");
  EXPECT_EQ(model_->site_bodyid[site], Id(mjOBJ_BODY, "r_gripper_palm_link"));
  EXPECT_LT(
      (Eigen::Map<const Eigen::Vector3d>(model_->site_pos + 3 * site) - Eigen::Vector3d(0.18, 0, 0)).norm(),
      1e-12);
}

TEST_F(Pr2KinematicsTest, ForwardKinematicsMatchesTheFactTableChain) {
  ExpectMatchesTable({});
  // S8 tucked and untucked arms.
  const YAML::Node poses = table_.root()["arms"]["standard_poses"];
  for (const char* which : {"tucked", "untucked"}) {
    SCOPED_TRACE(which);
    std::map<std::string, double> q = {{"torso_lift_joint", 0.1}};
    for (const char* side : {"l", "r"}) {
      const YAML::Node values = poses[std::string(side) + "_arm_" + which];
      for (size_t i = 0; i < kArmJoints.size(); ++i) {
        q[std::string(side) + "_" + std::string(kArmJoints[i])] = values[i].as<double>();
      }
    }
    ExpectMatchesTable(q);
  }
  // Random poses across every joint's range, base pose included.
  std::mt19937_64 random(20240611);
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE(trial);
    std::map<std::string, double> q;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const std::string& name : ActuatedTableJoints()) {
      const TableJoint& joint = table_.joint(name);
      const double lower = joint.has_limits ? joint.lower : -M_PI;
      const double upper = joint.has_limits ? joint.upper : M_PI;
      q[name] = lower + (upper - lower) * unit(random);
    }
    q["base_x"] = 4.0 * unit(random) - 2.0;
    q["base_y"] = 4.0 * unit(random) - 2.0;
    q["base_yaw"] = 2.0 * M_PI * unit(random) - M_PI;
    ExpectMatchesTable(q);
  }
}

TEST_F(Pr2KinematicsTest, HeadCameraIsTheKinectRgbCamera) {
  const YAML::Node kinect = table_.root()["cameras"]["kinect_head_mount"];
  const double hfov = kinect["hfov"].as<double>();
  const double width = kinect["resolution"][0].as<double>();
  const double height = kinect["resolution"][1].as<double>();
  // MJCF fovy is vertical: from the horizontal FOV through the aspect ratio.
  const double fovy_deg = 2.0 * std::atan(std::tan(hfov / 2.0) * height / width) * 180.0 / M_PI;
  const int camera = Id(mjOBJ_CAMERA, "head_camera");
  EXPECT_NEAR(model_->cam_fovy[camera], fovy_deg, 1e-3);
  EXPECT_NEAR(model_->cam_fovy[camera], kinect["fovy_deg"].as<double>(), 1e-3);
  EXPECT_EQ(model_->cam_bodyid[camera], Id(mjOBJ_BODY, "head_tilt_link"));
  // The offscreen buffer fits a full Kinect frame.
  EXPECT_GE(model_->vis.global.offwidth, static_cast<int>(width));
  EXPECT_GE(model_->vis.global.offheight, static_cast<int>(height));
}

TEST_F(Pr2KinematicsTest, MassesMatchTheUrdf) {
  const double urdf_total = table_.root()["summary"]["total_mass_urdf"].as<double>();
  const double robot = model_->body_subtreemass[Id(mjOBJ_BODY, "base_footprint")];
  EXPECT_NEAR(robot, urdf_total, 0.05 * urdf_total);
  const double arm = table_.root()["arms"]["left"]["merged_body"]["arm_total_incl_gripper"].as<double>();
  for (const char* prefix : {"r_", "l_"}) {
    EXPECT_NEAR(model_->body_subtreemass[Id(mjOBJ_BODY, std::string(prefix) + "shoulder_pan_link")], arm,
                1e-3)
        << prefix;
  }
  const YAML::Node torso = table_.root()["torso"]["joints"][0]["child_link"];
  EXPECT_GE(model_->body_mass[Id(mjOBJ_BODY, "torso_lift_link")], torso["mass"].as<double>());
  RecordProperty("robot_mass_kg", std::to_string(robot));
}

}  // namespace
}  // namespace roboflow::model_test

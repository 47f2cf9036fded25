// pr2.xml as a scene composer sees it: robot only, included through the VFS,
// every documented name present, contact buffers big enough for a busy table.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pr2_test_util.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/paths.h"

namespace roboflow::model_test {
namespace {

TEST(Pr2SceneTest, Pr2XmlIsRobotOnly) {
  core::ModelPtr model = core::LoadModelFromFile(core::ModelPath("pr2/pr2.xml").string());
  const mjModel* m = model.get();
  EXPECT_EQ(m->nlight, 0);
  EXPECT_EQ(m->nkey, 0) << "keyframes fix nq and break composed scenes";
  const int root = mj_name2id(m, mjOBJ_BODY, "base_footprint");
  for (int geom = 0; geom < m->ngeom; ++geom) {
    SCOPED_TRACE(mj_id2name(m, mjOBJ_GEOM, geom) ? mj_id2name(m, mjOBJ_GEOM, geom) : "unnamed");
    EXPECT_NE(m->geom_type[geom], mjGEOM_PLANE);
    EXPECT_EQ(m->body_rootid[m->geom_bodyid[geom]], root) << "every geom belongs to the robot";
    EXPECT_EQ(m->geom_group[geom], 2);
    // Robot bits only in contype; bit 0 in conaffinity (or no collision).
    EXPECT_EQ(m->geom_contype[geom] & 1, 0);
    if (m->geom_contype[geom] != 0) {
      EXPECT_EQ(m->geom_conaffinity[geom] & 1, 1);
    }
  }
  // The global settings the robot needs travel with it.
  EXPECT_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(m->opt.impratio, 10.0);
  EXPECT_GE(m->nconmax, 400);
  EXPECT_GE(m->njmax, 1600);
}

TEST(Pr2SceneTest, EveryDocumentedNameExists) {
  core::ModelPtr model = LoadPr2SceneWith("");
  const mjModel* m = model.get();
  auto expect = [&](mjtObj type, const std::string& name) {
    EXPECT_GE(mj_name2id(m, type, name.c_str()), 0) << mju_type2Str(type) << " " << name;
  };
  for (const char* body :
       {"base_footprint", "base_link", "torso_lift_link", "head_pan_link", "head_tilt_link"}) {
    expect(mjOBJ_BODY, body);
  }
  for (const char* joint :
       {"base_x", "base_y", "base_yaw", "torso_lift_joint", "head_pan_joint", "head_tilt_joint"}) {
    expect(mjOBJ_JOINT, joint);
    expect(mjOBJ_ACTUATOR, joint);
  }
  for (const std::string p : {"r_", "l_"}) {
    for (const char* link :
         {"shoulder_pan_link", "shoulder_lift_link", "upper_arm_roll_link", "upper_arm_link",
          "elbow_flex_link", "forearm_roll_link", "forearm_link", "wrist_flex_link", "wrist_roll_link",
          "gripper_palm_link", "gripper_l_finger_link", "gripper_r_finger_link"}) {
      expect(mjOBJ_BODY, p + link);
    }
    for (std::string_view joint : kArmJoints) {
      expect(mjOBJ_JOINT, p + std::string(joint));
      expect(mjOBJ_ACTUATOR, p + std::string(joint));
    }
    expect(mjOBJ_JOINT, p + "gripper_l_finger_joint");
    expect(mjOBJ_JOINT, p + "gripper_r_finger_joint");
    expect(mjOBJ_ACTUATOR, p + "gripper");
    expect(mjOBJ_TENDON, p + "gripper_gap");
    expect(mjOBJ_EQUALITY, p + "gripper_coupling");
    expect(mjOBJ_SITE, p + "gripper_tool_frame");
    for (const char* sensor : {"gripper_gap", "gripper_force", "gripper_l_pad", "gripper_r_pad"}) {
      expect(mjOBJ_SENSOR, p + sensor);
    }
  }
  expect(mjOBJ_SITE, "base_laser");
  expect(mjOBJ_SITE, "base_footprint");
  expect(mjOBJ_SITE, "head_camera");
  expect(mjOBJ_CAMERA, "head_camera");
  EXPECT_EQ(m->nu, 22);
}

TEST(Pr2SceneTest, GripperOpensClosesAndSensesTheGap) {
  core::ModelPtr model = LoadPr2SceneWith("");
  core::DataPtr data = core::MakeData(model.get());
  const mjModel* m = model.get();
  mjData* d = data.get();
  const ArmIndex right = FindArm(m, "r_");
  SetArm(d, right, kRightUntucked);
  SetArm(d, FindArm(m, "l_"), kLeftUntucked);
  const std::vector<int> dofs = GravityCompensatedDofs(m);
  const int gap_sensor = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "r_gripper_gap")];
  for (double target : {0.09, 0.03, 0.0}) {
    SCOPED_TRACE(target);
    d->ctrl[right.gripper] = target;
    for (int i = 0; i < 500; ++i) StepCompensated(m, d, dofs);
    const double gap = d->qpos[right.l_finger_qpos] + d->qpos[right.r_finger_qpos];
    EXPECT_NEAR(gap, target, 1e-3);
    EXPECT_NEAR(d->sensordata[gap_sensor], gap, 1e-12);
    // The coupling keeps the hand symmetric.
    EXPECT_NEAR(d->qpos[right.l_finger_qpos], d->qpos[right.r_finger_qpos], 1e-4);
  }
}

// 24 objects on a table (boxes, cylinders, 17-geom cups) and both grippers
// closed on blocks: the contact and constraint buffers must have room to
// spare (a full buffer drops contacts with only a warning, which the test
// main turns into a failure).
TEST(Pr2SceneTest, BusyTableFitsTheContactBuffers) {
  std::string world = R"(<geom name="table" type="box" size="0.4 0.8 0.3625" pos="0.95 0 0.3625"/>)";
  int index = 0;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 6; ++col, ++index) {
      const double x = 0.80 + 0.1 * row, y = -0.5 + 0.2 * col, z = 0.725;
      std::string geoms;
      switch (index % 3) {
        case 0:
          geoms = fmt::format(R"(<geom type="box" size="0.025 0.025 0.025" pos="0 0 0.025" mass="0.08"/>)");
          break;
        case 1:
          // A 0.5 kg bottle on a thin square foot (a lone cylinder on a box
          // is a single rocking contact in MuJoCo 2.2).
          geoms = R"(<geom type="box" size="0.0224 0.0224 0.002" pos="0 0 0.002" mass="0.01"/>)"
                  R"(<geom type="cylinder" size="0.033 0.1095" pos="0 0 0.1105" mass="0.49"/>)";
          break;
        default:
          // A tapered paper cup (r 3 cm at the bottom, 4 cm at the top, 10 cm
          // high) standing on the edges of its 16 wall boxes.
          for (int s = 0; s < 16; ++s) {
            const double a = 2 * M_PI * s / 16, tilt = std::atan2(0.01, 0.1), r = 0.035 - 0.00125;
            const Eigen::Quaterniond q(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()));
            geoms += fmt::format(
                R"(<geom type="box" size="0.00125 0.0079 0.05025" pos="{} {} 0.05" quat="{} {} {} {}" mass="0.0009"/>)",
                r * std::cos(a), r * std::sin(a), q.w(), q.x(), q.y(), q.z());
          }
          geoms += R"(<geom type="cylinder" size="0.028 0.00125" pos="0 0 0.00425" mass="0.005"/>)";
      }
      world +=
          fmt::format(R"(<body name="item{}" pos="{} {} {}"><freejoint/>{}</body>)", index, x, y, z, geoms);
    }
  }
  // One block for each hand, at the table's front edge.
  for (const char* side : {"r", "l"}) {
    world += fmt::format(
        R"(<body name="{}_held" pos="0.65 {} 0.75"><freejoint/><geom type="box" size="0.025 0.025 0.025" mass="0.08"/></body>)",
        side, side[0] == 'r' ? -0.188 : 0.188);
  }
  core::ModelPtr model = LoadPr2SceneWith(world);
  core::DataPtr data = core::MakeData(model.get());
  const mjModel* m = model.get();
  mjData* d = data.get();
  d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "torso_lift_joint")]] = 0.15;
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "torso_lift_joint")] = 0.15;
  const Eigen::Quaterniond q_down(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  for (const char* side : {"r_", "l_"}) {
    const ArmIndex arm = FindArm(m, side);
    const double y = side[0] == 'r' ? -0.188 : 0.188, s = side[0] == 'r' ? 1.0 : -1.0;
    mj_kinematics(m, d);
    const IkSolution ik = SolveIk(m, d, arm, Eigen::Vector3d(0.65, y, 0.755), q_down,
                                  {{0.0, 0.3, -1.57 * s, -1.5, 1.57 * s, -0.5, 0.0}});
    ASSERT_LT(ik.position_error, 1e-4) << side;
    SetArm(d, arm, ik.q);
    d->qpos[arm.l_finger_qpos] = d->qpos[arm.r_finger_qpos] = 0.045;
    d->ctrl[arm.gripper] = 0.0;
  }
  const std::vector<int> dofs = GravityCompensatedDofs(m);
  int max_contacts = 0, max_rows = 0;
  for (int i = 0; i < 500; ++i) {
    StepCompensated(m, d, dofs);
    max_contacts = std::max(max_contacts, d->ncon);
    max_rows = std::max(max_rows, d->nefc);
  }
  const int held_gap_ok = [&] {
    int ok = 0;
    for (const char* side : {"r_", "l_"}) {
      const ArmIndex arm = FindArm(m, side);
      ok += std::abs(d->qpos[arm.l_finger_qpos] + d->qpos[arm.r_finger_qpos] - 0.05) < 1e-3;
    }
    return ok;
  }();
  EXPECT_EQ(held_gap_ok, 2) << "both grippers must be closed on their blocks";
  EXPECT_LT(2 * max_contacts, m->nconmax);
  EXPECT_LT(2 * max_rows, m->njmax);
  EXPECT_FALSE(core::DescribeDataWarnings(d).has_value());
  std::printf(
      "[ measured ] busy table (26 objects, both hands closed): max %d contacts of %d, %d rows of %d\n",
      max_contacts, m->nconmax, max_rows, m->njmax);
}

}  // namespace
}  // namespace roboflow::model_test

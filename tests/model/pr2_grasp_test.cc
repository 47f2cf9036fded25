// Grasps held by contact friction only: the right gripper closes on an object
// resting on a table, the arm lifts it 0.2 m with its position servos (and
// the gravity-compensated step), and holds it for 5 s. No weld, no equality
// on the object: if the pads' friction does not hold, the object slips or
// falls and the test fails.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include <fmt/format.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pr2_test_util.h"
#include "roboflow/core/mujoco.h"

namespace roboflow::model_test {
namespace {

constexpr double kTableTop = 0.725;
constexpr double kTorsoLift = 0.15;
constexpr double kObjectX = 0.65;
constexpr double kObjectY = -0.188;  // in front of the right shoulder

struct GraspCase {
  std::string name;
  std::string object_xml;  // a body named "object" resting on the table
  double width;            // across the fingers, m
  double grasp_height;     // tool frame above the table top, m
  bool top_grasp;          // tool x pointing down (else horizontal, forward)
  double table_edge_x;     // near edge of the table: the forearm must clear it
};

std::string Table(double edge_x) {
  return fmt::format(
      R"(<geom name="table" type="box" size="0.3 0.5 {0}" pos="{1} {2} {0}" rgba="0.6 0.45 0.3 1"/>)",
      kTableTop / 2, edge_x + 0.3, kObjectY);
}

// A paper-cup-like container: 16 thin wall boxes around a disk bottom.
std::string CupXml(double radius, double height, double mass) {
  constexpr int kSegments = 16;
  constexpr double kWall = 0.0015;  // half thickness
  const int geoms = kSegments + 1;
  std::string xml =
      fmt::format(R"(<body name="object" pos="{} {} {}"><freejoint/>)", kObjectX, kObjectY, kTableTop);
  const double half_length = radius * std::tan(M_PI / kSegments) + 0.0005;
  for (int i = 0; i < kSegments; ++i) {
    const double angle = 2.0 * M_PI * i / kSegments;
    const double r = radius - kWall;
    xml += fmt::format(
        R"(<geom type="box" size="{} {} {}" pos="{} {} {}" euler="0 0 {}" mass="{}" rgba="0.95 0.95 0.9 1"/>)",
        kWall, half_length, height / 2, r * std::cos(angle), r * std::sin(angle), height / 2, angle,
        mass / geoms);
  }
  xml += fmt::format(
      R"(<geom type="cylinder" size="{} 0.0015" pos="0 0 0.0015" mass="{}" rgba="0.95 0.95 0.9 1"/>)",
      radius - 2 * kWall, mass / geoms);
  return xml + "</body>";
}

GraspCase Block() {
  return {
      "block_5cm_80g",
      fmt::format(R"(<body name="object" pos="{} {} {}"><freejoint/>)"
                  R"(<geom type="box" size="0.025 0.025 0.025" mass="0.08" rgba="0.9 0.1 0.1 1"/></body>)",
                  kObjectX, kObjectY, kTableTop + 0.025),
      0.05,
      0.03,
      true,
      0.45};
}

GraspCase Cup() { return {"paper_cup_r4cm_20g", CupXml(0.04, 0.10, 0.02), 0.08, 0.065, false, 0.60}; }

GraspCase Bottle() {
  return {"bottle_r33mm_h22cm_500g",
          fmt::format(R"(<body name="object" pos="{} {} {}"><freejoint/>)"
                      R"(<geom type="cylinder" size="0.033 0.11" mass="0.5" rgba="0.1 0.6 0.2 1"/></body>)",
                      kObjectX, kObjectY, kTableTop + 0.11),
          0.066,
          0.125,
          false,
          0.60};
}

// Names the case in test output instead of dumping its bytes.
void PrintTo(const GraspCase& c, std::ostream* os) { *os << c.name; }

class Pr2GraspTest : public ::testing::TestWithParam<GraspCase> {};

// p_TO: the object's position in the tool frame.
Eigen::Vector3d ObjectInTool(const mjData* data, int object, int tool_site) {
  const Eigen::Vector3d p_WO = Eigen::Map<const Eigen::Vector3d>(data->xpos + 3 * object);
  return SiteRotation(data, tool_site).transpose() * (p_WO - SitePosition(data, tool_site));
}

TEST_P(Pr2GraspTest, LiftsAndHoldsByFrictionOnly) {
  const GraspCase& c = GetParam();
  core::ModelPtr model = LoadPr2SceneWith(Table(c.table_edge_x) + c.object_xml);
  core::DataPtr data = core::MakeData(model.get());
  const mjModel* m = model.get();
  mjData* d = data.get();
  const ArmIndex right = FindArm(m, "r_");
  const ArmIndex left = FindArm(m, "l_");
  const std::vector<int> compensated = GravityCompensatedDofs(m);
  const int object = mj_name2id(m, mjOBJ_BODY, "object");
  const int torso = mj_name2id(m, mjOBJ_JOINT, "torso_lift_joint");
  ASSERT_GE(object, 0);

  d->qpos[m->jnt_qposadr[torso]] = kTorsoLift;
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "torso_lift_joint")] = kTorsoLift;
  SetArm(d, left, kLeftUntucked);
  d->ctrl[left.gripper] = 0.0;
  d->qpos[right.l_finger_qpos] = d->qpos[right.r_finger_qpos] = 0.045;
  d->ctrl[right.gripper] = 0.09;

  // Tool frame on the object's vertical axis; top grasps point x down, side
  // grasps keep the hand level and pointing forward. Fingers close along y.
  const Eigen::Vector3d p_grasp(kObjectX, kObjectY, kTableTop + c.grasp_height);
  const Eigen::Quaterniond q_grasp =
      c.top_grasp ? Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))
                  : Eigen::Quaterniond::Identity();
  const std::vector<ArmQ> seeds = {{0.0, 0.3, -1.57, -1.5, 1.57, -0.5, 0.0},
                                   {-0.3, 0.5, -1.57, -1.2, 1.57, -0.8, 0.0}};
  mj_kinematics(m, d);
  const IkSolution grasp = SolveIk(m, d, right, p_grasp, q_grasp, seeds);
  ASSERT_LT(grasp.position_error, 1e-4);
  ASSERT_LT(grasp.rotation_error, 1e-3);
  SetArm(d, right, grasp.q);
  mj_forward(m, d);
  const IkSolution lift = SolveIk(m, d, right, p_grasp + Eigen::Vector3d(0, 0, 0.2), q_grasp, {grasp.q});
  ASSERT_LT(lift.position_error, 1e-4);
  ASSERT_LT(lift.rotation_error, 1e-3);
  // The open hand is around the object without touching it or the table.
  auto geom_name = [&](int geom) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
    return std::string(name ? name : mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]));
  };
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    const bool robot1 = m->body_rootid[m->geom_bodyid[contact.geom1]] != m->body_rootid[object] &&
                        m->geom_bodyid[contact.geom1] != 0;
    const bool robot2 = m->body_rootid[m->geom_bodyid[contact.geom2]] != m->body_rootid[object] &&
                        m->geom_bodyid[contact.geom2] != 0;
    EXPECT_FALSE(robot1 || robot2) << "robot touches the scene before the grasp: " << geom_name(contact.geom1)
                                   << " / " << geom_name(contact.geom2);
  }

  auto run = [&](double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / m->opt.timestep));
    for (int i = 0; i < steps; ++i) StepCompensated(m, d, compensated);
  };
  run(0.2);
  d->ctrl[right.gripper] = 0.0;  // close: squeeze with the full force
  run(0.6);
  const double gap = d->qpos[right.l_finger_qpos] + d->qpos[right.r_finger_qpos];
  EXPECT_NEAR(gap, c.width, 1e-3) << "the fingers must stop on the object";
  EXPECT_NEAR(std::abs(d->actuator_force[right.gripper]), 40.0, 1e-6)
      << "closed on the object at the force limit";
  const Eigen::Vector3d p_TO_closed = ObjectInTool(d, object, right.tool_site);
  const double z_closed = d->xpos[3 * object + 2];

  // Lift 0.2 m in 1 s (0.2 m/s, the actions' tool speed), smooth joint-space
  // interpolation of the servo targets.
  const int lift_steps = 500;
  for (int i = 1; i <= lift_steps; ++i) {
    const double s = static_cast<double>(i) / lift_steps;
    const double blend = s * s * (3.0 - 2.0 * s);
    for (size_t j = 0; j < 7; ++j) d->ctrl[right.actuator[j]] = grasp.q[j] + blend * (lift.q[j] - grasp.q[j]);
    StepCompensated(m, d, compensated);
  }
  run(0.3);
  const Eigen::Vector3d p_TO_lifted = ObjectInTool(d, object, right.tool_site);
  EXPECT_NEAR(d->xpos[3 * object + 2] - z_closed, 0.2, 0.005) << "the object must come up with the hand";

  run(5.0);
  const Eigen::Vector3d p_TO_held = ObjectInTool(d, object, right.tool_site);
  const double slip_total_mm = 1000.0 * (p_TO_held - p_TO_closed).norm();
  const double slip_hold_mm = 1000.0 * (p_TO_held - p_TO_lifted).norm();
  EXPECT_LT(slip_total_mm, 2.0);
  EXPECT_LT(slip_hold_mm, 2.0);
  EXPECT_NEAR(d->xpos[3 * object + 2] - z_closed, 0.2, 0.005);
  EXPECT_FALSE(core::DescribeDataWarnings(d).has_value()) << *core::DescribeDataWarnings(d);
  RecordProperty("slip_lift_and_hold_mm", fmt::format("{:.4f}", slip_total_mm));
  RecordProperty("slip_hold_5s_mm", fmt::format("{:.4f}", slip_hold_mm));
  std::printf("[ measured ] %s: slip over lift + 5 s hold %.4f mm, during the 5 s hold %.4f mm\n",
              c.name.c_str(), slip_total_mm, slip_hold_mm);
}

INSTANTIATE_TEST_SUITE_P(Objects, Pr2GraspTest, ::testing::Values(Block(), Cup(), Bottle()),
                         [](const ::testing::TestParamInfo<GraspCase>& info) { return info.param.name; });

}  // namespace
}  // namespace roboflow::model_test

// The trace details the procedures write: rounding, poses, perceived
// objects, IK, motion and grasp reports.

#include "roboflow/procedures/trace_json.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace roboflow::procedures {
namespace {

using nlohmann::json;

TEST(Round, RoundsToTheDigitsAndNeverGivesNegativeZero) {
  EXPECT_EQ(Round(0.1234567), 0.123457);
  EXPECT_EQ(Round(0.1234567, 3), 0.123);
  EXPECT_EQ(Round(-2.5e-7), 0.0);
  EXPECT_FALSE(std::signbit(Round(-2.5e-7)));
  EXPECT_EQ(json(Round(-0.00001, 4)).dump(), "0.0");
  EXPECT_TRUE(std::isnan(Round(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(Round(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
}

TEST(PoseJson, NormalisesTheQuaternionAndRounds) {
  control::Pose pose;
  pose.p = Eigen::Vector3d(0.12345678, -1.0, 2.0000004);
  pose.q = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);  // not unit length
  EXPECT_EQ(PoseJson(pose),
            json::parse(R"({"position": [0.123457, -1.0, 2.0], "orientation": [1.0, 0.0, 0.0, 0.0]})"));
}

TEST(ObjectsJson, ListsEachObjectInTheBaseFrame) {
  perception::PerceivedObject block;
  block.dims = {0.05012, 0.05034, 0.04987};
  block.X_BL.translate(Eigen::Vector3d(0.61234, -0.1, 0.76));
  block.X_BL.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  block.mean_rgb = {0.8123, 0.1, 0.1};
  block.pixel_count = 420;
  block.occluded = true;
  block.support = 1;
  block.support_height = 0.53214;
  const json objects = ObjectsJson({block});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0], json::parse(R"({"index": 0, "dims": [0.0501, 0.0503, 0.0499],
      "position": [0.6123, -0.1, 0.76], "yaw": 0.5, "symmetric": false, "complete": false,
      "on_support": true, "support": 1, "support_height": 0.5321, "color": [0.812, 0.1, 0.1],
      "pixels": 420})"));
}

TEST(MarkersJson, ListsIdPositionAndDistance) {
  perception::PerceivedMarker marker;
  marker.corners_px.fill(Eigen::Vector2d::Zero());  // Eigen leaves them unset
  marker.id = 7;
  marker.X_BM.translate(Eigen::Vector3d(1.0, 0.25, 0.5));
  marker.distance = 1.23456;
  EXPECT_EQ(MarkersJson({marker}),
            json::parse(R"([{"index": 0, "id": 7, "position": [1.0, 0.25, 0.5], "distance": 1.2346}])"));
}

TEST(IkJson, SaysWhetherTheTargetIsReachableAndHowCloseIkCame) {
  control::IkResult ik;
  ik.success = false;
  ik.position_error = 0.0512345678;
  ik.orientation_error = 0.18;
  ik.within_limits = true;
  ik.attempts = 8;
  ik.iterations = 800;
  ik.joints = {0.123456, 0, 0, -1, 0, -0.5, 0};
  EXPECT_EQ(IkJson(ik), json::parse(R"({"reachable": false, "position_error": 0.051235,
      "orientation_error": 0.18, "within_limits": true, "attempts": 8, "iterations": 800,
      "joints": [0.12346, 0.0, 0.0, -1.0, 0.0, -0.5, 0.0]})"));
}

TEST(MotionJson, NamesTheOutcomeTheWorstJointAndTheContacts) {
  control::MotionReport report;
  report.outcome = control::MotionOutcome::kObstructed;
  report.cause = control::ObstructionCause::kContact;
  report.requested_duration = 0.5;
  report.planned_duration = 0.61234;
  report.time_taken = 1.6;
  report.worst_joint_name = "r_elbow_flex_joint";
  report.worst_error = 0.123456;
  report.tool_position_error = 0.0612345;
  report.tool_orientation_error = 0.012;
  report.contacts = {{"r_forearm_link", "table_1", 35.1234}};
  EXPECT_EQ(MotionJson(report), json::parse(R"({"outcome": "obstructed", "cause": "contact",
      "requested_duration": 0.5, "planned_duration": 0.6123, "time_taken": 1.6,
      "worst_joint": "r_elbow_flex_joint", "worst_error": 0.12346, "tool_position_error": 0.06123,
      "tool_orientation_error": 0.012,
      "contacts": [{"link": "r_forearm_link", "other": "table_1", "force": 35.12}]})"));
  EXPECT_EQ(control::DescribeObstruction(report), "r_forearm_link touches table_1 (35.1 N)");
  report.outcome = control::MotionOutcome::kReached;
  report.cause = control::ObstructionCause::kNone;
  report.contacts.clear();
  EXPECT_EQ(MotionJson(report)["outcome"], "reached");
  EXPECT_FALSE(MotionJson(report).contains("cause"));
}

TEST(GraspJson, SaysWhetherTheFingersHoldSomething) {
  control::GraspReport grasp;
  grasp.outcome = control::GraspOutcome::kObject;
  grasp.gap = 0.0491234;
  grasp.stopped_early = true;
  grasp.contacts.touching = {true, false};
  grasp.time_taken = 0.81234;
  EXPECT_EQ(GraspJson(grasp), json::parse(R"({"outcome": "object", "gap": 0.04912, "stopped_early": true,
      "pads_touching": [true, false], "time_taken": 0.8123, "timed_out": false})"));
  grasp.outcome = control::GraspOutcome::kEmpty;
  EXPECT_EQ(GraspJson(grasp)["outcome"], "empty");
}

}  // namespace
}  // namespace roboflow::procedures

#include "roboflow/control/arm_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pr2_fixture.h"
#include "roboflow/control/arm_motion.h"

namespace roboflow::control {
namespace {

// The right arm held out straight and level (shoulder height), swept by the
// shoulder pan from `kSweepStart` to `kSweepGoal`. Halfway, the forearm
// capsule passes over a post standing `kPostRadius` from the pan axis: only
// that capsule is ever over the post (the upper arm and elbow end nearer the
// axis, the hand beyond it).
constexpr ArmJoints kSweepStart = {-1.0, 0.0, 0.0, 0.0, 0.0, -0.1, 0.0};
constexpr ArmJoints kSweepGoal = {-0.1, 0.0, 0.0, 0.0, 0.0, -0.1, 0.0};
constexpr double kPostRadius = 0.71;  // m from the pan axis, under the forearm capsule
constexpr double kPostHalfWidth = 0.01;

class ArmPlannerTest : public fixtures::Pr2Test {
 protected:
  // The scene with a post whose top is `top` (world z), and the arm at the
  // sweep's start.
  void SetUpWithPost(double top) {
    std::string post;
    if (top > 0.0) {
      post = "<body name=\"post\" pos=\"" + std::to_string(post_xy_.x()) + " " +
             std::to_string(post_xy_.y()) + " " + std::to_string(0.5 * top) +
             "\"><geom name=\"post_geom\" type=\"box\" size=\"" + std::to_string(kPostHalfWidth) + " " +
             std::to_string(kPostHalfWidth) + " " + std::to_string(0.5 * top) + "\"/></body>";
    }
    SetUpScene(post, 0.1);
    SetArm(kSweepStart);
    HoldCurrentPosture(model_.get(), data_.get(), robot_);
    planner_ = std::make_unique<ArmPlanner>(model_.get(), robot_.arm(Arm::kRight));
  }

  void SetArm(const ArmJoints& q) {
    const ArmLayout& right = robot_.arm(Arm::kRight);
    for (size_t i = 0; i < kArmDofs; ++i) data_->qpos[right.joints[i].qpos] = q[i];
    mj_forward(model_.get(), data_.get());
  }

  // Where the post goes and the lowest point of the forearm capsule over it,
  // from the arm's geometry halfway through the sweep (no post yet).
  void MeasureSweep() {
    SetUpScene("", 0.1);
    ArmJoints mid = kSweepStart;
    mid[0] = 0.5 * (kSweepStart[0] + kSweepGoal[0]);
    SetArm(mid);
    const int pan_body = mj_name2id(model_.get(), mjOBJ_BODY, "r_shoulder_pan_link");
    const Eigen::Map<const Eigen::Vector3d> p_pan(data_->xpos + 3 * pan_body);
    post_xy_ = p_pan.head<2>() + kPostRadius * Eigen::Vector2d(std::cos(mid[0]), std::sin(mid[0]));
    const int forearm = mj_name2id(model_.get(), mjOBJ_GEOM, "r_forearm");
    ASSERT_GE(forearm, 0);
    // The capsule's axis is level (its z axis component is ~0): its lowest
    // point anywhere along it is the axis height minus its radius.
    ASSERT_NEAR(data_->geom_xmat[9 * forearm + 8], 0.0, 1e-6) << "the capsule's axis (local z) must be level";
    forearm_bottom_ = data_->geom_xpos[3 * forearm + 2] - model_->geom_size[3 * forearm];
  }

  // Ground truth, independent of the planner: MuJoCo's own collision on the
  // unmodified model (no margins) at `q`; true when a robot geom touches the post.
  bool TouchesPost(const ArmJoints& q) {
    if (!probe_ || probe_model_ != model_.get()) {
      probe_ = core::MakeData(model_.get());
      probe_model_ = model_.get();
    }
    mju_copy(probe_->qpos, data_->qpos, model_->nq);
    const ArmLayout& right = robot_.arm(Arm::kRight);
    for (size_t i = 0; i < kArmDofs; ++i) probe_->qpos[right.joints[i].qpos] = q[i];
    mj_kinematics(model_.get(), probe_.get());
    mj_collision(model_.get(), probe_.get());
    return PostContacts(probe_.get()) > 0;
  }
  core::DataPtr probe_;
  const mjModel* probe_model_ = nullptr;

  int PostContacts(const mjData* d) const {
    const int post = mj_name2id(model_.get(), mjOBJ_BODY, "post");
    int n = 0;
    for (int c = 0; c < d->ncon; ++c) {
      const int b1 = model_->geom_bodyid[d->contact[c].geom1], b2 = model_->geom_bodyid[d->contact[c].geom2];
      if ((b1 == post || b2 == post) && d->contact[c].dist < 0.0) ++n;
    }
    return n;
  }

  Eigen::Vector2d post_xy_ = Eigen::Vector2d::Zero();
  double forearm_bottom_ = 0.0;
  std::unique_ptr<ArmPlanner> planner_;
};

TEST_F(ArmPlannerTest, AStraightPathThroughAnEdgeCollidesAndOneThreeCentimetresAboveItIsFree) {
  MeasureSweep();
  // The post's top 5 mm into the forearm's sweep: detected, named, halfway.
  SetUpWithPost(forearm_bottom_ + 0.005);
  const std::array<ArmJoints, 2> path = {kSweepStart, kSweepGoal};
  double at = -1.0;
  const std::optional<ArmCollision> hit = planner_->CheckPath(data_.get(), path, &at);
  // The first configuration along the path that breaks the clearance.
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->link, "r_forearm_link");
  EXPECT_EQ(hit->other, "post");
  EXPECT_LT(hit->distance, PlannerOptions{}.link_clearance);
  EXPECT_GT(at, 0.2);
  EXPECT_LT(at, 0.5);
  EXPECT_THAT(DescribeCollision(*hit), ::testing::StartsWith("r_forearm_link is 0.0"));
  // Halfway, the forearm is 5 mm into the post; ground truth agrees.
  ArmJoints mid = kSweepStart;
  mid[0] = 0.5 * (kSweepStart[0] + kSweepGoal[0]);
  const std::optional<ArmCollision> deepest = planner_->CollisionAt(data_.get(), mid);
  ASSERT_TRUE(deepest.has_value());
  EXPECT_NEAR(deepest->distance, -0.005, 0.001);
  EXPECT_THAT(DescribeCollision(*deepest), ::testing::StartsWith("r_forearm_link penetrates post by 0.00"));
  EXPECT_TRUE(TouchesPost(mid));

  // 1 cm below the forearm: no contact, but inside the 1.5 cm clearance.
  SetUpWithPost(forearm_bottom_ - 0.01);
  const std::optional<ArmCollision> close = planner_->CheckPath(data_.get(), path);
  ASSERT_TRUE(close.has_value());
  EXPECT_EQ(close->other, "post");
  const std::optional<ArmCollision> closest = planner_->CollisionAt(data_.get(), mid);
  ASSERT_TRUE(closest.has_value());
  EXPECT_NEAR(closest->distance, 0.01, 0.001);
  EXPECT_FALSE(TouchesPost(mid));

  // Near miss: the forearm passes 3 cm above the post's top. Allowed, and
  // the plan is the straight segment itself.
  SetUpWithPost(forearm_bottom_ - 0.03);
  EXPECT_FALSE(planner_->CheckPath(data_.get(), path).has_value());
  const ArmPlan plan = planner_->Plan(data_.get(), kSweepStart, kSweepGoal);
  EXPECT_EQ(plan.status, PlanStatus::kStraight);
  ASSERT_EQ(plan.waypoints.size(), 2u);
  EXPECT_EQ(plan.waypoints.back(), kSweepGoal);
  EXPECT_EQ(plan.iterations, 0);
}

TEST_F(ArmPlannerTest, PlansAroundAPostAndTheArmDrivesThePathWithoutTouchingIt) {
  MeasureSweep();
  // A post reaching 10 cm above the arm: the sweep must go around it.
  SetUpWithPost(forearm_bottom_ + 0.22);
  const ArmPlan plan = planner_->Plan(data_.get(), kSweepStart, kSweepGoal);
  std::printf("plan: %s, %zu waypoints (%zu raw), %d iterations, %d configurations checked\n",
              std::string(PlanStatusName(plan.status)).c_str(), plan.waypoints.size(), plan.raw_waypoints,
              plan.iterations, plan.checked_configurations);
  ASSERT_EQ(plan.status, PlanStatus::kPlanned);
  ASSERT_TRUE(plan.collision.has_value());
  EXPECT_EQ(plan.collision->other, "post");
  ASSERT_GE(plan.waypoints.size(), 3u);
  EXPECT_EQ(plan.waypoints.front(), kSweepStart);
  EXPECT_EQ(plan.waypoints.back(), kSweepGoal);
  const ArmLayout& right = robot_.arm(Arm::kRight);
  for (const ArmJoints& q : plan.waypoints) {
    for (size_t i = 0; i < kArmDofs; ++i) {
      if (right.joints[i].limited) {
        EXPECT_TRUE(right.joints[i].Within(q[i], 1e-9)) << i << ": " << q[i];
      }
    }
  }
  // Ground truth at every configuration the arm is commanded through,
  // every 0.005 rad.
  for (size_t k = 0; k + 1 < plan.waypoints.size(); ++k) {
    const ArmJoints& a = plan.waypoints[k];
    const ArmJoints& b = plan.waypoints[k + 1];
    double largest = 0.0;
    for (size_t i = 0; i < kArmDofs; ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
    const int samples = std::max(1, static_cast<int>(std::ceil(largest / 0.005)));
    for (int s = 0; s <= samples; ++s) {
      ArmJoints q{};
      for (size_t i = 0; i < kArmDofs; ++i) q[i] = a[i] + (b[i] - a[i]) * s / samples;
      ASSERT_FALSE(TouchesPost(q)) << "segment " << k << " sample " << s;
    }
  }
  // Driven in the simulation: reached, and no step had a contact with the post.
  ArmController arm(model_.get(), right);
  stepper_->AddController(&arm);
  arm.Hold(data_.get());
  std::vector<ArmJoints> via(plan.waypoints.begin() + 1, plan.waypoints.end());
  const double planned = arm.MoveAlong(data_.get(), via, 1.0);
  int touching_steps = 0;
  const RunResult run = stepper_->RunUntil(
      [&] {
        if (PostContacts(data_.get()) > 0) ++touching_steps;
        return !arm.moving();
      },
      planned + 2.0);
  ASSERT_EQ(run.outcome, RunOutcome::kConditionMet);
  ASSERT_TRUE(arm.report().has_value());
  EXPECT_EQ(arm.report()->outcome, MotionOutcome::kReached) << DescribeObstruction(*arm.report());
  EXPECT_EQ(touching_steps, 0);
  EXPECT_GE(planned, 1.0);

  // The straight sweep, driven anyway, is stopped by the post (the
  // runtime check the plan relies on for what it does not know).
  SetUpWithPost(forearm_bottom_ + 0.22);
  ArmController straight(model_.get(), right);
  stepper_->AddController(&straight);
  straight.Hold(data_.get());
  const double straight_planned = straight.MoveTo(data_.get(), kSweepGoal, 1.0);
  stepper_->RunUntil([&] { return !straight.moving(); }, straight_planned + 2.0);
  ASSERT_TRUE(straight.report().has_value());
  EXPECT_EQ(straight.report()->outcome, MotionOutcome::kObstructed);
}

TEST_F(ArmPlannerTest, TheSameProblemPlannedTwiceGivesTheSamePath) {
  MeasureSweep();
  SetUpWithPost(forearm_bottom_ + 0.22);
  const ArmPlan first = planner_->Plan(data_.get(), kSweepStart, kSweepGoal);
  ASSERT_EQ(first.status, PlanStatus::kPlanned);
  // Once more with the same planner, then with a new one (a new OMPL
  // planner, sampler and space each time either way).
  const ArmPlan second = planner_->Plan(data_.get(), kSweepStart, kSweepGoal);
  ArmPlanner other(model_.get(), robot_.arm(Arm::kRight));
  const ArmPlan third = other.Plan(data_.get(), kSweepStart, kSweepGoal);
  EXPECT_EQ(second.waypoints, first.waypoints);
  EXPECT_EQ(third.waypoints, first.waypoints);
  EXPECT_EQ(second.iterations, first.iterations);
  EXPECT_EQ(third.raw_waypoints, first.raw_waypoints);
  // Another seed is another, equally valid, path.
  PlannerOptions options;
  options.seed = 7;
  ArmPlanner reseeded(model_.get(), robot_.arm(Arm::kRight), options);
  const ArmPlan fourth = reseeded.Plan(data_.get(), kSweepStart, kSweepGoal);
  ASSERT_EQ(fourth.status, PlanStatus::kPlanned);
  EXPECT_NE(fourth.waypoints, first.waypoints);
}

TEST_F(ArmPlannerTest, AGoalInsideAnObstacleOrOutOfBudgetHasNoPath) {
  MeasureSweep();
  // The goal's forearm inside the post.
  SetUpWithPost(forearm_bottom_ + 0.22);
  ArmJoints into_post = kSweepStart;
  into_post[0] = 0.5 * (kSweepStart[0] + kSweepGoal[0]);
  const ArmPlan inside = planner_->Plan(data_.get(), kSweepStart, into_post);
  EXPECT_EQ(inside.status, PlanStatus::kGoalInCollision);
  EXPECT_FALSE(inside.found());
  ASSERT_TRUE(inside.collision.has_value());
  EXPECT_EQ(inside.collision->other, "post");
  EXPECT_EQ(inside.iterations, 0);
  // A free goal behind the post with a budget too small to get round it.
  PlannerOptions options;
  options.max_iterations = 2;
  ArmPlanner hurried(model_.get(), robot_.arm(Arm::kRight), options);
  const ArmPlan none = hurried.Plan(data_.get(), kSweepStart, kSweepGoal);
  EXPECT_EQ(none.status, PlanStatus::kNoPath);
  EXPECT_FALSE(none.found());
  EXPECT_EQ(none.iterations, 2);
  ASSERT_TRUE(none.collision.has_value());
  EXPECT_EQ(none.collision->other, "post");
  // A start already too close to something is not planned from.
  SetArm(into_post);
  const ArmPlan stuck = planner_->Plan(data_.get(), into_post, kSweepGoal);
  EXPECT_EQ(stuck.status, PlanStatus::kStartInCollision);
}

// A jointed part of the furniture (a drawer on its slide) is an obstacle
// for the links, but the hand may touch it: pushing and pulling it is what a
// hand does with it. Here a thin slab on a slide joint stands where the hand
// is halfway through the sweep, its top above the palm; the same slab welded
// to the world is an obstacle for the hand too.
TEST_F(ArmPlannerTest, TheHandMayTouchAJointedPartAndTheLinksMayNot) {
  SetUpScene("", 0.1);
  ArmJoints mid = kSweepStart;
  mid[0] = 0.5 * (kSweepStart[0] + kSweepGoal[0]);
  SetArm(mid);
  // Between the fingers, 10 cm out from the palm link's origin along the
  // arm (the forearm's capsule reaches into the wrist, not out there).
  const int palm = mj_name2id(model_.get(), mjOBJ_BODY, "r_gripper_palm_link");
  const int pan = mj_name2id(model_.get(), mjOBJ_BODY, "r_shoulder_pan_link");
  ASSERT_GE(palm, 0);
  const Eigen::Map<const Eigen::Vector3d> p_palm(data_->xpos + 3 * palm);
  const Eigen::Map<const Eigen::Vector3d> p_pan(data_->xpos + 3 * pan);
  Eigen::Vector3d out = p_palm - p_pan;
  out.z() = 0.0;
  const Eigen::Vector3d p_fingers = p_palm + 0.1 * out.normalized();
  const auto slab = [&](bool jointed) {
    return fmt::format(
        "<body name=\"slab\" pos=\"{} {} {}\">{}<geom name=\"slab_geom\" type=\"box\" size=\"0.005 0.01 "
        "0.03\"/></body>",
        p_fingers.x(), p_fingers.y(), p_fingers.z(),
        jointed ? "<joint type=\"slide\" axis=\"1 0 0\" range=\"0 0.3\"/>" : "");
  };
  for (bool jointed : {false, true}) {
    SetUpScene(slab(jointed), 0.1);
    SetArm(kSweepStart);
    HoldCurrentPosture(model_.get(), data_.get(), robot_);
    ArmPlanner planner(model_.get(), robot_.arm(Arm::kRight));
    const ArmPlan plan = planner.Plan(data_.get(), kSweepStart, mid);
    if (jointed) {
      EXPECT_TRUE(plan.found()) << (plan.collision ? DescribeCollision(*plan.collision) : "");
    } else {
      EXPECT_EQ(plan.status, PlanStatus::kGoalInCollision);
      ASSERT_TRUE(plan.collision.has_value());
      EXPECT_EQ(plan.collision->other, "slab");
      EXPECT_THAT(plan.collision->link, ::testing::StartsWith("r_gripper"));
    }
  }
  // The links keep their clearance to it: the jointed slab under the
  // forearm (as the post of the tests above) blocks the sweep's goal there.
  MeasureSweep();
  const std::string post = fmt::format(
      "<body name=\"slab\" pos=\"{} {} {}\"><joint type=\"slide\" axis=\"1 0 0\" range=\"0 0.3\"/><geom "
      "type=\"box\" size=\"{} {} {}\"/></body>",
      post_xy_.x(), post_xy_.y(), 0.5 * (forearm_bottom_ + 0.22), kPostHalfWidth, kPostHalfWidth,
      0.5 * (forearm_bottom_ + 0.22));
  SetUpScene(post, 0.1);
  SetArm(kSweepStart);
  HoldCurrentPosture(model_.get(), data_.get(), robot_);
  ArmPlanner planner(model_.get(), robot_.arm(Arm::kRight));
  const ArmPlan into = planner.Plan(data_.get(), kSweepStart, mid);
  EXPECT_EQ(into.status, PlanStatus::kGoalInCollision);
  ASSERT_TRUE(into.collision.has_value());
  EXPECT_EQ(into.collision->link, "r_forearm_link");
  // And a part the hand touches at the start is being pushed or pulled: it
  // moves with the hand, so it is left out of that plan, for every link.
  SetUpScene(slab(true), 0.1);
  SetArm(mid);
  HoldCurrentPosture(model_.get(), data_.get(), robot_);
  ArmPlanner handling(model_.get(), robot_.arm(Arm::kRight));
  const ArmPlan away = handling.Plan(data_.get(), mid, kSweepGoal);
  EXPECT_TRUE(away.found());
  EXPECT_EQ(away.ignored_obstacles, (std::vector<std::string>{"slab"}));
}

TEST(ArmPlannerOptions, BadOptionsAreRefused) {
  core::ModelPtr model = fixtures::LoadPr2Scene();
  const RobotLayout robot = ResolveRobot(model.get());
  PlannerOptions options;
  options.resolution = 0.0;
  EXPECT_THROW(ArmPlanner(model.get(), robot.arm(Arm::kRight), options), std::invalid_argument);
  options = PlannerOptions{};
  options.max_iterations = 0;
  EXPECT_THROW(ArmPlanner(model.get(), robot.arm(Arm::kRight), options), std::invalid_argument);
}

}  // namespace
}  // namespace roboflow::control

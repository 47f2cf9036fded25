#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "roboflow/actions/action.h"

namespace roboflow::actions {
namespace {

void ExpectEqual(const Action& a, const Action& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.arm, b.arm);
  EXPECT_EQ(a.similarity, b.similarity);
  EXPECT_EQ(a.verify, b.verify);
  ASSERT_EQ(a.effect.has_value(), b.effect.has_value());
  if (a.effect) {
    EXPECT_EQ(a.effect->object, b.effect->object);
    EXPECT_EQ(a.effect->object_marker, b.effect->object_marker);
    EXPECT_EQ(a.effect->relative_to, b.effect->relative_to);
    EXPECT_EQ(a.effect->position, b.effect->position);
  }
  ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
  for (size_t i = 0; i < a.landmarks.size(); ++i) {
    EXPECT_EQ(a.landmarks[i].name, b.landmarks[i].name);
    EXPECT_EQ(a.landmarks[i].dims, b.landmarks[i].dims);
    EXPECT_EQ(a.landmarks[i].marker, b.landmarks[i].marker);
  }
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].frame, b.steps[i].frame);
    EXPECT_EQ(a.steps[i].position, b.steps[i].position);
    EXPECT_EQ(a.steps[i].orientation, b.steps[i].orientation);
    EXPECT_EQ(a.steps[i].gripper, b.steps[i].gripper);
    EXPECT_EQ(a.steps[i].joints, b.steps[i].joints);
    EXPECT_EQ(a.steps[i].grasp, b.steps[i].grasp);
    EXPECT_EQ(a.steps[i].arm, b.steps[i].arm);
    EXPECT_EQ(a.steps[i].arm_given, b.steps[i].arm_given);
  }
}

// Random actions with awkward numbers (tiny, negative, exponents) write text
// that loads back to the same action, bit for bit.
TEST(ActionWriter, RandomActionsRoundTripExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-2.0, 2.0);
  std::uniform_int_distribution<int> coin(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Action action;
    action.name = "act_" + std::to_string(trial);
    action.arm = coin(rng) ? Arm::kRight : Arm::kLeft;
    action.similarity = std::abs(any(rng)) * 1e-3 + 1e-9;
    const int landmarks = trial % 3;
    for (int i = 0; i < landmarks; ++i) {
      Landmark landmark;
      landmark.name = "l" + std::to_string(i);
      if (coin(rng)) {
        landmark.marker = i + 3;
      } else {
        const double a = std::abs(any(rng)) + 1e-7, b = std::abs(any(rng)) + 1e-7;
        landmark.dims =
            std::array<double, 3>{std::min(a, b), std::max(a, b), std::abs(any(rng)) * 1e-6 + 1e-9};
      }
      action.landmarks.push_back(landmark);
    }
    for (int i = 0; i < 1 + trial % 4; ++i) {
      Step step;
      step.frame = landmarks > 0 && coin(rng) ? "l" + std::to_string(i % landmarks) : "base";
      step.position = {any(rng), any(rng) * 1e-7, 0.0};
      double q[4] = {any(rng), any(rng), any(rng), any(rng)};
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      for (int k = 0; k < 4; ++k) step.orientation[k] = q[k] / norm;
      step.gripper = coin(rng) ? Gripper::kOpen : Gripper::kClosed;
      if (step.gripper == Gripper::kClosed && coin(rng))
        step.grasp = coin(rng) ? Grasp::kObject : Grasp::kNone;
      if (coin(rng))
        step.joints = std::array<double, 7>{any(rng), any(rng), any(rng), any(rng), any(rng), any(rng), -0.0};
      step.arm_given = coin(rng) == 1;
      step.arm = step.arm_given ? (coin(rng) ? Arm::kLeft : Arm::kRight) : action.arm;
      action.steps.push_back(step);
    }
    // An effect moves a landmark (l0) relative to another (l1) or to its own
    // start, or a marker that is no landmark relative to l1.
    if (landmarks == 2 && coin(rng)) {
      Effect effect;
      const int kind = static_cast<int>(rng() % 3);
      effect.object = kind == 2 ? "" : "l0";
      if (kind == 2) effect.object_marker = static_cast<int>(rng() % 50);
      effect.relative_to = kind == 1 ? "l0" : "l1";
      effect.position = {any(rng), any(rng) * 1e-5, any(rng)};
      action.effect = effect;
      action.verify = coin(rng) == 1;
    }
    const std::string text = WriteActionYaml(action);
    ActionLoadResult loaded = ParseAction(text, action.name + ".action.yaml");
    ASSERT_TRUE(loaded.action.has_value()) << text << loaded.diagnostics.FormatAll();
    // Re-normalising an already unit quaternion can move its last bit; the
    // written text is what counts, so compare against the loaded orientation
    // written again.
    for (size_t i = 0; i < action.steps.size(); ++i) {
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(loaded.action->steps[i].orientation[k], action.steps[i].orientation[k], 1e-15);
      action.steps[i].orientation = loaded.action->steps[i].orientation;
      if (action.steps[i].joints) (*action.steps[i].joints)[6] = 0.0;  // -0 is written as 0
    }
    ExpectEqual(*loaded.action, action);
    EXPECT_EQ(WriteActionYaml(*loaded.action), text);
  }
}

TEST(ActionWriter, WritesTheSpecLayout) {
  Action action;
  action.name = "block_to_box";
  action.landmarks.push_back({"block", std::array<double, 3>{0.05, 0.05, 0.05}, std::nullopt, {}});
  action.landmarks.push_back({"handle", std::nullopt, 7, {}});
  Step step;
  step.frame = "block";
  step.position = {0.0, 0.0, 0.15};
  step.orientation = {1.0, 0.0, 0.0, 0.0};
  step.joints = std::array<double, 7>{-0.4, 0.3, -1.2, -1.6, 0.0, -0.9, 0.0};
  action.steps.push_back(step);
  EXPECT_EQ(
      WriteActionYaml(action),
      "roboflow_action: 1\n"
      "name: block_to_box\n"
      "arm: right\n"
      "similarity: 0.075\n"
      "landmarks:\n"
      "  block: {dims: [0.05, 0.05, 0.05]}\n"
      "  handle: {marker: 7}\n"
      "steps:\n"
      "  - {frame: block, position: [0, 0, 0.15], orientation: [1, 0, 0, 0], gripper: open, joints: [-0.4, "
      "0.3, -1.2, -1.6, 0, -0.9, 0]}\n");
}

}  // namespace
}  // namespace roboflow::actions

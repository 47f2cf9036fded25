#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/actions/action.h"

namespace roboflow::actions {
namespace {

using ::testing::HasSubstr;

// The example of actions.md §1, as written there.
constexpr const char* kSpecExample = R"(roboflow_action: 1
name: block_to_box             # [a-z][a-z0-9_]*; the file is <name>.action.yaml
arm: right                     # right | left
similarity: 0.075              # max dissimilarity (m) for a landmark match; default 0.075
landmarks:                     # what the demonstration saw, by local name
  block: {dims: [0.05, 0.05, 0.05]}   # bounding box of the demo object, m, see §2
  box:   {dims: [0.22, 0.30, 0.12]}
  handle: {marker: 7}                 # a fiducial marker, matched by id
steps:
  - frame: block               # a landmark name, or "base" (robot base frame)
    position: [-0.12, 0.0, 0.03]        # tool-frame origin in that frame, m
    orientation: [1, 0, 0, 0]           # tool-frame orientation, quaternion w x y z
    gripper: open              # open | closed: the state after reaching the pose
    joints: [-0.4, 0.3, -1.2, -1.6, 0.0, -0.9, 0.0]   # demonstrated arm joints (7), used to seed IK; optional
  - {frame: block, position: [0, 0, 0.0], orientation: [1, 0, 0, 0], gripper: closed}
  - {frame: box, position: [0, 0, 0.20], orientation: [0.7071, 0, 0.7071, 0], gripper: closed}
  - {frame: box, position: [0, 0, 0.20], orientation: [0.7071, 0, 0.7071, 0], gripper: open}
  - {frame: base, arm: right, position: [0.4, -0.5, 0.9], orientation: [1, 0, 0, 0], gripper: open}
)";

ActionLoadResult Parse(const std::string& text, const std::string& file = "dir/block_to_box.action.yaml") {
  return ParseAction(text, file);
}

// Replaces the first occurrence of `from` in the spec example.
std::string Edit(const std::string& from, const std::string& to) {
  std::string text = kSpecExample;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ActionLoader, ReadsTheSpecExample) {
  ActionLoadResult result = Parse(kSpecExample);
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  // The marker landmark `handle` is no step's frame: a warning only.
  EXPECT_EQ(result.diagnostics.error_count(), 0);
  EXPECT_EQ(result.diagnostics.warning_count(), 1);
  const Action& action = *result.action;
  EXPECT_EQ(action.name, "block_to_box");
  EXPECT_EQ(action.arm, Arm::kRight);
  EXPECT_DOUBLE_EQ(action.similarity, 0.075);
  ASSERT_EQ(action.landmarks.size(), 3u);
  EXPECT_EQ(action.landmarks[1].name, "box");
  EXPECT_EQ(*action.landmarks[1].dims, (std::array<double, 3>{0.22, 0.30, 0.12}));
  EXPECT_EQ(*action.FindLandmark("handle")->marker, 7);
  EXPECT_EQ(action.FindLandmark("nothing"), nullptr);
  ASSERT_EQ(action.steps.size(), 5u);
  EXPECT_EQ(action.steps[0].frame, "block");
  EXPECT_EQ(action.steps[0].position, (std::array<double, 3>{-0.12, 0.0, 0.03}));
  ASSERT_TRUE(action.steps[0].joints.has_value());
  EXPECT_DOUBLE_EQ((*action.steps[0].joints)[3], -1.6);
  EXPECT_EQ(action.steps[1].gripper, Gripper::kClosed);
  EXPECT_FALSE(action.steps[1].joints.has_value());
  // 0.7071 is not quite unit: normalised.
  const auto& q = action.steps[2].orientation;
  EXPECT_NEAR(q[0] * q[0] + q[2] * q[2], 1.0, 1e-12);
  EXPECT_TRUE(action.steps[4].arm_given);
  EXPECT_EQ(action.steps[4].frame, "base");
  EXPECT_EQ(action.steps[4].location.line, 18);
}

TEST(ActionLoader, StepsInheritTheActionsArm) {
  ActionLoadResult result = Parse(Edit("arm: right ", "arm: left  "));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.action->steps[0].arm, Arm::kLeft);
  EXPECT_FALSE(result.action->steps[0].arm_given);
  EXPECT_EQ(result.action->steps[4].arm, Arm::kRight);  // named its own
}

TEST(ActionLoader, ReadsWhatADemonstratedCloseGrasped) {
  ActionLoadResult result = Parse(Edit("gripper: closed}", "gripper: closed, grasp: none}"));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.action->steps[1].grasp, Grasp::kNone);
  // Files without the key (written before it) leave it unset.
  EXPECT_FALSE(result.action->steps[2].grasp.has_value());
  result = Parse(Edit("gripper: closed}", "gripper: closed, grasp: object}"));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.action->steps[1].grasp, Grasp::kObject);
}

TEST(ActionLoader, ReadsVerifyAndTheEffect) {
  ActionLoadResult result = Parse(Edit("similarity: 0.075 ",
                                       "verify: true\neffect: {object: block, relative_to: box, position: "
                                       "[0.01, -0.02, -0.03]}\nsimilarity: 0.075 "));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_TRUE(result.action->verify);
  ASSERT_TRUE(result.action->effect);
  EXPECT_EQ(result.action->effect->object, "block");
  EXPECT_EQ(result.action->effect->relative_to, "box");
  EXPECT_EQ(result.action->effect->position, (std::array<double, 3>{0.01, -0.02, -0.03}));
  EXPECT_EQ(result.action->effect->location.line, 5);
  // Files without the keys (written before them) do not verify.
  result = Parse(kSpecExample);
  ASSERT_TRUE(result.action.has_value());
  EXPECT_FALSE(result.action->verify);
  EXPECT_FALSE(result.action->effect);
  // An effect alone is recorded knowledge, not a check.
  result = Parse(
      Edit("similarity: 0.075 ", "effect: {object: block, relative_to: handle, position: [0, 0, 0]}\n#"));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_FALSE(result.action->verify);
  EXPECT_EQ(result.action->effect->relative_to, "handle");
  // A push's effects: a marker landmark moved, relative to where it stood
  // when the action began (relative_to itself); a marker that is no
  // landmark (`{marker: ID}`, a drawer's front).
  result = Parse(
      Edit("similarity: 0.075 ", "effect: {object: handle, relative_to: handle, position: [0.15, 0, 0]}\n#"));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_TRUE(result.action->effect->relative_to_start());
  EXPECT_EQ(result.action->effect->ObjectLabel(), "handle");
  result = Parse(Edit("similarity: 0.075 ",
                      "effect: {object: {marker: 9}, relative_to: box, position: [0.1, 0, 0]}\n#"));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.action->effect->object_marker, 9);
  EXPECT_EQ(result.action->effect->object, "");
  EXPECT_FALSE(result.action->effect->relative_to_start());
  EXPECT_EQ(result.action->effect->ObjectLabel(), "marker 9");
}

TEST(ActionLoader, SimilarityDefaultsTo75Millimetres) {
  ActionLoadResult result = Parse(Edit("similarity: 0.075 ", "#"));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_DOUBLE_EQ(result.action->similarity, kDefaultSimilarity);
}

struct BadCase {
  const char* name;
  std::string text;
  const char* file;
  const char* expected;  // the full first diagnostic
};

class ActionLoaderRejects : public ::testing::TestWithParam<BadCase> {};

TEST_P(ActionLoaderRejects, WithALocatedMessage) {
  const BadCase& c = GetParam();
  ActionLoadResult result = ParseAction(c.text, c.file);
  EXPECT_FALSE(result.action.has_value());
  ASSERT_TRUE(result.diagnostics.has_errors());
  std::string first_error;
  for (const core::Diagnostic& d : result.diagnostics.diagnostics()) {
    if (d.severity == core::Severity::kError) {
      first_error = d.Format();
      break;
    }
  }
  EXPECT_EQ(first_error, c.expected) << result.diagnostics.FormatAll();
}

const std::string kFile = "a/block_to_box.action.yaml";

INSTANTIATE_TEST_SUITE_P(
    Cases, ActionLoaderRejects,
    ::testing::Values(
        BadCase{
            "LandmarkWithoutDims", Edit("block: {dims: [0.05, 0.05, 0.05]}", "block: {}"), kFile.c_str(),
            "a/block_to_box.action.yaml:6:3: error[action]: landmark 'block' needs dims: [a, b, height] (a "
            "perceived object's bounding box, m) or marker: ID (a fiducial)"},
        BadCase{"DimsAndMarker", Edit("handle: {marker: 7}", "handle: {marker: 7, dims: [1, 1, 1]}"),
                kFile.c_str(),
                "a/block_to_box.action.yaml:8:12: error[action]: landmark 'handle' has both dims and marker: "
                "it is "
                "either a perceived object (dims) or a fiducial (marker)"},
        BadCase{"NegativeDims", Edit("[0.22, 0.30, 0.12]", "[0.22, -0.30, 0.12]"), kFile.c_str(),
                "a/block_to_box.action.yaml:7:17: error[action]: dims of landmark 'box' must be positive "
                "sizes in m, "
                "not [0.22, -0.3, 0.12]"},
        BadCase{"MarkerIdOutOfDictionary", Edit("marker: 7", "marker: 50"), kFile.c_str(),
                "a/block_to_box.action.yaml:8:20: error[action]: marker id 50 of landmark 'handle' is not an "
                "ArUco "
                "DICT_4X4_50 id (0..49)"},
        BadCase{
            "FrameNamesNoLandmark", Edit("- {frame: box,", "- {frame: bin,"), kFile.c_str(),
            "a/block_to_box.action.yaml:16:13: error[action]: step 3: frame 'bin' is neither 'base' nor a "
            "landmark of this action (its landmarks: block, box, handle)"},
        BadCase{"NotAUnitQuaternion", Edit("orientation: [1, 0, 0, 0]", "orientation: [0.5, 0, 0, 0]"),
                kFile.c_str(),
                "a/block_to_box.action.yaml:12:18: error[action]: orientation must be a unit quaternion [w, "
                "x, y, "
                "z]; its norm is 0.5"},
        BadCase{"ZeroQuaternion", Edit("orientation: [1, 0, 0, 0]", "orientation: [0, 0, 0, 0]"),
                kFile.c_str(),
                "a/block_to_box.action.yaml:12:18: error[action]: orientation must be a unit quaternion [w, "
                "x, y, "
                "z]; its norm is 0"},
        BadCase{"SixJoints",
                Edit("[-0.4, 0.3, -1.2, -1.6, 0.0, -0.9, 0.0]", "[-0.4, 0.3, -1.2, -1.6, 0.0, -0.9]"),
                kFile.c_str(),
                "a/block_to_box.action.yaml:14:13: error[action]: joints (the 7 arm joints, shoulder out) "
                "must be a "
                "list of 7 numbers, not a sequence"},
        BadCase{
            "GripperState", Edit("gripper: closed}", "gripper: shut}"), kFile.c_str(),
            "a/block_to_box.action.yaml:15:79: error[action]: gripper must be open or closed, not 'shut'"},
        BadCase{"GraspValue", Edit("gripper: closed}", "gripper: closed, grasp: maybe}"), kFile.c_str(),
                "a/block_to_box.action.yaml:15:94: error[action]: grasp must be object or none, not 'maybe'"},
        BadCase{"GraspOnAnOpenStep",
                Edit("orientation: [1, 0, 0, 0], gripper: open}",
                     "orientation: [1, 0, 0, 0], gripper: open, "
                     "grasp: none}"),
                kFile.c_str(),
                "a/block_to_box.action.yaml:18:108: error[action]: step 5: grasp says what a close grasped; "
                "this step's gripper is open"},
        BadCase{"UnknownStepKey", Edit("gripper: closed}", "gripper: closed, speed: 2}"), kFile.c_str(),
                "a/block_to_box.action.yaml:15:87: error[action]: unknown key 'speed' in step 2 (expected "
                "one of: "
                "arm, frame, grasp, gripper, joints, orientation, position)"},
        BadCase{
            "NameDoesNotMatchFile", kSpecExample, "a/other.action.yaml",
            "a/other.action.yaml:2:7: error[action]: action name 'block_to_box' does not match its file name "
            "'other.action.yaml' (expected block_to_box.action.yaml)"},
        BadCase{
            "Version", Edit("roboflow_action: 1", "roboflow_action: 2"), kFile.c_str(),
            "a/block_to_box.action.yaml:1:18: error[version]: unsupported action format version '2' (this "
            "build reads roboflow_action: 1)"},
        BadCase{"WrongKind", "roboflow: 1\nname: x\n", kFile.c_str(),
                "a/block_to_box.action.yaml:1:1: error[action]: an action file must start with the key "
                "'roboflow_action'"},
        BadCase{"DuplicateKey", Edit("arm: right", "arm: right\narm: left"), kFile.c_str(),
                "a/block_to_box.action.yaml:4:1: error[action]: duplicate key 'arm'"},
        BadCase{"NoSteps", "roboflow_action: 1\nname: block_to_box\nsteps: []\n", kFile.c_str(),
                "a/block_to_box.action.yaml:3:8: error[action]: steps must be a non-empty list of poses"},
        BadCase{
            "BaseIsNotALandmarkName", Edit("handle: {marker: 7}", "base: {marker: 7}"), kFile.c_str(),
            "a/block_to_box.action.yaml:8:3: error[action]: 'base' is the robot base frame and cannot name a "
            "landmark"},
        BadCase{"VerifyWithoutEffect", Edit("arm: right", "arm: right\nverify: true"), kFile.c_str(),
                "a/block_to_box.action.yaml:4:9: error[action]: verify: true needs the demonstration's end "
                "relation 'effect: {object, relative_to, position}' (record the action again with roboflow "
                "demo, which writes it)"},
        BadCase{"VerifyNotABoolean", Edit("arm: right", "arm: right\nverify: sometimes"), kFile.c_str(),
                "a/block_to_box.action.yaml:4:9: error[action]: verify must be true or false, not "
                "'sometimes'"},
        BadCase{
            "EffectOfAnUnknownLandmark",
            Edit("arm: right", "arm: right\neffect: {object: cup, relative_to: box, position: [0, 0, 0]}"),
            kFile.c_str(),
            "a/block_to_box.action.yaml:4:18: error[action]: effect object: 'cup' is not a landmark of "
            "this action (its landmarks: block, box, handle)"},
        BadCase{"EffectOfAMarkerIdOutOfRange",
                Edit("arm: right",
                     "arm: right\neffect: {object: {marker: 50}, relative_to: box, position: [0, 0, 0]}"),
                kFile.c_str(),
                "a/block_to_box.action.yaml:4:27: error[action]: marker ids are 0..49, not 50"},
        BadCase{"EffectObjectMapWithoutMarker",
                Edit("arm: right",
                     "arm: right\neffect: {object: {id: 7}, relative_to: box, position: [0, 0, 0]}"),
                kFile.c_str(),
                "a/block_to_box.action.yaml:4:18: error[action]: missing key 'marker' in effect object"},
        BadCase{"EffectWithoutPosition",
                Edit("arm: right", "arm: right\neffect: {object: block, relative_to: box}"), kFile.c_str(),
                "a/block_to_box.action.yaml:4:9: error[action]: missing key 'position' in effect"},
        BadCase{"ZeroSimilarity", Edit("similarity: 0.075", "similarity: 0"), kFile.c_str(),
                "a/block_to_box.action.yaml:4:13: error[action]: similarity must be a positive distance in "
                "m, not "
                "0"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; });

TEST(ActionLoader, UnsortedDimsAreSortedWithAWarning) {
  ActionLoadResult result = Parse(Edit("[0.22, 0.30, 0.12]", "[0.30, 0.22, 0.12]"));
  ASSERT_TRUE(result.action.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(*result.action->FindLandmark("box")->dims, (std::array<double, 3>{0.22, 0.30, 0.12}));
  EXPECT_THAT(
      result.diagnostics.FormatAll(),
      HasSubstr("7:17: warning[action]: dims of landmark 'box' are stored sorted [min(x, y), max(x, y), z]: "
                "read [0.3, 0.22, 0.12] as [0.22, 0.3, 0.12]"));
}

TEST(ActionLoader, MissingFileIsOneLocatedError) {
  ActionLoadResult result = LoadAction("/nonexistent/block_to_box.action.yaml");
  EXPECT_FALSE(result.action.has_value());
  EXPECT_THAT(result.diagnostics.FormatAll(), HasSubstr("/nonexistent/block_to_box.action.yaml"));
  EXPECT_EQ(result.diagnostics.error_count(), 1);
}

TEST(ActionLoader, CheckersReportIntoTheSink) {
  core::DiagnosticSink sink;
  CheckActionFile(kFile, Edit("block: {dims: [0.05, 0.05, 0.05]}", "block: {}"), sink);
  EXPECT_EQ(sink.error_count(), 1);
  CheckActionFile(kFile, kSpecExample, sink);
  EXPECT_EQ(sink.diagnostics().size(), 1u);  // a program's check leaves the action's warning out
  ValidateActionFile(kFile, kSpecExample, sink);
  EXPECT_EQ(sink.error_count(), 1);
  EXPECT_EQ(sink.warning_count(), 1);  // validating the action itself shows it
}

}  // namespace
}  // namespace roboflow::actions

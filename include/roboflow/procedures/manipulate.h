#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/control/ik.h"
#include "roboflow/control/pose.h"
#include "roboflow/perception/objects.h"
#include "roboflow/perception/perception.h"
#include "roboflow/procedures/sim_robot.h"
#include "roboflow/render/image.h"

// manipulate (docs/procedures.md "manipulate"): find the
// action's landmarks in one fresh head camera frame, solve every step's IK
// before any motion, then run the steps, checking the postcondition as they
// go. Each phase is a function of its own; each writes its part of the
// trace's details and, when it decides the outcome, `failed_check` and
// `reason`. They throw RunEndedError when the world cannot go on.
namespace roboflow::procedures {

// The matched landmarks' frames X_BL in the base frame, by landmark name.
using LandmarkFrames = std::map<std::string, Eigen::Isometry3d>;

// Phase 1, landmarks present: perceives once from the current head pose,
// leaves the objects inside other objects out of the candidates
// (ContainerOf), counts a container occluded only by its contents as whole
// (OccludedOnlyByContents), and matches the action's landmarks one-to-one
// within `threshold`. Labels the matched objects of the robot's last
// perception. nullopt (failed_check::kLandmarksPresent) when a landmark is
// unmatched. Details: perception, contained, occluded_by_contents_only,
// assignment, total_dissimilarity.
std::optional<LandmarkFrames> FindLandmarks(SimRobot& robot, const actions::Action& action, double threshold,
                                            nlohmann::json& details);

// Every step's target and IK solution, solved before any motion.
struct ReachPlan {
  std::vector<control::Pose> X_BT;           // per step: X_BL * X_LT, base frame
  std::vector<control::IkResult> solutions;  // per step
  bool all_reachable = false;
  std::optional<size_t> first_unreachable;  // step index
  // The base pose (odometry) the targets were planned from: every move is
  // judged against X_WB * X_BT in world. nullopt: the base pose at each move.
  std::optional<control::Pose> X_WB;
};

// Phase 2, reachable: X_BT = X_BL * X_LT per step (X_BL the identity for
// actions::kBaseFrame), IK per arm seeded with the steps' demonstrated
// joints (control::CheckReachability). Details: ik; when a step is out of
// reach also failed_check::kReachable, first_unreachable_step and a reason.
ReachPlan SolveReach(SimRobot& robot, const actions::Action& action, const LandmarkFrames& X_BL,
                     nlohmann::json& details);

// Phases 3 and 4, operation and postcondition: each step one arm move to
// its solution, then the gripper when the step's state differs; the first
// obstructed move, slip while holding or empty grasp ends it with
// output::kFailure (failed_check obstructed / slip / grasp). Details: moves.
std::string RunSteps(SimRobot& robot, const actions::Action& action, const ReachPlan& plan,
                     nlohmann::json& details);

// --- The effect postcondition (docs/procedures.md "Effect") --------------

// The perceived object most like `dims` (Dissimilarity within `threshold`)
// nearest to p_B, leaving out `skip`; nullopt when none is alike.
std::optional<size_t> NearestAlike(const std::vector<perception::PerceivedObject>& objects,
                                   const std::array<double, 3>& dims, double threshold,
                                   const Eigen::Vector3d& p_B, std::optional<size_t> skip = std::nullopt);

// Where a fresh perceived frame puts an action's effect target and moved
// object. The target is the landmark effect.relative_to found again: a
// marker by id, a dims landmark as the alike object nearest to X_BL_before
// (its frame when the action began); for an effect relative to the object's
// own start it is X_BL_before itself. The moved object is the alike object
// (effect.object's dims), or the marker of its id, nearest to where the
// effect says it should be.
struct EffectSighting {
  bool target_found = false;
  bool target_is_marker = false;
  size_t target = 0;  // index into objects or markers
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  bool target_is_start = false;  // relative_to the object itself: X_BL is its frame at the start
  std::optional<size_t> object;  // index into objects, or into markers when object_is_marker
  bool object_is_marker = false;
  Eigen::Vector3d p_LO = Eigen::Vector3d::Zero();  // the moved object's centre in the target's frame
  double distance = 0.0;                           // m, from the effect's position (when object)
};
// `near_B` given (the recorder measuring the effect, which has no position
// yet): the moved object is the alike object nearest to that point instead.
EffectSighting SightEffect(const perception::Perception& perception, const actions::Action& action,
                           const actions::Effect& effect, double threshold,
                           const Eigen::Isometry3d& X_BL_before,
                           const std::optional<Eigen::Vector3d>& near_B = std::nullopt);

// Phase 5, effect, for actions with `verify: true` after their steps
// succeeded: one fresh frame; the moved object must be within
// EffectTolerance of the effect's position relative to the target, and
// alike in dims within `threshold`. Else output::kFailure with
// failed_check::kEffect. `X_BL_before`: the landmarks as phase 1 found them.
// Details: effect.
// actions::kEffectTolerance for a perceived object, kMarkerEffectTolerance
// for a marker.
double EffectTolerance(const actions::Action& action, const actions::Effect& effect);
std::string CheckEffect(SimRobot& robot, const actions::Action& action, double threshold,
                        const LandmarkFrames& X_BL_before, nlohmann::json& details);

// The three phases (four with verify): output::kNotFound, kUnreachable,
// kFailure or kSuccess. Details start with action, threshold and
// failed_check null.
std::string Manipulate(SimRobot& robot, const actions::Action& action, double threshold,
                       nlohmann::json& details);

// --- The contents rules, from the perceived boxes alone ------------------

// The perceived object that object `i` sits inside, if any: a larger object
// whose footprint holds i's centre and whose top is above i's centre (a
// block in an open box). An object resting on top of another is not inside
// it.
std::optional<size_t> ContainerOf(const std::vector<perception::PerceivedObject>& objects, size_t i);

// Whether every pixel that hides part of object `index` belongs to an
// object inside it: perception's occlusion rule (`params`) with the
// contents left out of the occluders. `depth` is the frame perception
// labelled (Perception::object_labels).
bool OccludedOnlyByContents(const perception::Perception& perception, const render::DepthImage& depth,
                            size_t index, const perception::ObjectParams& params);

}  // namespace roboflow::procedures

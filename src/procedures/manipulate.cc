// manipulate on the simulated PR2, phase by phase (docs/procedures.md).

#include "roboflow/procedures/manipulate.h"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "roboflow/perception/matching.h"
#include "roboflow/procedures/outputs.h"
#include "roboflow/procedures/trace_json.h"

namespace roboflow::procedures {
namespace {

using interpreter::RunStatus;
using nlohmann::json;

int ArmIndex(actions::Arm arm) { return arm == actions::Arm::kRight ? 0 : 1; }

control::Pose StepPose(const actions::Step& step) {
  control::Pose pose;
  pose.p = Eigen::Vector3d(step.position[0], step.position[1], step.position[2]);
  pose.q =
      Eigen::Quaterniond(step.orientation[0], step.orientation[1], step.orientation[2], step.orientation[3])
          .normalized();
  return pose;
}

std::vector<perception::Landmark> LandmarksOf(const actions::Action& action) {
  std::vector<perception::Landmark> landmarks;
  for (const actions::Landmark& landmark : action.landmarks) {
    perception::Landmark l;
    l.name = landmark.name;
    if (landmark.marker) {
      l.kind = perception::MarkerId{*landmark.marker};
    } else {
      l.kind = perception::ObjectDims{*landmark.dims};
    }
    landmarks.push_back(std::move(l));
  }
  return landmarks;
}

}  // namespace

std::optional<size_t> ContainerOf(const std::vector<perception::PerceivedObject>& objects, size_t i) {
  const perception::PerceivedObject& inner = objects[i];
  const Eigen::Vector3d p_B = inner.X_BL.translation();
  for (size_t j = 0; j < objects.size(); ++j) {
    const perception::PerceivedObject& outer = objects[j];
    if (j == i || outer.dims[1] <= inner.dims[1]) continue;
    // The landmark frame has x along the longer side (docs/perception.md).
    const Eigen::Vector3d local = outer.X_BL.inverse() * p_B;
    // A symmetric object's frame has the base's yaw, not its sides': only the
    // inscribed square is known to be inside.
    const double half_x = outer.symmetric ? outer.dims[0] / 2 : outer.dims[1] / 2;
    const bool over = std::abs(local.x()) <= half_x && std::abs(local.y()) <= outer.dims[0] / 2;
    if (over && local.z() < outer.dims[2] / 2) return j;
  }
  return std::nullopt;
}

namespace {

// Perception can split one object into pieces: through the Kinect model a
// cup's front wall often comes out as an object of its own, standing inside
// the cup's footprint and as tall as the cup. Such a piece is part of the
// landmark, so the hand may touch it as it may touch the landmark (the
// planner's obstacles, SimRobot::PlanArmMove). Real contents (a block in the
// box) stay below the container's top and stay obstacles.
void LabelFragmentsOf(SimRobot& robot, const std::vector<perception::PerceivedObject>& objects,
                      size_t landmark_index, const std::string& landmark) {
  constexpr double kFragmentTopTolerance = 0.015;  // m below the landmark's top
  const perception::PerceivedObject& outer = objects[landmark_index];
  const double outer_top = outer.X_BL.translation().z() + outer.dims[2] / 2;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (i == landmark_index || ContainerOf(objects, i) != landmark_index) continue;
    const double top = objects[i].X_BL.translation().z() + objects[i].dims[2] / 2;
    if (top >= outer_top - kFragmentTopTolerance) robot.LabelPerceivedObject(i, landmark + " fragment");
  }
}

}  // namespace

bool OccludedOnlyByContents(const perception::Perception& p, const render::DepthImage& depth, size_t index,
                            const perception::ObjectParams& params) {
  std::vector<bool> content(p.objects.size(), false);
  bool has_contents = false;
  for (size_t i = 0; i < p.objects.size(); ++i) {
    if (i != index && ContainerOf(p.objects, i) == index) content[i] = has_contents = true;
  }
  if (!has_contents || p.object_labels.size() != depth.metres.size()) return false;
  const int w = depth.width, h = depth.height;
  const int label = static_cast<int>(index);
  int foreign = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t at = static_cast<size_t>(v) * w + u;
      if (p.object_labels[at] != label) continue;
      const float z = depth.metres[at];
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int nu = u + du[k], nv = v + dv[k];
        if (nu < 0 || nv < 0 || nu >= w || nv >= h) continue;
        const size_t n = static_cast<size_t>(nv) * w + nu;
        const int other = p.object_labels[n];
        if (other == label) continue;
        const float zn = depth.metres[n];
        if (zn == render::DepthImage::kNoSurface || zn >= z - params.occlusion_depth_step) continue;
        if (other >= 0 && content[static_cast<size_t>(other)]) continue;
        ++foreign;
      }
    }
  }
  return foreign < params.occlusion_min_pixels;
}

std::optional<LandmarkFrames> FindLandmarks(SimRobot& robot, const actions::Action& action, double threshold,
                                            json& d) {
  // One fresh frame from the current head pose.
  const PerceptionResult seen = robot.Perceive();
  d["perception"] = seen.details;
  const perception::Perception& p = seen.perception;
  if (p.status == perception::PerceptionStatus::kInvalidInput ||
      p.status == perception::PerceptionStatus::kRenderFailed) {
    throw RunEndedError({RunStatus::kError, "perception failed: " + p.message});
  }
  const std::vector<perception::Landmark> landmarks = LandmarksOf(action);
  // Objects inside another perceived object (a block in the box) are that
  // object's contents, not free objects on the table: they are no
  // candidates for a landmark. Decided from the perceived boxes alone.
  std::vector<perception::PerceivedObject> candidates;
  std::vector<int> candidate_index;  // into p.objects
  json contained = json::array();
  for (size_t i = 0; i < p.objects.size(); ++i) {
    if (const std::optional<size_t> container = ContainerOf(p.objects, i)) {
      contained.push_back({{"object", i}, {"inside", *container}});
      continue;
    }
    candidates.push_back(p.objects[i]);
    candidate_index.push_back(static_cast<int>(i));
  }
  d["contained"] = contained;
  // A container seen from above borders its contents, which are nearer to
  // the camera: perception flags it occluded, though its walls, and so its
  // box, are all in view. Occluded only by what it contains, it is whole.
  json whole = json::array();
  for (size_t k = 0; k < candidates.size(); ++k) {
    perception::PerceivedObject& object = candidates[k];
    if (!object.occluded || object.cut_by_border) continue;
    if (OccludedOnlyByContents(p, seen.frame.depth, static_cast<size_t>(candidate_index[k]),
                               robot.options().perception.objects)) {
      object.occluded = false;
      whole.push_back(candidate_index[k]);
    }
  }
  d["occluded_by_contents_only"] = whole;
  perception::MatchOptions match_options;
  match_options.threshold = threshold;
  perception::LandmarkAssignment assignment =
      perception::MatchLandmarks(landmarks, candidates, p.markers, match_options);
  for (perception::LandmarkMatch& match : assignment.matches) {
    if (match.matched() && !match.is_marker) match.index = candidate_index[match.index];
  }
  if (assignment.status == perception::MatchStatus::kInvalidInput) {
    throw RunEndedError({RunStatus::kError, "landmark matching refused its input: " + assignment.error});
  }
  json matches = json::array();
  LandmarkFrames X_BL;
  for (const perception::LandmarkMatch& match : assignment.matches) {
    json entry = {{"landmark", match.landmark}, {"matched", match.matched()}};
    if (match.matched()) {
      entry[match.is_marker ? "marker" : "object"] = match.index;
      if (!match.is_marker) entry["dissimilarity"] = Round(match.dissimilarity, 5);
      X_BL[match.landmark] = match.is_marker ? p.markers[match.index].X_BM : p.objects[match.index].X_BL;
      if (!match.is_marker) {
        robot.LabelPerceivedObject(static_cast<size_t>(match.index), match.landmark);
        LabelFragmentsOf(robot, p.objects, static_cast<size_t>(match.index), match.landmark);
      }
    } else {
      entry["reason"] = match.reason;
    }
    matches.push_back(entry);
  }
  d["assignment"] = matches;
  d["total_dissimilarity"] = Round(assignment.total_dissimilarity, 5);
  if (assignment.status == perception::MatchStatus::kNotFound) {
    d["failed_check"] = failed_check::kLandmarksPresent;
    // The trace's reason says which landmarks were missing and why, like
    // every other failed check (the assignment keeps the details).
    std::string reason;
    for (const perception::LandmarkMatch& match : assignment.matches) {
      if (match.matched()) continue;
      reason += fmt::format("{}'{}' not found: {}", reason.empty() ? "" : "; ", match.landmark, match.reason);
    }
    d["reason"] = reason;
    return std::nullopt;
  }
  return X_BL;
}

ReachPlan SolveReach(SimRobot& robot, const actions::Action& action, const LandmarkFrames& X_BL, json& d) {
  const size_t n = action.steps.size();
  ReachPlan plan;
  plan.X_BT.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const actions::Step& step = action.steps[i];
    const Eigen::Isometry3d X_BLi =
        step.frame == actions::kBaseFrame ? Eigen::Isometry3d::Identity() : X_BL.at(step.frame);
    plan.X_BT[i] = control::ToPose(X_BLi) * StepPose(step);
  }
  plan.solutions.resize(n);
  plan.X_WB = robot.BasePose();
  plan.all_reachable = true;
  for (actions::Arm arm : {actions::Arm::kRight, actions::Arm::kLeft}) {
    std::vector<size_t> indices;
    std::vector<control::ReachTarget> targets;
    for (size_t i = 0; i < n; ++i) {
      if (action.steps[i].arm != arm) continue;
      indices.push_back(i);
      std::optional<control::ArmJoints> seed;
      if (action.steps[i].joints) seed = *action.steps[i].joints;
      targets.push_back({plan.X_BT[i], seed});
    }
    if (targets.empty()) continue;
    const control::ReachabilityReport reach =
        control::CheckReachability(robot.Solver(arm), robot.data(), targets, robot.rng());
    plan.all_reachable = plan.all_reachable && reach.all_reachable;
    for (size_t k = 0; k < indices.size(); ++k) plan.solutions[indices[k]] = reach.steps[k];
  }
  json ik = json::array();
  for (size_t i = 0; i < n; ++i) {
    json entry = IkJson(plan.solutions[i]);
    entry["step"] = i + 1;
    entry["frame"] = action.steps[i].frame;
    entry["arm"] = actions::ArmName(action.steps[i].arm);
    entry["target"] = PoseJson(plan.X_BT[i]);
    ik.push_back(entry);
    if (!plan.solutions[i].success && !plan.first_unreachable) plan.first_unreachable = i;
  }
  d["ik"] = ik;
  if (!plan.all_reachable) {
    const size_t first = *plan.first_unreachable;
    d["failed_check"] = failed_check::kReachable;
    d["first_unreachable_step"] = first + 1;
    const control::IkResult& worst = plan.solutions[first];
    const Eigen::Vector3d& p_BT = plan.X_BT[first].p;
    d["reason"] = fmt::format(
        "step {} (relative to {}) is out of the {} arm's reach: the target at [{:.3f}, {:.3f}, {:.3f}] in "
        "the base frame was missed by {:.3f} m / {:.3f} rad{}",
        first + 1, action.steps[first].frame, actions::ArmName(action.steps[first].arm), p_BT.x(), p_BT.y(),
        p_BT.z(), worst.position_error, worst.orientation_error,
        worst.within_limits ? "" : ", outside the joint limits");
  }
  return plan;
}

std::string RunSteps(SimRobot& robot, const actions::Action& action, const ReachPlan& plan, json& d) {
  json moves = json::array();
  std::array<bool, 2> holding = {false, false};
  std::array<std::optional<control::Pose>, 2> last_target;
  // The moves are in the details once the steps end, however they end.
  auto fail = [&](std::string_view check, std::string message) {
    d["moves"] = moves;
    d["failed_check"] = check;
    d["reason"] = std::move(message);
    return std::string(output::kFailure);
  };
  for (size_t i = 0; i < action.steps.size(); ++i) {
    const actions::Step& step = action.steps[i];
    const int a = ArmIndex(step.arm);
    const control::Pose X_B_from = last_target[a] ? *last_target[a] : robot.ToolPoseInBase(step.arm);
    // The straight joint path checked against the furniture, planned
    // around when it collides (SimRobot::PlanArmMove).
    const ArmMovePlan path = robot.PlanArmMove(step.arm, plan.X_BT[i], plan.solutions[i].joints);
    if (!path.found) {
      moves.push_back({{"step", i + 1}, {"path", path.details}});
      d["moves"] = moves;
      d["failed_check"] = failed_check::kCollisionFree;
      d["reason"] = fmt::format("step {}: {}", i + 1, path.reason);
      return std::string(output::kUnreachable);
    }
    const control::MotionReport report =
        robot.MoveJoints(step.arm, X_B_from, plan.X_BT[i], path.goal, plan.X_WB, path.waypoints);
    last_target[a] = plan.X_BT[i];
    json entry = MotionJson(report);
    entry["step"] = i + 1;
    if (!path.details.empty()) entry["path"] = path.details;
    if (report.outcome == control::MotionOutcome::kObstructed) {
      moves.push_back(entry);
      return fail(failed_check::kObstructed,
                  fmt::format("step {}: the {} arm was obstructed ({})", i + 1, actions::ArmName(step.arm),
                              control::DescribeObstruction(report)));
    }
    control::GripperController& gripper = robot.GripperOf(step.arm);
    if (holding[a] && gripper.slip()) {
      entry["slip"] = std::string(control::SlipReasonName(gripper.slip()->reason));
      moves.push_back(entry);
      return fail(failed_check::kSlip,
                  fmt::format("step {}: the grasped object slipped ({}, at t={:.3f} s)", i + 1,
                              control::SlipReasonName(gripper.slip()->reason), gripper.slip()->time));
    }
    if (step.gripper != robot.gripper_state(step.arm)) {
      const bool grasping = step.gripper == actions::Gripper::kClosed;
      const std::optional<control::GraspReport> grasp = robot.Grip(step.arm, step.gripper);
      entry["gripper"] = actions::GripperName(step.gripper);
      if (grasping) {
        entry["grasp"] = GraspJson(*grasp);
        // What the demonstration's close did (docs/actions.md `grasp`); a
        // file without it is judged as a grasp, as before the key existed.
        const actions::Grasp demonstrated = step.grasp.value_or(actions::Grasp::kObject);
        entry["demonstrated_grasp"] = actions::GraspName(demonstrated);
        const bool on_object = grasp->outcome == control::GraspOutcome::kObject;
        if (demonstrated == actions::Grasp::kObject && !on_object) {
          moves.push_back(entry);
          return fail(
              failed_check::kGrasp,
              fmt::format("step {}: the gripper closed on nothing (gap {:.4f} m)", i + 1, grasp->gap));
        }
        if (demonstrated == actions::Grasp::kNone && on_object) {
          // The teacher closed an empty hand (to push, say); this one closed
          // on something: the world is not as demonstrated, and the hand
          // would carry along what it pinched.
          moves.push_back(entry);
          return fail(failed_check::kGrasp,
                      fmt::format("step {}: the gripper closed on an object (gap {:.4f} m), but the "
                                  "demonstration closed on nothing (grasp: none)",
                                  i + 1, grasp->gap));
        }
        holding[a] = on_object;
      } else {
        holding[a] = false;
      }
    }
    moves.push_back(entry);
  }
  d["moves"] = moves;
  return std::string(output::kSuccess);
}

std::optional<size_t> NearestAlike(const std::vector<perception::PerceivedObject>& objects,
                                   const std::array<double, 3>& dims, double threshold,
                                   const Eigen::Vector3d& p_B, std::optional<size_t> skip) {
  std::optional<size_t> best;
  double best_distance = 0.0;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (skip && i == *skip) continue;
    if (perception::Dissimilarity(objects[i].dims, dims) > threshold) continue;
    const double distance = (objects[i].X_BL.translation() - p_B).norm();
    if (!best || distance < best_distance) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

EffectSighting SightEffect(const perception::Perception& p, const actions::Action& action,
                           const actions::Effect& effect, double threshold,
                           const Eigen::Isometry3d& X_BL_before,
                           const std::optional<Eigen::Vector3d>& near_B) {
  EffectSighting seen;
  const actions::Landmark* target = action.FindLandmark(effect.relative_to);
  const actions::Landmark* object = effect.object_marker ? nullptr : action.FindLandmark(effect.object);
  if (target == nullptr || (object == nullptr && !effect.object_marker)) return seen;
  std::optional<size_t> skip;
  if (effect.relative_to_start()) {
    // A push: the target is the object itself where it stood when the
    // action began, not found again.
    seen.target_found = true;
    seen.target_is_start = true;
    seen.X_BL = X_BL_before;
  } else if (target->marker) {
    double best = 0.0;
    for (size_t i = 0; i < p.markers.size(); ++i) {
      if (p.markers[i].id != *target->marker) continue;
      const double distance = (p.markers[i].X_BM.translation() - X_BL_before.translation()).norm();
      if (!seen.target_found || distance < best) {
        seen.target_found = true;
        seen.target = i;
        best = distance;
      }
    }
    if (seen.target_found) {
      seen.target_is_marker = true;
      seen.X_BL = p.markers[seen.target].X_BM;
    }
  } else if (std::optional<size_t> found =
                 NearestAlike(p.objects, *target->dims, threshold, X_BL_before.translation())) {
    seen.target_found = true;
    seen.target = *found;
    seen.X_BL = p.objects[*found].X_BL;
    skip = found;
  }
  if (!seen.target_found) return seen;
  const Eigen::Vector3d p_LO_expected(effect.position[0], effect.position[1], effect.position[2]);
  const Eigen::Vector3d near = near_B ? *near_B : Eigen::Vector3d(seen.X_BL * p_LO_expected);
  const std::optional<int> marker_id = effect.object_marker ? effect.object_marker : object->marker;
  Eigen::Vector3d p_BO = Eigen::Vector3d::Zero();
  if (marker_id) {
    seen.object_is_marker = true;
    double best = 0.0;
    for (size_t i = 0; i < p.markers.size(); ++i) {
      if (p.markers[i].id != *marker_id || (seen.target_is_marker && i == seen.target)) continue;
      const double distance = (p.markers[i].X_BM.translation() - near).norm();
      if (!seen.object || distance < best) {
        seen.object = i;
        best = distance;
      }
    }
    if (seen.object) p_BO = p.markers[*seen.object].X_BM.translation();
  } else {
    seen.object = NearestAlike(p.objects, *object->dims, threshold, near, skip);
    if (seen.object) p_BO = p.objects[*seen.object].X_BL.translation();
  }
  if (seen.object) {
    seen.p_LO = seen.X_BL.inverse() * p_BO;
    seen.distance = (seen.p_LO - p_LO_expected).norm();
  }
  return seen;
}

double EffectTolerance(const actions::Action& action, const actions::Effect& effect) {
  if (effect.object_marker) return actions::kMarkerEffectTolerance;
  const actions::Landmark* object = action.FindLandmark(effect.object);
  return object != nullptr && object->marker ? actions::kMarkerEffectTolerance : actions::kEffectTolerance;
}

std::string CheckEffect(SimRobot& robot, const actions::Action& action, double threshold,
                        const LandmarkFrames& X_BL_before, json& d) {
  const actions::Effect& effect = *action.effect;
  const std::string object = effect.ObjectLabel();
  const double tolerance = EffectTolerance(action, effect);
  const std::string target_text = effect.relative_to_start()
                                      ? fmt::format("where '{}' stood when the action began", effect.object)
                                      : fmt::format("'{}'", effect.relative_to);
  json e = {{"object", effect.object_marker ? json{{"marker", *effect.object_marker}} : json(effect.object)},
            {"relative_to", effect.relative_to},
            {"expected_position", Rounded(effect.position, 4)},
            {"tolerance", tolerance}};
  auto fail = [&](std::string message) {
    d["effect"] = e;
    d["failed_check"] = failed_check::kEffect;
    d["reason"] = std::move(message);
    return std::string(output::kFailure);
  };
  // A fresh frame: what the steps left, as the camera sees it now.
  const PerceptionResult fresh = robot.Perceive();
  e["perception"] = fresh.details;
  const perception::Perception& p = fresh.perception;
  if (p.status == perception::PerceptionStatus::kInvalidInput ||
      p.status == perception::PerceptionStatus::kRenderFailed) {
    throw RunEndedError({RunStatus::kError, "perception failed: " + p.message});
  }
  auto before = X_BL_before.find(effect.relative_to);
  const Eigen::Isometry3d X_BL = before == X_BL_before.end() ? Eigen::Isometry3d::Identity() : before->second;
  const EffectSighting seen = SightEffect(p, action, effect, threshold, X_BL);
  if (!seen.target_found) {
    return fail(
        fmt::format("effect: the target landmark '{}' is not in view after the steps", effect.relative_to));
  }
  if (!seen.target_is_start) {
    e[seen.target_is_marker ? "target_marker" : "target_object"] = seen.target;
    if (!seen.target_is_marker) robot.LabelPerceivedObject(seen.target, effect.relative_to);
  }
  if (!seen.object) {
    if (seen.object_is_marker) return fail(fmt::format("effect: {} is not in view after the steps", object));
    return fail(fmt::format("effect: no perceived object is like '{}' (dims within {} m) after the steps",
                            effect.object, threshold));
  }
  if (seen.object_is_marker) {
    e["moved_marker"] = *seen.object;
  } else {
    robot.LabelPerceivedObject(*seen.object, effect.object);
    e["moved_object"] = *seen.object;
    e["dissimilarity"] = Round(
        perception::Dissimilarity(p.objects[*seen.object].dims, *action.FindLandmark(effect.object)->dims),
        4);
  }
  e["perceived_position"] = Rounded(seen.p_LO, 4);
  e["distance"] = Round(seen.distance, 4);
  if (seen.distance > tolerance) {
    return fail(fmt::format(
        "effect: {} is {:.3f} m from where the demonstration left it relative to {} (tolerance {} m): "
        "perceived at [{:.3f}, {:.3f}, {:.3f}], demonstrated [{:.3f}, {:.3f}, {:.3f}] in {}'s frame{}",
        effect.object_marker ? object : fmt::format("'{}'", object), seen.distance, target_text, tolerance,
        seen.p_LO.x(), seen.p_LO.y(), seen.p_LO.z(), effect.position[0], effect.position[1],
        effect.position[2], effect.relative_to, seen.target_is_start ? " at the start" : ""));
  }
  d["effect"] = e;
  return std::string(output::kSuccess);
}

std::string Manipulate(SimRobot& robot, const actions::Action& action, double threshold, json& d) {
  d["action"] = action.name;
  d["threshold"] = threshold;
  d["failed_check"] = nullptr;
  const std::optional<LandmarkFrames> X_BL = FindLandmarks(robot, action, threshold, d);
  if (!X_BL) return std::string(output::kNotFound);
  const ReachPlan plan = SolveReach(robot, action, *X_BL, d);
  if (!plan.all_reachable) return std::string(output::kUnreachable);
  const std::string outcome = RunSteps(robot, action, plan, d);
  if (outcome != output::kSuccess || !action.verify) return outcome;
  // The loader refuses verify without an effect; only an action built in
  // code can lack it, and a check with nothing to check against must not pass.
  if (!action.effect)
    throw RunEndedError(
        {RunStatus::kError, fmt::format("action '{}' has verify but no effect", action.name)});
  return CheckEffect(robot, action, threshold, *X_BL, d);
}

}  // namespace roboflow::procedures

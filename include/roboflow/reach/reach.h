#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "roboflow/control/ik.h"
#include "roboflow/control/pose.h"
#include "roboflow/control/robot.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/render/camera.h"
#include "roboflow/render/image.h"
#include "roboflow/world/world_index.h"

// Which parts of a scenario's surfaces an arm of the robot can reach, where
// the scenario puts the robot: what `roboflow reach` maps (docs/cli.md,
// docs/scenarios.md "Will the robot reach it?"). A point counts as reachable
// when the same IK a manipulate step runs (control::CheckReachability with
// the default control::IkOptions: 1 cm / 0.05 rad, within the joint limits)
// finds a solution for the grasp's tool pose, and, when collisions are
// checked, that solution leaves every arm link clear of the furniture.
namespace roboflow::reach {

// TOP: the tool's x axis (out of the hand) points straight down, the fingers
// closing horizontally across the direction from the robot's base to the
// point. SIDE: the tool's x axis is horizontal, along the direction from the
// base origin to the point (the way a hand reaches out for a cup in front of
// it), the fingers closing horizontally.
enum class Grasp { kTop, kSide };
inline constexpr std::array<Grasp, 2> kGrasps = {Grasp::kTop, Grasp::kSide};
std::string_view GraspName(Grasp grasp);

struct ReachOptions {
  // Tool frame above the surface, m. 0.03: a 5 cm block (the project's
  // standard block) is grasped between its centre (0.025) and its top: the
  // blocks-in-box demonstration closed at 0.039.
  double height = 0.03;
  // Side of the map's cells, m (each surface gets a whole number of cells per
  // side, as near this as its extent allows).
  double grid = 0.02;
  // Added to the scenario's seed for IK's random restarts.
  std::uint64_t seed = 0;
  // Whether an IK solution that puts an arm link into the furniture counts
  // as unreachable.
  bool check_collisions = true;
};

enum class Verdict {
  kReachable,
  kOutOfReach,  // IK found no solution within its tolerances and joint limits
  kCollides,    // IK solved it, but an arm link then penetrates the furniture
};
std::string_view VerdictName(Verdict verdict);

struct PointReach {
  Verdict verdict = Verdict::kOutOfReach;
  control::IkResult ik;
  std::string collision;  // "<arm body> vs <other body>" when kCollides
  bool reachable() const { return verdict == Verdict::kReachable; }
};

// The tool pose for a grasp at p_WTool by a robot whose base is at X_WBase.
control::Pose GraspPose(const control::Pose& X_WBase, const Eigen::Vector3d& p_WTool, Grasp grasp);

// Checks single points for one arm of the robot as the scenario's initial
// state places it (base pose, torso height, the other arm, the grippers).
// The IK is seeded with the arm's initial joints and restarts from a
// generator seeded per point (core::StreamSeed of the seed and the point),
// so a point's answer does not depend on which points were checked before.
class ReachChecker {
 public:
  ReachChecker(const world::ComposedWorld& world, control::Arm arm, const ReachOptions& options);

  PointReach Check(const Eigen::Vector3d& p_WTool, Grasp grasp);

  control::Arm arm() const { return arm_; }
  const control::Pose& X_WBase() const { return X_WBase_; }

 private:
  // The first penetrating contact of an arm link with a furniture geom for
  // the arm at `joints`, "" when none.
  std::string Collision(const control::ArmJoints& joints);

  const world::ComposedWorld& world_;
  control::Arm arm_;
  ReachOptions options_;
  core::DataPtr reference_;
  core::DataPtr scratch_;
  control::RobotLayout layout_;  // before solver_, which is made from it
  control::IkSolver solver_;
  control::Pose X_WBase_;
  std::vector<bool> arm_geom_;       // per geom: a link of this arm (its first joint's body and below)
  std::vector<bool> obstacle_geom_;  // per geom: not the robot's and not a movable object
};

// The cells of one surface: nx x ny cells over its usable area, in the
// surface's frame.
struct SurfaceGrid {
  std::string name;
  world::PlanarPose frame;  // the furniture's frame in W
  std::array<double, 2> center{};
  std::array<double, 2> half{};
  double top_z = 0.0;
  int nx = 0;
  int ny = 0;

  double cell_x() const { return 2.0 * half[0] / nx; }
  double cell_y() const { return 2.0 * half[1] / ny; }
  double cell_area() const { return cell_x() * cell_y(); }
  int cell_count() const { return nx * ny; }
  // Centre of cell (i, j) (i along the frame's x) at `height` above the top.
  Eigen::Vector3d CellCenter(int i, int j, double height) const;
  // Its corners on the surface, in order around it.
  std::array<Eigen::Vector3d, 4> CellCorners(int i, int j) const;
};

struct ArmReach {
  control::Arm arm = control::Arm::kRight;
  // Per cell (index j * nx + i), per grasp (kGrasps order).
  std::vector<std::array<PointReach, 2>> cells;
};

struct GraspSummary {
  int reachable_cells = 0;
  double area = 0.0;      // m^2
  double fraction = 0.0;  // of the surface's cells
  // Over the reachable cells (when any): their extent in W and the distance
  // of their centres from the base origin.
  std::array<double, 2> x{};
  std::array<double, 2> y{};
  std::array<double, 2> distance{};
};

struct SurfaceReach {
  SurfaceGrid grid;
  std::vector<ArmReach> arms;

  // Whether cell `index` is reachable with `grasp` by arm `arm_index`, or by
  // any of the arms when arm_index is -1.
  bool Reachable(int index, Grasp grasp, int arm_index = -1) const;
  GraspSummary Summarize(Grasp grasp, const control::Pose& X_WBase, int arm_index = -1) const;
};

struct ReachMap {
  ReachOptions options;
  std::vector<control::Arm> arms;
  control::Pose X_WBase;
  std::vector<SurfaceReach> surfaces;
  int points_checked = 0;
};

// Every surface of the world present at the start (tables, cabinet tops,
// obstacle tops, trash can bottoms; not the closed drawers, not reserved
// furniture), for each arm. Throws control::RobotModelError when the world
// has no robot or no such arm, std::invalid_argument on bad options.
ReachMap ComputeReachMap(const world::ComposedWorld& world, std::span<const control::Arm> arms,
                         const ReachOptions& options);

// Cell colours (RGB) on the picture.
inline constexpr std::array<std::uint8_t, 3> kColorBoth = {30, 180, 40};
inline constexpr std::array<std::uint8_t, 3> kColorTopOnly = {40, 110, 255};
inline constexpr std::array<std::uint8_t, 3> kColorSideOnly = {255, 170, 0};
inline constexpr std::array<std::uint8_t, 3> kColorNeither = {210, 30, 30};
// How much of a cell's pixel is its colour (the rest is the scene).
inline constexpr double kCellOpacity = 0.6;

struct ReachPicture {
  render::RgbImage image;
  render::CameraView view;  // what it was rendered through
};

// The world's initial state seen from high above (a steep look-down camera
// with a narrow field of view, so the picture is close to a plan view),
// framing the surfaces and the robot, with each cell filled in its colour
// (reachable by any of the map's arms) and a legend.
ReachPicture DrawReachMap(const world::ComposedWorld& world, const ReachMap& map, render::ImageSize size);

}  // namespace roboflow::reach

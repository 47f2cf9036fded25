#include "roboflow/reach/reach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "roboflow/control/model_query.h"
#include "roboflow/core/random.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/world/changes.h"

namespace roboflow::reach {
namespace {

double Yaw(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace

std::string_view GraspName(Grasp grasp) { return grasp == Grasp::kTop ? "top" : "side"; }

std::string_view VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kReachable:
      return "reachable";
    case Verdict::kOutOfReach:
      return "out_of_reach";
    case Verdict::kCollides:
      return "collides";
  }
  return "?";
}

control::Pose GraspPose(const control::Pose& X_WBase, const Eigen::Vector3d& p_WTool, Grasp grasp) {
  const Eigen::Vector3d p_BaseTool_W = p_WTool - X_WBase.p;
  // Straight above the base's origin the direction is undefined: the base's
  // own heading stands in for it.
  const double heading = std::hypot(p_BaseTool_W.x(), p_BaseTool_W.y()) > 1e-9
                             ? std::atan2(p_BaseTool_W.y(), p_BaseTool_W.x())
                             : Yaw(X_WBase.q);
  control::Pose X_WTool;
  X_WTool.p = p_WTool;
  const Eigen::Quaterniond R_heading(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
  X_WTool.q =
      grasp == Grasp::kTop
          ? R_heading * Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()))
          : R_heading;
  return X_WTool;
}

ReachChecker::ReachChecker(const world::ComposedWorld& world, control::Arm arm, const ReachOptions& options)
    : world_(world),
      arm_(arm),
      options_(options),
      reference_(core::MakeData(world.model.get())),
      scratch_(core::MakeData(world.model.get())),
      layout_(control::ResolveRobot(world.model.get())),
      solver_(world.model.get(), layout_.arm(arm)) {
  const mjModel* m = world_.model.get();
  world::ResetToInitialState(world_, reference_.get());
  X_WBase_ = solver_.BasePose(reference_.get());

  // The arm's links as the motion controller counts them (docs/control.md):
  // its first joint's body and everything below it.
  const int arm_root = m->jnt_bodyid[solver_.arm().joints[0].joint];
  std::vector<bool> object_body(m->nbody, false);
  for (const world::ObjectEntry& object : world_.index.objects) object_body[object.body_id] = true;
  arm_geom_.assign(m->ngeom, false);
  obstacle_geom_.assign(m->ngeom, false);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const bool robot = body >= 1 && body <= world_.robot_body_count;
    arm_geom_[g] = robot && control::InSubtreeOf(m, body, arm_root);
    // Movable objects are what a step handles, not what stands in its way:
    // the block at a cell is where the hand is meant to be.
    obstacle_geom_[g] = !robot && !object_body[m->body_rootid[body]];
  }
}

std::string ReachChecker::Collision(const control::ArmJoints& joints) {
  const mjModel* m = world_.model.get();
  mjData* d = scratch_.get();
  mju_copy(d->qpos, reference_->qpos, m->nq);
  if (m->nmocap > 0) {
    mju_copy(d->mocap_pos, reference_->mocap_pos, 3 * m->nmocap);
    mju_copy(d->mocap_quat, reference_->mocap_quat, 4 * m->nmocap);
  }
  const control::ArmLayout& arm = solver_.arm();
  for (size_t i = 0; i < joints.size(); ++i) d->qpos[arm.joints[i].qpos] = joints[i];
  mj_kinematics(m, d);
  mj_collision(m, d);
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    if (contact.dist >= 0.0) continue;  // within the margin, not touching
    const int g1 = contact.geom1, g2 = contact.geom2;
    int link = -1, other = -1;
    if (arm_geom_[g1] && obstacle_geom_[g2]) {
      link = g1, other = g2;
    } else if (arm_geom_[g2] && obstacle_geom_[g1]) {
      link = g2, other = g1;
    } else {
      continue;
    }
    const char* link_name = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[link]);
    const char* other_name = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[other]);
    return fmt::format("{} vs {}", link_name ? link_name : "?",
                       m->geom_bodyid[other] == 0 ? "the floor" : (other_name ? other_name : "?"));
  }
  return "";
}

PointReach ReachChecker::Check(const Eigen::Vector3d& p_WTool, Grasp grasp) {
  // One generator per point (and arm and grasp), keyed by the point to the
  // tenth of a millimetre.
  std::mt19937_64 rng(
      core::StreamSeed(options_.seed, fmt::format("reach {} {} {:.4f} {:.4f} {:.4f}", control::ArmName(arm_),
                                                  GraspName(grasp), p_WTool.x(), p_WTool.y(), p_WTool.z())));
  const control::Pose X_WTool = GraspPose(X_WBase_, p_WTool, grasp);
  // The check a manipulate step makes before it moves, with no demonstrated
  // joints to seed it: the arm's current (initial) joints.
  const control::ReachTarget target{X_WBase_.Inverse() * X_WTool, std::nullopt};
  const control::ReachabilityReport report =
      control::CheckReachability(solver_, reference_.get(), std::span(&target, 1), rng);
  PointReach result;
  result.ik = report.steps.front();
  if (!report.all_reachable) {
    result.verdict = Verdict::kOutOfReach;
    return result;
  }
  if (options_.check_collisions) {
    result.collision = Collision(result.ik.joints);
    if (!result.collision.empty()) {
      result.verdict = Verdict::kCollides;
      return result;
    }
  }
  result.verdict = Verdict::kReachable;
  return result;
}

Eigen::Vector3d SurfaceGrid::CellCenter(int i, int j, double height) const {
  const double fx = center[0] - half[0] + (i + 0.5) * cell_x();
  const double fy = center[1] - half[1] + (j + 0.5) * cell_y();
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  return {frame.x + c * fx - s * fy, frame.y + s * fx + c * fy, top_z + height};
}

std::array<Eigen::Vector3d, 4> SurfaceGrid::CellCorners(int i, int j) const {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  const double x0 = center[0] - half[0] + i * cell_x(), y0 = center[1] - half[1] + j * cell_y();
  std::array<Eigen::Vector3d, 4> corners;
  const std::array<std::array<double, 2>, 4> offsets = {
      {{0.0, 0.0}, {cell_x(), 0.0}, {cell_x(), cell_y()}, {0.0, cell_y()}}};
  for (size_t k = 0; k < 4; ++k) {
    const double fx = x0 + offsets[k][0], fy = y0 + offsets[k][1];
    corners[k] = {frame.x + c * fx - s * fy, frame.y + s * fx + c * fy, top_z};
  }
  return corners;
}

bool SurfaceReach::Reachable(int index, Grasp grasp, int arm_index) const {
  const size_t g = grasp == Grasp::kTop ? 0 : 1;
  if (arm_index >= 0) return arms[arm_index].cells[index][g].reachable();
  return std::any_of(arms.begin(), arms.end(),
                     [&](const ArmReach& arm) { return arm.cells[index][g].reachable(); });
}

GraspSummary SurfaceReach::Summarize(Grasp grasp, const control::Pose& X_WBase, int arm_index) const {
  GraspSummary summary;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  summary.x = {kInf, -kInf};
  summary.y = {kInf, -kInf};
  summary.distance = {kInf, -kInf};
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      if (!Reachable(j * grid.nx + i, grasp, arm_index)) continue;
      ++summary.reachable_cells;
      for (const Eigen::Vector3d& corner : grid.CellCorners(i, j)) {
        summary.x = {std::min(summary.x[0], corner.x()), std::max(summary.x[1], corner.x())};
        summary.y = {std::min(summary.y[0], corner.y()), std::max(summary.y[1], corner.y())};
      }
      const Eigen::Vector3d p = grid.CellCenter(i, j, 0.0);
      const double distance = std::hypot(p.x() - X_WBase.p.x(), p.y() - X_WBase.p.y());
      summary.distance = {std::min(summary.distance[0], distance), std::max(summary.distance[1], distance)};
    }
  }
  if (summary.reachable_cells == 0) summary.x = summary.y = summary.distance = {0.0, 0.0};
  summary.area = summary.reachable_cells * grid.cell_area();
  summary.fraction = static_cast<double>(summary.reachable_cells) / grid.cell_count();
  return summary;
}

ReachMap ComputeReachMap(const world::ComposedWorld& world, std::span<const control::Arm> arms,
                         const ReachOptions& options) {
  if (!world.robot) throw control::RobotModelError("the world has no robot to reach with");
  if (arms.empty()) throw std::invalid_argument("no arm to map the reach of");
  if (!(options.grid > 0.0) || !std::isfinite(options.grid)) {
    throw std::invalid_argument(fmt::format("the grid must be a positive length, got {}", options.grid));
  }
  if (!std::isfinite(options.height)) throw std::invalid_argument("the height must be finite");
  ReachMap map;
  map.options = options;
  map.arms.assign(arms.begin(), arms.end());
  std::vector<ReachChecker> checkers;
  for (control::Arm arm : arms) checkers.emplace_back(world, arm, options);
  map.X_WBase = checkers.front().X_WBase();
  for (const world::SurfaceEntry& surface : world.index.surfaces) {
    if (surface.reserved) continue;
    // A drawer's inside is closed at the start: nothing reaches into it.
    const bool drawer =
        std::any_of(world.index.drawers.begin(), world.index.drawers.end(),
                    [&](const world::DrawerEntry& d) { return d.body_id == surface.body_id; });
    if (drawer) continue;
    SurfaceReach reach;
    SurfaceGrid& grid = reach.grid;
    grid.name = surface.geometry.name;
    grid.frame = surface.geometry.frame;
    grid.center = surface.geometry.center;
    grid.half = surface.geometry.half;
    grid.top_z = surface.geometry.top_z;
    grid.nx = std::max(1, static_cast<int>(std::lround(2.0 * grid.half[0] / options.grid)));
    grid.ny = std::max(1, static_cast<int>(std::lround(2.0 * grid.half[1] / options.grid)));
    for (ReachChecker& checker : checkers) {
      ArmReach arm_reach;
      arm_reach.arm = checker.arm();
      arm_reach.cells.resize(grid.cell_count());
      for (int j = 0; j < grid.ny; ++j) {
        for (int i = 0; i < grid.nx; ++i) {
          const Eigen::Vector3d p_WTool = grid.CellCenter(i, j, options.height);
          for (size_t g = 0; g < kGrasps.size(); ++g) {
            arm_reach.cells[j * grid.nx + i][g] = checker.Check(p_WTool, kGrasps[g]);
            ++map.points_checked;
          }
        }
      }
      reach.arms.push_back(std::move(arm_reach));
    }
    map.surfaces.push_back(std::move(reach));
  }
  return map;
}

namespace {

cv::Scalar Rgb(const std::array<std::uint8_t, 3>& color) { return cv::Scalar(color[0], color[1], color[2]); }

// A camera high above the middle of what is to be seen, tilted a hair off
// vertical so that MuJoCo's level-horizon free camera has a defined "up":
// the world's +x (the robot's forward, for an unturned base) is up in the
// picture, +y to the left.
render::LookAtCamera TopDownCamera(const world::ComposedWorld& world, const ReachMap& map,
                                   render::ImageSize size) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d lo(kInf, kInf), hi(-kInf, -kInf);
  double top = 0.0;
  auto include = [&](double x, double y) {
    lo = lo.cwiseMin(Eigen::Vector2d(x, y));
    hi = hi.cwiseMax(Eigen::Vector2d(x, y));
  };
  // The robot's footprint (the PR2's base is 0.67 m square) is in the picture.
  constexpr double kRobotHalf = 0.4;
  include(map.X_WBase.p.x() - kRobotHalf, map.X_WBase.p.y() - kRobotHalf);
  include(map.X_WBase.p.x() + kRobotHalf, map.X_WBase.p.y() + kRobotHalf);
  for (const SurfaceReach& surface : map.surfaces) {
    top = std::max(top, surface.grid.top_z);
    for (const Eigen::Vector3d& corner : surface.grid.CellCorners(0, 0)) include(corner.x(), corner.y());
    for (const Eigen::Vector3d& corner : surface.grid.CellCorners(surface.grid.nx - 1, surface.grid.ny - 1))
      include(corner.x(), corner.y());
    for (const Eigen::Vector3d& corner : surface.grid.CellCorners(surface.grid.nx - 1, 0))
      include(corner.x(), corner.y());
    for (const Eigen::Vector3d& corner : surface.grid.CellCorners(0, surface.grid.ny - 1))
      include(corner.x(), corner.y());
  }
  static_cast<void>(world);
  const Eigen::Vector2d middle = 0.5 * (lo + hi);
  // Picture height spans world x, its width world y; a margin of 8 %.
  const double half_height =
      1.08 * std::max(0.5 * (hi.x() - lo.x()), 0.5 * (hi.y() - lo.y()) * size.height / size.width);
  constexpr double kDistance = 8.0;
  render::LookAtCamera camera;
  camera.p_WTarget = Eigen::Vector3d(middle.x(), middle.y(), top);
  camera.p_WEye = camera.p_WTarget + Eigen::Vector3d(-0.01 * kDistance, 0.0, kDistance);
  camera.fovy_deg = 2.0 * std::atan(half_height / kDistance) * 180.0 / std::numbers::pi;
  return camera;
}

void DrawLegend(cv::Mat& rgb, const ReachMap& map) {
  const std::array<std::pair<const char*, std::array<std::uint8_t, 3>>, 4> entries = {
      {{"top and side", kColorBoth},
       {"top only", kColorTopOnly},
       {"side only", kColorSideOnly},
       {"neither", kColorNeither}}};
  std::string arms;
  for (control::Arm arm : map.arms)
    arms += fmt::format("{}{}", arms.empty() ? "" : ", ", control::ArmName(arm));
  const std::string title =
      map.arms.size() == 1
          ? fmt::format("reach: {} arm, tool {:.3f} m above", arms, map.options.height)
          : fmt::format("reach: either arm ({}), tool {:.3f} m above", arms, map.options.height);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = 0.5;
  const int line = 22;
  int baseline = 0;
  const int width = std::max(cv::getTextSize(title, font, scale, 1, &baseline).width, 140) + 20;
  const int height = line * 5 + 10;
  // Bottom left: the framing puts the robot at the bottom middle and the
  // surfaces ahead of it, so that corner is usually floor.
  const int left = 8, top = rgb.rows - height - 8;
  cv::rectangle(rgb, cv::Rect(left, top, width, height), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(rgb, cv::Rect(left, top, width, height), cv::Scalar(0, 0, 0), 1);
  cv::putText(rgb, title, cv::Point(left + 8, top + line), font, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (size_t k = 0; k < entries.size(); ++k) {
    const int y = top + line * static_cast<int>(k + 2);
    cv::rectangle(rgb, cv::Rect(left + 8, y - 13, 16, 16), Rgb(entries[k].second), cv::FILLED);
    cv::putText(rgb, entries[k].first, cv::Point(left + 32, y), font, scale, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
}

}  // namespace

ReachPicture DrawReachMap(const world::ComposedWorld& world, const ReachMap& map, render::ImageSize size) {
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  world::ResetToInitialState(world, data.get());
  render::OffscreenRenderer renderer(*m, render::RenderPreset::kReport);
  const render::LookAtCamera camera = TopDownCamera(world, map, size);
  ReachPicture picture;
  picture.image = renderer.RenderRgb(*data, camera, size);
  picture.view = renderer.View(*data, camera, size);

  cv::Mat rgb = picture.image.AsMat();
  cv::Mat cells = rgb.clone();
  cv::Mat mask(rgb.rows, rgb.cols, CV_8UC1, cv::Scalar(0));
  for (const SurfaceReach& surface : map.surfaces) {
    for (int j = 0; j < surface.grid.ny; ++j) {
      for (int i = 0; i < surface.grid.nx; ++i) {
        const int index = j * surface.grid.nx + i;
        const bool top = surface.Reachable(index, Grasp::kTop);
        const bool side = surface.Reachable(index, Grasp::kSide);
        const auto& color = top && side ? kColorBoth
                            : top       ? kColorTopOnly
                            : side      ? kColorSideOnly
                                        : kColorNeither;
        std::vector<cv::Point> polygon;
        bool visible = true;
        for (const Eigen::Vector3d& corner : surface.grid.CellCorners(i, j)) {
          const std::optional<Eigen::Vector3d> uv = picture.view.Project(corner);
          if (!uv) {
            visible = false;
            break;
          }
          polygon.emplace_back(static_cast<int>(std::lround(uv->x())),
                               static_cast<int>(std::lround(uv->y())));
        }
        if (!visible) continue;
        cv::fillConvexPoly(cells, polygon, Rgb(color), cv::LINE_8);
        cv::fillConvexPoly(mask, polygon, cv::Scalar(255), cv::LINE_8);
        // A thin dark outline keeps neighbouring cells apart.
        cv::polylines(cells, polygon, true, cv::Scalar(40, 40, 40), 1, cv::LINE_8);
      }
    }
  }
  cv::Mat blended;
  cv::addWeighted(cells, kCellOpacity, rgb, 1.0 - kCellOpacity, 0.0, blended);
  blended.copyTo(rgb, mask);
  DrawLegend(rgb, map);
  return picture;
}

}  // namespace roboflow::reach

// Ground-truth goal checks (docs/scenarios.md `goal`, docs/procedures.md).

#include "roboflow/procedures/goal.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Geometry>

namespace roboflow::procedures {
namespace {

using nlohmann::json;

// An object's oriented bounding box in the world, from the simulator.
struct Box {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // centre
  Eigen::Matrix3d R_W = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double min_z = 0.0;  // lowest corner
  double max_z = 0.0;  // highest corner

  // The point in the box's own frame.
  Eigen::Vector3d Local(const Eigen::Vector3d& q_W) const { return R_W.transpose() * (q_W - p_W); }
};

std::optional<Box> ObjectBox(const world::ComposedWorld& world, const mjData* data, const std::string& name) {
  const world::ObjectEntry* entry = world.index.FindObject(name);
  if (entry == nullptr) return std::nullopt;
  const std::optional<world::ObjectPose> pose = world::GetObjectPose(world, data, name);
  if (!pose) return std::nullopt;
  Box box;
  box.p_W = Eigen::Vector3d(pose->p_W[0], pose->p_W[1], pose->p_W[2]);
  box.R_W = Eigen::Quaterniond(pose->q_W[0], pose->q_W[1], pose->q_W[2], pose->q_W[3])
                .normalized()
                .toRotationMatrix();
  box.half = 0.5 * Eigen::Vector3d(entry->geometry.size[0], entry->geometry.size[1], entry->geometry.size[2]);
  box.min_z = std::numeric_limits<double>::infinity();
  box.max_z = -std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
    const double z = (box.p_W + box.R_W * sign.cwiseProduct(box.half)).z();
    box.min_z = std::min(box.min_z, z);
    box.max_z = std::max(box.max_z, z);
  }
  return box;
}

std::string Vec(const Eigen::Vector3d& p) {
  return fmt::format("[{:.3f}, {:.3f}, {:.3f}]", p.x(), p.y(), p.z());
}

// A furniture surface where it is now: a drawer's moves with the drawer.
struct SurfaceNow {
  Eigen::Vector2d center_W = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  double top_z = 0.0;
};

std::optional<SurfaceNow> Surface(const world::ComposedWorld& world, const mjData* data,
                                  const std::string& name) {
  const world::SurfaceEntry* entry = world.index.FindSurface(name);
  if (entry == nullptr) return std::nullopt;
  const world::SurfaceGeometry& g = entry->geometry;
  double opening = 0.0;
  if (const world::DrawerEntry* drawer = world.index.FindDrawer(name);
      drawer != nullptr && drawer->qpos_adr >= 0) {
    opening = data->qpos[drawer->qpos_adr];  // drawers open along the furniture's +x
  }
  const double c = std::cos(g.frame.yaw), s = std::sin(g.frame.yaw);
  const Eigen::Vector2d local(g.center[0] + opening, g.center[1]);
  SurfaceNow now;
  now.center_W = Eigen::Vector2d(g.frame.x, g.frame.y) +
                 Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
  now.yaw = g.frame.yaw;
  now.half = Eigen::Vector2d(g.half[0], g.half[1]);
  now.top_z = g.top_z;
  return now;
}

GoalCheckResult Fail(std::string check, std::string reason) {
  return {std::move(check), false, std::move(reason)};
}

GoalCheckResult Inside(const world::ComposedWorld& world, const mjData* data,
                       const scenario::InsideCheck& spec) {
  const std::string check = fmt::format("inside [{}, {}]", spec.object, spec.container);
  const std::optional<Box> object = ObjectBox(world, data, spec.object);
  if (!object) return Fail(check, fmt::format("no object '{}' in the world", spec.object));
  if (world::IsOffStage(world, data, spec.object))
    return Fail(check, fmt::format("{} is off stage", spec.object));
  if (const world::ObjectEntry* container = world.index.FindObject(spec.container)) {
    const std::optional<Box> box = ObjectBox(world, data, spec.container);
    const Eigen::Vector3d local = box->Local(object->p_W);
    Eigen::Vector3d low = -box->half, high = box->half;
    if (container->geometry.container) {
      low = Eigen::Vector3d(-container->geometry.interior[0] / 2, -container->geometry.interior[1] / 2,
                            -box->half.z() + container->geometry.inner_floor);
      high = Eigen::Vector3d(container->geometry.interior[0] / 2, container->geometry.interior[1] / 2,
                             box->half.z());
    }
    const bool inside =
        (local.array() >= low.array() - 1e-9).all() && (local.array() <= high.array() + 1e-9).all();
    return {check, inside,
            fmt::format("{}'s centre is at {} in {}'s frame; its interior spans {} to {}", spec.object,
                        Vec(local), spec.container, Vec(low), Vec(high))};
  }
  if (std::optional<SurfaceNow> surface = Surface(world, data, spec.container)) {
    // An enclosed furniture surface (trash can, drawer): inside its walls,
    // above its floor and below the furniture's top.
    const world::SurfaceEntry* entry = world.index.FindSurface(spec.container);
    const world::FurnitureEntry* furniture = world.index.FindFurniture(entry->furniture);
    const double c = std::cos(surface->yaw), s = std::sin(surface->yaw);
    const Eigen::Vector2d d = object->p_W.head<2>() - surface->center_W;
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const double top = furniture != nullptr ? furniture->size[2] : surface->top_z + 1.0;
    const bool inside = std::abs(local.x()) <= surface->half.x() &&
                        std::abs(local.y()) <= surface->half.y() && object->p_W.z() >= surface->top_z &&
                        object->p_W.z() <= top;
    return {
        check, inside,
        fmt::format(
            "{}'s centre is at {} in the world; {} spans ±[{:.3f}, {:.3f}] about [{:.3f}, {:.3f}], z {:.3f} "
            "to {:.3f}",
            spec.object, Vec(object->p_W), spec.container, surface->half.x(), surface->half.y(),
            surface->center_W.x(), surface->center_W.y(), surface->top_z, top)};
  }
  return Fail(check, fmt::format("no container '{}' in the world", spec.container));
}

// Resting on a furniture surface or on (or in) another object.
GoalCheckResult RestingOn(const world::ComposedWorld& world, const mjData* data,
                          const std::string& object_name, const std::string& support, std::string check) {
  const std::optional<Box> object = ObjectBox(world, data, object_name);
  if (!object) return Fail(check, fmt::format("no object '{}' in the world", object_name));
  if (world::IsOffStage(world, data, object_name))
    return Fail(check, fmt::format("{} is off stage", object_name));
  if (world.index.FindObject(support) != nullptr) {
    const std::optional<Box> below = ObjectBox(world, data, support);
    const Eigen::Vector3d local = below->Local(object->p_W);
    const bool over = std::abs(local.x()) <= below->half.x() && std::abs(local.y()) <= below->half.y();
    const bool height = object->min_z >= below->min_z - 1e-3 && object->min_z <= below->max_z + kRestingGap;
    return {
        check, over && height,
        fmt::format(
            "{}'s centre is at {} in {}'s frame (half size {}); its bottom at z {:.3f}, {}'s top at {:.3f}",
            object_name, Vec(local), support, Vec(below->half), object->min_z, support, below->max_z)};
  }
  if (std::optional<SurfaceNow> surface = Surface(world, data, support)) {
    // In a container standing on the surface is not on the surface.
    for (const world::ObjectEntry& entry : world.index.objects) {
      if (!entry.geometry.container || entry.name == object_name) continue;
      if (Inside(world, data, {object_name, entry.name}).pass) {
        return {check, false, fmt::format("{} is inside {}", object_name, entry.name)};
      }
    }
    const double c = std::cos(surface->yaw), s = std::sin(surface->yaw);
    const Eigen::Vector2d d = object->p_W.head<2>() - surface->center_W;
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const bool over = std::abs(local.x()) <= surface->half.x() && std::abs(local.y()) <= surface->half.y();
    const bool height = std::abs(object->min_z - surface->top_z) <= kRestingGap;
    return {
        check, over && height,
        fmt::format("{}'s bottom is at z {:.3f}, {}'s top at {:.3f}; its centre at [{:.3f}, {:.3f}] in the "
                    "surface's frame (half extents [{:.3f}, {:.3f}])",
                    object_name, object->min_z, support, surface->top_z, local.x(), local.y(),
                    surface->half.x(), surface->half.y())};
  }
  return Fail(check, fmt::format("no surface or object '{}' in the world", support));
}

GoalCheckResult Drawer(const world::ComposedWorld& world, const mjData* data,
                       const scenario::DrawerCheck& spec) {
  const std::string name = spec.furniture + "." + spec.part;
  const bool want_open = spec.state == scenario::DrawerState::kOpen;
  const std::string check = fmt::format("drawer {} {}", name, want_open ? "open" : "closed");
  const world::DrawerEntry* drawer = world.index.FindDrawer(name);
  if (drawer == nullptr || drawer->qpos_adr < 0)
    return Fail(check, fmt::format("no drawer '{}' in the world", name));
  const double opening = data->qpos[drawer->qpos_adr];
  const bool open = opening > kDrawerOpenThreshold;
  return {check, open == want_open, fmt::format("{} is open by {:.3f} m", name, opening)};
}

}  // namespace

json GoalReport::ChecksJson() const {
  json list = json::array();
  for (const GoalCheckResult& c : checks)
    list.push_back({{"check", c.check}, {"pass", c.pass}, {"reason", c.reason}});
  return list;
}

GoalReport EvaluateGoal(const world::ComposedWorld& world, const mjData* data,
                        const scenario::Scenario& scenario) {
  GoalReport report;
  report.has_goal = !scenario.goal.empty();
  report.pass = true;
  for (const scenario::GoalCheck& goal : scenario.goal) {
    GoalCheckResult result = std::visit(
        [&](const auto& spec) -> GoalCheckResult {
          using T = std::decay_t<decltype(spec)>;
          if constexpr (std::is_same_v<T, scenario::InsideCheck>) {
            return Inside(world, data, spec);
          } else if constexpr (std::is_same_v<T, scenario::StackedCheck>) {
            return RestingOn(world, data, spec.top, spec.bottom,
                             fmt::format("stacked [{}, {}]", spec.top, spec.bottom));
          } else if constexpr (std::is_same_v<T, scenario::RestingOnCheck>) {
            return RestingOn(world, data, spec.object, spec.support,
                             fmt::format("resting_on [{}, {}]", spec.object, spec.support));
          } else if constexpr (std::is_same_v<T, scenario::DrawerCheck>) {
            return Drawer(world, data, spec);
          } else {
            GoalCheckResult on = RestingOn(world, data, spec.object, spec.surface, "");
            return {fmt::format("not_present [{}, {}]", spec.object, spec.surface), !on.pass,
                    on.pass ? on.reason : "not on it: " + on.reason};
          }
        },
        goal.spec);
    report.pass = report.pass && result.pass;
    report.checks.push_back(std::move(result));
  }
  if (!report.has_goal) report.pass = false;
  return report;
}

}  // namespace roboflow::procedures

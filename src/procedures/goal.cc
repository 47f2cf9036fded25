// Ground-truth goal checks (docs/scenarios.md `goal`, docs/procedures.md).

#include "roboflow/procedures/goal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>
#include <utility>
#include <vector>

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

  // Angle between the object's own +z and the world's +z, in degrees.
  double TiltDeg() const { return std::acos(std::clamp(R_W(2, 2), -1.0, 1.0)) * 180.0 / std::numbers::pi; }

  // Whether the vertical line through q_W passes through the box: "over" it
  // in the world, whichever way the box is turned.
  bool UnderVerticalThrough(const Eigen::Vector3d& q_W) const {
    const Eigen::Vector3d origin = Local(q_W);
    const Eigen::Vector3d up = R_W.transpose() * Eigen::Vector3d::UnitZ();
    double t_low = -std::numeric_limits<double>::infinity(), t_high = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (std::abs(up[i]) < 1e-12) {
        if (std::abs(origin[i]) > half[i]) return false;
        continue;
      }
      double t0 = (-half[i] - origin[i]) / up[i], t1 = (half[i] - origin[i]) / up[i];
      if (t0 > t1) std::swap(t0, t1);
      t_low = std::max(t_low, t0);
      t_high = std::min(t_high, t1);
    }
    return t_low <= t_high;
  }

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
    // above its floor and below the furniture's top, or, for a drawer, below
    // the floor of the drawer above it (what lies in drawer_1 is not in the
    // drawer_2 under it).
    const world::SurfaceEntry* entry = world.index.FindSurface(spec.container);
    const world::FurnitureEntry* furniture = world.index.FindFurniture(entry->furniture);
    const double c = std::cos(surface->yaw), s = std::sin(surface->yaw);
    const Eigen::Vector2d d = object->p_W.head<2>() - surface->center_W;
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    double top = furniture != nullptr ? furniture->size[2] : surface->top_z + 1.0;
    if (world.index.FindDrawer(spec.container) != nullptr) {
      for (const world::DrawerEntry& other : world.index.drawers) {
        if (other.furniture != entry->furniture || other.name == spec.container) continue;
        const world::SurfaceEntry* above = world.index.FindSurface(other.name);
        if (above != nullptr && above->geometry.top_z > surface->top_z)
          top = std::min(top, above->geometry.top_z);
      }
    }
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
    // Everything in the world frame: over the support means straight above
    // some part of it, on it means its bottom between the support's lowest
    // and highest points (nested cups sink into the one below), and its
    // centre higher than the support's (tipped objects side by side are
    // level) or, in an upright container, higher than the container's floor.
    const std::optional<Box> below = ObjectBox(world, data, support);
    if (world::IsOffStage(world, data, support)) return Fail(check, fmt::format("{} is off stage", support));
    const world::ObjectEntry* support_entry = world.index.FindObject(support);
    const bool over = below->UnderVerticalThrough(object->p_W);
    const bool height = object->min_z >= below->min_z - 1e-3 && object->min_z <= below->max_z + kRestingGap;
    const bool in_upright_container =
        support_entry->geometry.container && below->TiltDeg() <= kUprightTiltDeg;
    const double above_z = in_upright_container ? below->min_z + support_entry->geometry.inner_floor
                                                : below->p_W.z() + kAboveMargin;
    const bool above = object->p_W.z() >= above_z;
    return {check, over && height && above,
            fmt::format("{}'s centre is at {}, {} {} (centre {}){}; its bottom at z {:.3f}, {} spans z "
                        "{:.3f} to {:.3f}",
                        object_name, Vec(object->p_W), over ? "straight above" : "not above", support,
                        Vec(below->p_W), above ? "" : fmt::format(", but not higher than z {:.3f}", above_z),
                        object->min_z, support, below->min_z, below->max_z)};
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

// The height of the floor (the ground plane of every composed world).
constexpr double kFloorZ = 0.0;

bool OnFloor(const Box& box) { return box.min_z <= kFloorZ + kRestingGap; }

GoalCheckResult NotPresent(const world::ComposedWorld& world, const mjData* data,
                           const scenario::NotPresentCheck& spec) {
  const std::string check = fmt::format("not_present [{}, {}]", spec.object, spec.surface);
  GoalCheckResult on = RestingOn(world, data, spec.object, spec.surface, "");
  if (on.pass) return {check, false, on.reason};
  // Knocked off is not cleared away: an object that ended on the floor does
  // not count as gone unless the goal says so.
  const std::optional<Box> object = ObjectBox(world, data, spec.object);
  if (!spec.allow_floor && object && !world::IsOffStage(world, data, spec.object) && OnFloor(*object)) {
    return {check, false,
            fmt::format("{} is on the floor (its bottom at z {:.3f}); allow_floor: true would accept that",
                        spec.object, object->min_z)};
  }
  return {check, true, "not on it: " + on.reason};
}

std::optional<Box> OnStageBox(const world::ComposedWorld& world, const mjData* data, const std::string& name,
                              std::string* why) {
  std::optional<Box> box = ObjectBox(world, data, name);
  if (!box) {
    *why = fmt::format("no object '{}' in the world", name);
  } else if (world::IsOffStage(world, data, name)) {
    *why = fmt::format("{} is off stage", name);
    box.reset();
  }
  return box;
}

GoalCheckResult Upright(const world::ComposedWorld& world, const mjData* data, const std::string& name) {
  const std::string check = fmt::format("upright {}", name);
  std::string why;
  const std::optional<Box> box = OnStageBox(world, data, name, &why);
  if (!box) return Fail(check, why);
  const double tilt = box->TiltDeg();
  return {
      check, tilt <= kUprightTiltDeg,
      fmt::format("{} is tilted {:.1f} degrees from upright (at most {:.0f})", name, tilt, kUprightTiltDeg)};
}

GoalCheckResult OnFloorCheck(const world::ComposedWorld& world, const mjData* data, const std::string& name) {
  const std::string check = fmt::format("on_floor {}", name);
  std::string why;
  const std::optional<Box> box = OnStageBox(world, data, name, &why);
  if (!box) return Fail(check, why);
  return {check, OnFloor(*box),
          fmt::format("{}'s bottom is at z {:.3f}, the floor at {:.3f}", name, box->min_z, kFloorZ)};
}

// Held: touching both fingers of one gripper and nothing but the robot (no
// furniture, floor or other object carries any of its weight).
GoalCheckResult Held(const world::ComposedWorld& world, const mjData* data, const std::string& name) {
  const std::string check = fmt::format("held {}", name);
  std::string why;
  if (!OnStageBox(world, data, name, &why)) return Fail(check, why);
  const mjModel* m = world.model.get();
  const int object_body = world.index.FindObject(name)->body_id;
  struct Gripper {
    std::string_view arm;
    std::array<int, 2> fingers;
    std::array<bool, 2> touched{false, false};
  };
  std::array<Gripper, 2> grippers{{{"right",
                                    {mj_name2id(m, mjOBJ_BODY, "r_gripper_l_finger_link"),
                                     mj_name2id(m, mjOBJ_BODY, "r_gripper_r_finger_link")}},
                                   {"left",
                                    {mj_name2id(m, mjOBJ_BODY, "l_gripper_l_finger_link"),
                                     mj_name2id(m, mjOBJ_BODY, "l_gripper_r_finger_link")}}}};
  if (grippers[0].fingers[0] < 0 || world.robot_body_count == 0)
    return Fail(check, "the world has no robot grippers");
  auto is_robot = [&](int body) { return body >= 1 && body <= world.robot_body_count; };
  std::string touching;  // the first thing outside the robot it touches
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& contact = data->contact[i];
    const int b1 = m->geom_bodyid[contact.geom1], b2 = m->geom_bodyid[contact.geom2];
    if (b1 != object_body && b2 != object_body) continue;
    const int other = b1 == object_body ? b2 : b1;
    for (Gripper& gripper : grippers) {
      for (size_t f = 0; f < 2; ++f) gripper.touched[f] = gripper.touched[f] || other == gripper.fingers[f];
    }
    if (!is_robot(other) && touching.empty()) {
      const int geom = b1 == object_body ? contact.geom2 : contact.geom1;
      const char* geom_name = mj_id2name(m, mjOBJ_GEOM, geom);
      const char* body_name = mj_id2name(m, mjOBJ_BODY, other);
      touching = geom_name != nullptr ? geom_name : (body_name != nullptr ? body_name : "the world");
    }
  }
  for (const Gripper& gripper : grippers) {
    if (!gripper.touched[0] || !gripper.touched[1]) continue;
    if (!touching.empty())
      return Fail(check, fmt::format("{} is between the {} gripper's fingers but also touches {}", name,
                                     gripper.arm, touching));
    return {
        check, true,
        fmt::format("{} is between the {} gripper's fingers and touches nothing else", name, gripper.arm)};
  }
  return Fail(check, fmt::format("{} is not between the fingers of either gripper{}", name,
                                 touching.empty() ? "" : fmt::format(" (it touches {})", touching)));
}

// Not moved: the bounding-box centre within kNotMovedDistance of where the
// scenario put it (after randomization), in 3D, so that a bottle knocked over
// in place (its centre drops) fails too.
GoalCheckResult NotMoved(const world::ComposedWorld& world, const mjData* data, const std::string& name) {
  const std::string check = fmt::format("not_moved {}", name);
  std::string why;
  const std::optional<Box> box = OnStageBox(world, data, name, &why);
  if (!box) return Fail(check, why);
  const world::ObjectEntry& entry = *world.index.FindObject(name);
  if (entry.reserved) {
    return Fail(check, fmt::format("{} was placed by an event: not_moved measures from where an object is "
                                   "when the run starts",
                                   name));
  }
  const Eigen::Vector3d start(entry.p_W[0], entry.p_W[1], entry.p_W[2]);
  const double moved = (box->p_W - start).norm();
  return {check, moved <= kNotMovedDistance,
          fmt::format("{} is {:.3f} m from where it started, {} (at most {})", name, moved, Vec(start),
                      kNotMovedDistance)};
}

// The base's true planar pose (its three joints) against a location.
GoalCheckResult RobotAt(const world::ComposedWorld& world, const mjData* data,
                        const scenario::RobotAtCheck& at) {
  const std::string check = fmt::format("robot_at {}", at.location);
  const world::LocationEntry* location = world.index.FindLocation(at.location);
  if (location == nullptr) return Fail(check, fmt::format("the world has no location '{}'", at.location));
  const mjModel* m = world.model.get();
  std::array<double, 3> base{};
  constexpr std::array<const char*, 3> kJoints = {"base_x", "base_y", "base_yaw"};
  for (size_t i = 0; i < 3; ++i) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, kJoints[i]);
    if (joint < 0) return Fail(check, "the world has no robot base");
    base[i] = data->qpos[m->jnt_qposadr[joint]];
  }
  const double distance = std::hypot(base[0] - location->pose.x, base[1] - location->pose.y);
  const double turn = std::abs(std::remainder(base[2] - location->pose.yaw, 2 * std::numbers::pi));
  const bool pass = distance <= at.within && turn <= at.yaw_within;
  return {check, pass,
          fmt::format("the base is at [{:.3f}, {:.3f}, {:.3f}], {:.3f} m and {:.3f} rad from {} [{:.3f}, "
                      "{:.3f}, {:.3f}] (at most {} m, {} rad)",
                      base[0], base[1], base[2], distance, turn, at.location, location->pose.x,
                      location->pose.y, location->pose.yaw, at.within, at.yaw_within)};
}

// One upright stack, in any order: sorted by height, each object upright
// and resting on (or nested in) the one below.
GoalCheckResult Stack(const world::ComposedWorld& world, const mjData* data,
                      const scenario::StackCheck& spec) {
  std::string names;
  for (const std::string& name : spec.objects) names += fmt::format("{}{}", names.empty() ? "" : ", ", name);
  const std::string check = fmt::format("stack [{}]", names);
  std::vector<std::pair<double, std::string>> by_height;
  for (const std::string& name : spec.objects) {
    std::string why;
    const std::optional<Box> box = OnStageBox(world, data, name, &why);
    if (!box) return Fail(check, why);
    if (box->TiltDeg() > kUprightTiltDeg)
      return Fail(check, fmt::format("{} is tilted {:.1f} degrees from upright (at most {:.0f})", name,
                                     box->TiltDeg(), kUprightTiltDeg));
    by_height.emplace_back(box->p_W.z(), name);
  }
  std::sort(by_height.begin(), by_height.end());
  std::string order;
  for (size_t i = 1; i < by_height.size(); ++i) {
    const GoalCheckResult on = RestingOn(world, data, by_height[i].second, by_height[i - 1].second, "");
    if (!on.pass)
      return Fail(check, fmt::format("{} does not rest on {}: {}", by_height[i].second,
                                     by_height[i - 1].second, on.reason));
  }
  std::reverse(by_height.begin(), by_height.end());
  for (const auto& [z, name] : by_height) order += fmt::format("{}{}", order.empty() ? "" : " on ", name);
  return {check, true, fmt::format("one upright stack: {}", order)};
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
  // A drawer pushed shut rests a fraction of a millimetre past its stop
  // (the joint limit is soft): no "-0.000 m" in the reason.
  const double shown = std::abs(opening) < 0.0005 ? 0.0 : opening;
  return {check, open == want_open, fmt::format("{} is open by {:.3f} m", name, shown)};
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
          } else if constexpr (std::is_same_v<T, scenario::NotPresentCheck>) {
            return NotPresent(world, data, spec);
          } else if constexpr (std::is_same_v<T, scenario::StackCheck>) {
            return Stack(world, data, spec);
          } else if constexpr (std::is_same_v<T, scenario::RobotAtCheck>) {
            return RobotAt(world, data, spec);
          } else {
            switch (spec.kind) {
              case scenario::ObjectStateKind::kHeld:
                return Held(world, data, spec.object);
              case scenario::ObjectStateKind::kUpright:
                return Upright(world, data, spec.object);
              case scenario::ObjectStateKind::kNotMoved:
                return NotMoved(world, data, spec.object);
              case scenario::ObjectStateKind::kOnFloor:
                break;
            }
            return OnFloorCheck(world, data, spec.object);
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

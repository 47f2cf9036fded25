#include "roboflow/world/changes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "roboflow/core/data_pages.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/world/mjcf.h"
#include "roboflow/world/placement.h"

namespace roboflow::world {
namespace {

using scenario::Furniture;
using scenario::Object;

// A container tipped by more than about 1 degree has no floor to stand on.
constexpr double kUprightCos = 0.9998;

// The surface's frame now: drawers carry theirs along their slide.
PlanarPose CurrentFrame(const ComposedWorld& world, const mjData* data, const SurfaceEntry& surface) {
  PlanarPose frame = surface.geometry.frame;
  if (const DrawerEntry* drawer = world.index.FindDrawer(surface.geometry.name)) {
    const double opening = data->qpos[drawer->qpos_adr];
    frame.x += opening * std::cos(frame.yaw);
    frame.y += opening * std::sin(frame.yaw);
  }
  return frame;
}

// An object as it stands in `data`, for the placement rule: the box around
// its bounding box in the frame turned by its heading (for an upright object
// that is its bounding box, as the composer saw it; for a tipped one a box
// that still contains it).
Occupant OccupantNow(const mjData* data, const ObjectEntry& object) {
  const ObjectPose pose = CurrentPose(data, object);
  const std::array<double, 3>& p = pose.p_W;
  mjtNum R_WB[9];
  mju_quat2Mat(R_WB, pose.q_W.data());
  const double heading = std::atan2(R_WB[3], R_WB[0]);
  const double c = std::cos(heading), s = std::sin(heading);
  // Rows of the body's rotation in the heading frame H: R_HB = Rz(-heading) R_WB.
  const std::array<std::array<double, 3>, 3> R_HB = {{
      {c * R_WB[0] + s * R_WB[3], c * R_WB[1] + s * R_WB[4], c * R_WB[2] + s * R_WB[5]},
      {-s * R_WB[0] + c * R_WB[3], -s * R_WB[1] + c * R_WB[4], -s * R_WB[2] + c * R_WB[5]},
      {R_WB[6], R_WB[7], R_WB[8]},
  }};
  std::array<double, 3> half{};
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = 0; j < 3; ++j) half[i] += std::abs(R_HB[i][j]) * object.geometry.size[j] / 2;
  }
  Occupant occupant;
  occupant.name = object.name;
  occupant.box = {{p[0], p[1]}, heading, {half[0], half[1]}, p[2] - half[2], p[2] + half[2]};
  occupant.container = object.geometry.container;
  occupant.interior = object.geometry.interior;
  occupant.inner_floor = object.geometry.inner_floor;
  occupant.upright = R_WB[8] >= kUprightCos;
  occupant.height_tolerance = kSettledHeightTolerance;
  return occupant;
}

ChangeResult Fail(ChangeStatus status, std::string message) { return {status, std::move(message)}; }

// An item put down inside the robot would be thrown out by the solver (or
// jam an arm): what the robot's body occupies is taken, like another
// object's spot. Deeper than this counts; touching does not.
constexpr double kRobotOverlap = 0.005;  // m

// The robot link deepest inside `body` in `state`, e.g. "base_link (0.212 m
// deep)"; empty when none is. On a copy: kinematics normalizes the free
// joints' quaternions, and the caller's state must stay as it set it.
// The body among `others` that `body` overlaps deepest (more than
// kRobotOverlap) in `state`, as "name (0.012 m deep)"; "" when none does.
template <typename IsOther>
std::string DeepestOverlap(const ComposedWorld& world, const mjData* state, int body, IsOther is_other) {
  // Only what kinematics and collision read: mj_copyData would copy (and
  // make resident) the whole arena, njmax-sized constraint arrays included,
  // and a full mjData would zero them (core/data_pages.h).
  core::CollisionScratch scratch = core::MakeCollisionScratch(*world.model);
  const mjModel* m = &scratch.model;
  mjData* data = scratch.data.get();
  mju_copy(data->qpos, state->qpos, m->nq);
  mju_copy(data->mocap_pos, state->mocap_pos, 3 * m->nmocap);
  mju_copy(data->mocap_quat, state->mocap_quat, 4 * m->nmocap);
  mj_kinematics(m, data);
  mj_collision(m, data);
  double deepest = -kRobotOverlap;
  int hit = -1;
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& contact = data->contact[i];
    const int b1 = m->geom_bodyid[contact.geom1], b2 = m->geom_bodyid[contact.geom2];
    const int other = b1 == body ? b2 : (b2 == body ? b1 : -1);
    if (other < 0 || !is_other(other)) continue;
    if (contact.dist < deepest) {
      deepest = contact.dist;
      hit = other;
    }
  }
  if (hit < 0) return "";
  const char* name = mj_id2name(m, mjOBJ_BODY, hit);
  return fmt::format("{} ({:.3f} m deep)", name != nullptr ? name : "a body", -deepest);
}

std::string RobotLinkInside(const ComposedWorld& world, const mjData* state, int body) {
  if (world.robot_body_count == 0) return "";
  return DeepestOverlap(world, state, body,
                        [&world](int other) { return other >= 1 && other <= world.robot_body_count; });
}

// Whether an object's centre lies in a drawer as it is now: within the
// floor's usable area, above the floor and below the cabinet's top or the
// floor of the drawer above (the rule of the `inside` goal check).
bool LiesInDrawer(const ComposedWorld& world, const mjData* data, const DrawerEntry& drawer,
                  const std::array<double, 3>& p_W) {
  const SurfaceEntry* floor = world.index.FindSurface(drawer.name);
  if (floor == nullptr) return false;
  const SurfaceGeometry& g = floor->geometry;
  const PlanarPose frame = CurrentFrame(world, data, *floor);
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  const double dx = p_W[0] - frame.x, dy = p_W[1] - frame.y;
  const double local_x = c * dx + s * dy - g.center[0], local_y = -s * dx + c * dy - g.center[1];
  double top = g.top_z + 1.0;
  if (const FurnitureEntry* cabinet = world.index.FindFurniture(drawer.furniture)) top = cabinet->size[2];
  for (const DrawerEntry& other : world.index.drawers) {
    if (other.furniture != drawer.furniture || other.name == drawer.name) continue;
    const SurfaceEntry* above = world.index.FindSurface(other.name);
    if (above != nullptr && above->geometry.top_z > g.top_z) top = std::min(top, above->geometry.top_z);
  }
  return std::abs(local_x) <= g.half[0] && std::abs(local_y) <= g.half[1] && p_W[2] >= g.top_z &&
         p_W[2] <= top;
}

}  // namespace

void ResetToInitialState(const ComposedWorld& world, mjData* data) {
  const mjModel* m = world.model.get();
  mj_resetData(m, data);
  // mj_resetData zeroes the whole arena; the constraint arrays need not be
  // resident until MuJoCo writes them (core/data_pages.h).
  core::ReleaseZeroConstraintPages(m, data);
  for (int i = 0; i < m->nq && static_cast<size_t>(i) < world.initial_qpos.size(); ++i) {
    data->qpos[i] = world.initial_qpos[static_cast<size_t>(i)];
  }
  for (int i = 0; i < m->nu && static_cast<size_t>(i) < world.initial_ctrl.size(); ++i) {
    data->ctrl[i] = world.initial_ctrl[static_cast<size_t>(i)];
  }
  mj_forward(m, data);
}

ChangeResult MoveObject(const ComposedWorld& world, mjData* data, std::string_view name,
                        const scenario::Placement& placement, double yaw) {
  const ObjectEntry* object = world.index.FindObject(name);
  if (object == nullptr)
    return Fail(ChangeStatus::kUnknownItem, fmt::format("no object '{}' in the world", name));
  PlacementRequest request;
  request.size = object->geometry.size;
  request.yaw = yaw;
  const auto* on = std::get_if<scenario::OnSurface>(&placement);
  if (on != nullptr) {
    const SurfaceEntry* surface = world.index.FindSurface(on->surface);
    if (surface == nullptr) {
      return Fail(ChangeStatus::kUnknownSurface, fmt::format("no surface '{}' in the world", on->surface));
    }
    if (surface->reserved) {
      const FurnitureEntry* furniture = world.index.FindFurniture(surface->furniture);
      if (furniture != nullptr && furniture->mocap_id >= 0 &&
          data->mocap_pos[3 * furniture->mocap_id] > kParkingX / 2) {
        return Fail(
            ChangeStatus::kUnknownSurface,
            fmt::format("surface '{}' is not in the world yet (its place event has not fired)", on->surface));
      }
    }
    request.surface = &surface->geometry;
    request.X_WS = CurrentFrame(world, data, *surface);
    request.at = on->at;
  } else if (const auto* at = std::get_if<scenario::AtPosition>(&placement)) {
    request.bottom_W = at->pos;
  } else {
    return Fail(ChangeStatus::kDoesNotFit, fmt::format("'{}' cannot be attached to furniture", name));
  }
  std::vector<Occupant> occupants;
  for (const ObjectEntry& other : world.index.objects) {
    if (other.name != object->name) occupants.push_back(OccupantNow(data, other));
  }
  const PlacementOutcome outcome = Rest(request, occupants);
  switch (outcome.status) {
    case PlacementStatus::kOk:
      break;
    case PlacementStatus::kDoesNotFit:
      return Fail(ChangeStatus::kDoesNotFit,
                  fmt::format("'{}' does not fit on '{}' at [{:.3g}, {:.3g}] ({:.3g} m past the edge)", name,
                              on->surface, on->at[0], on->at[1], outcome.overhang));
    case PlacementStatus::kBlocked:
      return Fail(ChangeStatus::kOccupied,
                  fmt::format("the spot for '{}' is taken by '{}'", name, outcome.blocker));
  }
  const ObjectPose before = CurrentPose(data, *object);
  SetPose(data, *object, outcome.p_W, YawQuat(outcome.yaw_W));
  if (const std::string link = RobotLinkInside(world, data, object->body_id); !link.empty()) {
    SetPose(data, *object, before.p_W, before.q_W);
    return Fail(ChangeStatus::kOccupied,
                fmt::format("the spot for '{}' is taken by the robot: its {} is inside it", name, link));
  }
  return {};
}

ChangeResult SetDrawerOpening(const ComposedWorld& world, mjData* data, std::string_view name,
                              double opening) {
  const DrawerEntry* drawer = world.index.FindDrawer(name);
  if (drawer == nullptr || drawer->qpos_adr < 0) {
    return Fail(ChangeStatus::kUnknownItem, fmt::format("no drawer '{}' in the world", name));
  }
  if (opening < 0.0 || opening > drawer->travel + 1e-9) {
    return Fail(ChangeStatus::kDoesNotFit,
                fmt::format("{} opens 0..{:.3f} m, not {}", name, drawer->travel, opening));
  }
  // What lies in the drawer goes with it, as when a person pulls it.
  std::vector<const ObjectEntry*> carried;
  for (const ObjectEntry& object : world.index.objects) {
    if (object.fixed || IsOffStage(world, data, object.name)) continue;
    if (LiesInDrawer(world, data, *drawer, CurrentPose(data, object).p_W)) carried.push_back(&object);
  }
  const double before = data->qpos[drawer->qpos_adr];
  const double delta = opening - before;
  const PlanarPose frame = CurrentFrame(world, data, *world.index.FindSurface(drawer->name));
  std::vector<ObjectPose> carried_before;
  data->qpos[drawer->qpos_adr] = opening;
  data->qvel[drawer->dof_adr] = 0.0;
  for (const ObjectEntry* object : carried) {
    const ObjectPose pose = CurrentPose(data, *object);
    carried_before.push_back(pose);
    SetPose(
        data, *object,
        {pose.p_W[0] + delta * std::cos(frame.yaw), pose.p_W[1] + delta * std::sin(frame.yaw), pose.p_W[2]},
        pose.q_W);
  }
  auto undo = [&] {
    data->qpos[drawer->qpos_adr] = before;
    for (size_t i = 0; i < carried.size(); ++i)
      SetPose(data, *carried[i], carried_before[i].p_W, carried_before[i].q_W);
  };
  // The drawer and what it carries must not end inside the robot, nor the
  // drawer inside another object (one standing in front of it).
  std::vector<int> moved_bodies{drawer->body_id};
  for (const ObjectEntry* object : carried) moved_bodies.push_back(object->body_id);
  for (const int body : moved_bodies) {
    if (const std::string link = RobotLinkInside(world, data, body); !link.empty()) {
      undo();
      return Fail(ChangeStatus::kOccupied,
                  fmt::format("{} cannot open to {} m: the robot is in the way, its {} would be inside it",
                              name, opening, link));
    }
  }
  const std::string blocker = DeepestOverlap(world, data, drawer->body_id, [&](int other) {
    for (const ObjectEntry& object : world.index.objects) {
      if (object.body_id != other) continue;
      return std::none_of(carried.begin(), carried.end(), [&](const ObjectEntry* c) { return c == &object; });
    }
    return false;
  });
  if (!blocker.empty()) {
    undo();
    return Fail(ChangeStatus::kOccupied,
                fmt::format("{} cannot open to {} m: {} is in the way", name, opening, blocker));
  }
  return {};
}

ChangeResult ApplyEventAction(const ComposedWorld& world, mjData* data, const scenario::EventAction& action) {
  if (const auto* move = std::get_if<scenario::MoveAction>(&action)) {
    return MoveObject(world, data, move->object, move->placement, move->yaw);
  }
  if (const auto* drawer = std::get_if<scenario::SetDrawerAction>(&action)) {
    return SetDrawerOpening(world, data, drawer->furniture + "." + drawer->part, drawer->opening);
  }
  const auto& place = std::get<scenario::PlaceAction>(action);
  if (const auto* object = std::get_if<Object>(&place.item)) {
    return MoveObject(world, data, object->name, object->placement, object->yaw);
  }
  const auto& furniture = std::get<Furniture>(place.item);
  const FurnitureEntry* entry = world.index.FindFurniture(furniture.name);
  if (entry == nullptr) {
    return Fail(ChangeStatus::kUnknownItem, fmt::format("no furniture '{}' in the world", furniture.name));
  }
  if (entry->mocap_id < 0) {
    return Fail(ChangeStatus::kNotMovable,
                fmt::format("furniture '{}' is welded to the world", furniture.name));
  }
  const auto quat = YawQuat(entry->pose.yaw);
  mjtNum* p = data->mocap_pos + 3 * entry->mocap_id;
  mjtNum* q = data->mocap_quat + 4 * entry->mocap_id;
  const std::array<mjtNum, 7> parked = {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
  p[0] = entry->pose.x, p[1] = entry->pose.y, p[2] = 0.0;
  for (int i = 0; i < 4; ++i) q[i] = quat[static_cast<size_t>(i)];
  if (const std::string link = RobotLinkInside(world, data, entry->body_id); !link.empty()) {
    for (int i = 0; i < 3; ++i) p[i] = parked[static_cast<size_t>(i)];
    for (int i = 0; i < 4; ++i) q[i] = parked[static_cast<size_t>(3 + i)];
    return Fail(
        ChangeStatus::kOccupied,
        fmt::format("the spot for '{}' is taken by the robot: its {} is inside it", furniture.name, link));
  }
  return {};
}

std::optional<ObjectPose> GetObjectPose(const ComposedWorld& world, const mjData* data,
                                        std::string_view name) {
  const ObjectEntry* object = world.index.FindObject(name);
  if (object == nullptr) return std::nullopt;
  return CurrentPose(data, *object);
}

ObjectPose CurrentPose(const mjData* data, const ObjectEntry& object) {
  if (object.fixed) {
    const mjtNum* p = data->mocap_pos + 3 * object.mocap_id;
    const mjtNum* q = data->mocap_quat + 4 * object.mocap_id;
    return ObjectPose{{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
  }
  const mjtNum* q = data->qpos + object.qpos_adr;
  return ObjectPose{{q[0], q[1], q[2]}, {q[3], q[4], q[5], q[6]}};
}

void SetPose(mjData* data, const ObjectEntry& object, const std::array<double, 3>& p_W,
             const std::array<double, 4>& q_W) {
  if (object.fixed) {
    for (int i = 0; i < 3; ++i) data->mocap_pos[3 * object.mocap_id + i] = p_W[static_cast<size_t>(i)];
    for (int i = 0; i < 4; ++i) data->mocap_quat[4 * object.mocap_id + i] = q_W[static_cast<size_t>(i)];
    return;
  }
  mjtNum* q = data->qpos + object.qpos_adr;
  for (int i = 0; i < 3; ++i) q[i] = p_W[static_cast<size_t>(i)];
  for (int i = 0; i < 4; ++i) q[3 + i] = q_W[static_cast<size_t>(i)];
  for (int i = 0; i < 6; ++i) data->qvel[object.dof_adr + i] = 0;
}

bool IsOffStage(const ComposedWorld& world, const mjData* data, std::string_view name) {
  const ObjectEntry* object = world.index.FindObject(name);
  if (object == nullptr) return false;
  const ObjectPose pose = CurrentPose(data, *object);
  return pose.p_W[0] > kParkingX / 2 && pose.p_W[1] > kParkingY / 2;
}

void WriteStandalone(const ComposedWorld& world, const std::filesystem::path& path) {
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::filesystem::create_directories(folder);
  auto write = [](const std::filesystem::path& file, const std::string& contents) {
    std::ofstream stream(file, std::ios::binary | std::ios::trunc);
    stream.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    if (!stream) throw std::runtime_error("cannot write " + file.string());
  };
  for (const core::VirtualFile& file : world.files) {
    if (file.name == path.filename().string()) {
      throw std::runtime_error(fmt::format("{} would overwrite the model's own file {}; choose another name",
                                           path.string(), file.name));
    }
  }
  // The standalone file starts in the scenario's initial state: a keyframe
  // (the compiled model has none, its nq is only known after compiling).
  std::string mjcf = world.mjcf;
  const size_t end = mjcf.rfind("</mujoco>");
  if (end != std::string::npos) {
    std::string qpos, ctrl;
    for (double value : world.initial_qpos) qpos += (qpos.empty() ? "" : " ") + FormatNumber(value);
    for (double value : world.initial_ctrl) ctrl += (ctrl.empty() ? "" : " ") + FormatNumber(value);
    Element keyframe("keyframe");
    Element& key = keyframe.Add("key");
    key.Set("name", "initial").Set("qpos", qpos);
    if (!ctrl.empty()) key.Set("ctrl", ctrl);
    mjcf.insert(end, keyframe.ToXml(1));
  }
  write(path, mjcf);
  for (const core::VirtualFile& file : world.files) write(folder / file.name, file.contents);
}

}  // namespace roboflow::world

#include "roboflow/scenario/scenario.h"

#include <fmt/format.h>

namespace roboflow::scenario {
namespace {

// PR2 tuck_arms action poses (models/pr2/pr2_kinematics.yaml, source S8).
constexpr ArmJoints kLeftTucked{0.06024, 1.248526, 1.789070, -1.683386, -1.7343417, -0.0962141, -0.0864407};
constexpr ArmJoints kRightTucked{-0.023593, 1.1072800, -1.5566882, -2.124408, -1.4175, -1.8417, 0.21436};
constexpr ArmJoints kLeftUntucked{0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};
constexpr ArmJoints kRightUntucked{-0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};

struct NamedColor {
  std::string_view name;
  Rgb rgb;
};
// Saturated enough that colour segmentation of rendered images separates them.
constexpr std::array<NamedColor, 9> kColors{{
    {"red", {0.85, 0.10, 0.10}},
    {"green", {0.10, 0.70, 0.20}},
    {"blue", {0.10, 0.25, 0.85}},
    {"yellow", {0.95, 0.85, 0.10}},
    {"white", {0.95, 0.95, 0.95}},
    {"black", {0.05, 0.05, 0.05}},
    {"orange", {0.95, 0.50, 0.10}},
    {"purple", {0.55, 0.20, 0.70}},
    {"gray", {0.50, 0.50, 0.50}},
}};

template <typename T>
const T* FindByName(const std::vector<T>& items, std::string_view name) {
  for (const T& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}

}  // namespace

std::array<ArmJoints, 2> ArmJointPositions(const ArmsSetting& arms) {
  if (const auto* preset = std::get_if<ArmPreset>(&arms)) {
    if (*preset == ArmPreset::kTucked) return {kLeftTucked, kRightTucked};
    return {kLeftUntucked, kRightUntucked};
  }
  const auto& joints = std::get<ExplicitArms>(arms);
  return {joints.left, joints.right};
}

std::vector<std::string> PartsOf(const Furniture& furniture) {
  std::vector<std::string> parts;
  if (const auto* cabinet = std::get_if<CabinetSpec>(&furniture.spec)) {
    for (int i = 1; i <= cabinet->drawers; ++i) parts.push_back(fmt::format("drawer_{}", i));
  }
  return parts;
}

const Furniture* FindFurniture(const Scenario& scenario, std::string_view name) {
  return FindByName(scenario.furniture, name);
}

const Object* FindObject(const Scenario& scenario, std::string_view name) {
  return FindByName(scenario.objects, name);
}

const Location* FindLocation(const Scenario& scenario, std::string_view name) {
  return FindByName(scenario.locations, name);
}

std::vector<PlacedItem> ReservedItems(const Scenario& scenario) {
  std::vector<PlacedItem> items;
  for (const Event& event : scenario.events) {
    if (const auto* place = std::get_if<PlaceAction>(&event.action)) items.push_back(place->item);
  }
  return items;
}

std::string_view FurnitureTypeName(FurnitureType type) {
  switch (type) {
    case FurnitureType::kTable:
      return "table";
    case FurnitureType::kCabinet:
      return "cabinet";
    case FurnitureType::kTrashCan:
      return "trash_can";
    case FurnitureType::kObstacle:
      return "obstacle";
    case FurnitureType::kWall:
      return "wall";
  }
  return "furniture";
}

std::string_view ObjectStateKindName(ObjectStateKind kind) {
  switch (kind) {
    case ObjectStateKind::kHeld:
      return "held";
    case ObjectStateKind::kUpright:
      return "upright";
    case ObjectStateKind::kOnFloor:
      return "on_floor";
    case ObjectStateKind::kNotMoved:
      return "not_moved";
  }
  return "object state";
}

std::string_view ObjectTypeName(ObjectType type) {
  switch (type) {
    case ObjectType::kBlock:
      return "block";
    case ObjectType::kBox:
      return "box";
    case ObjectType::kCup:
      return "cup";
    case ObjectType::kBottle:
      return "bottle";
    case ObjectType::kMesh:
      return "mesh";
    case ObjectType::kMarker:
      return "marker";
  }
  return "object";
}

std::optional<Rgb> ColorByName(std::string_view name) {
  for (const NamedColor& color : kColors) {
    if (color.name == name) return color.rgb;
  }
  return std::nullopt;
}

}  // namespace roboflow::scenario

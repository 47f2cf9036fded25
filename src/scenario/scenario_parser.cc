// Reading and validating *.scenario.yaml files (docs/scenarios.md §1).
//
// Parsing runs in two passes: the first reads every section into the typed
// structs (types, ranges, names), the second checks the references between
// items once every name is known, so an item may refer to one written later.
// Diagnostics are sorted into file order at the end.

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <span>

#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include "parse_util.h"
#include "roboflow/core/files.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/yaml/reader.h"

namespace roboflow::scenario {
namespace {

namespace fs = std::filesystem;
using yaml::Context;
using yaml::MapReader;

using core::pr2::kHeadPan;
using core::pr2::kHeadTilt;
using core::pr2::kTorsoLift;
constexpr int kMaxDrawers = 8;

// "shoulder_pan" for shoulder_pan_joint: how error messages name an arm joint.
std::string_view JointWord(const core::pr2::JointRange& range) {
  std::string_view word = range.joint;
  word.remove_suffix(std::string_view("_joint").size());
  return word;
}

constexpr std::string_view kColorList = "red, green, blue, yellow, white, black, orange, purple, gray";

// Default colours: light wood for furniture, off-white for walls.
constexpr Rgb kFurnitureColor{0.62, 0.50, 0.38};
constexpr Rgb kWallColor{0.90, 0.90, 0.88};
constexpr Rgb kDefaultObjectColor{0.5, 0.5, 0.5};

std::string FormatNumbers(std::span<const double> values) {
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i) text += fmt::format("{}{}", i == 0 ? "" : ", ", values[i]);
  return text + "]";
}

std::optional<FurnitureType> FurnitureTypeFromName(std::string_view name) {
  for (FurnitureType type : {FurnitureType::kTable, FurnitureType::kCabinet, FurnitureType::kTrashCan,
                             FurnitureType::kObstacle, FurnitureType::kWall}) {
    if (FurnitureTypeName(type) == name) return type;
  }
  return std::nullopt;
}

std::optional<ObjectType> ObjectTypeFromName(std::string_view name) {
  for (ObjectType type : {ObjectType::kBlock, ObjectType::kBox, ObjectType::kCup, ObjectType::kBottle,
                          ObjectType::kMesh, ObjectType::kMarker}) {
    if (ObjectTypeName(type) == name) return type;
  }
  return std::nullopt;
}

// A valid after_node target: "node" (main graph), "graph/node" or
// "import.graph/node".
bool IsNodeReference(std::string_view text) {
  const size_t slash = text.find('/');
  if (slash == std::string_view::npos) return yaml::IsIdentifier(text);
  std::string_view graph = text.substr(0, slash);
  std::string_view node = text.substr(slash + 1);
  if (!yaml::IsIdentifier(node)) return false;
  const size_t dot = graph.find('.');
  if (dot == std::string_view::npos) return yaml::IsIdentifier(graph);
  return yaml::IsIdentifier(graph.substr(0, dot)) && yaml::IsIdentifier(graph.substr(dot + 1));
}

std::string Article(std::string_view word) {
  const bool vowel = !word.empty() && std::string_view("aeiou").find(word.front()) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", word);
}

// What a name stands for, for cross references.
struct NameEntry {
  enum class Kind { kFurniture, kObject } kind;
  std::string type;  // "table", "block", ...
  bool reserved = false;
  SourceLocation location;
};

class ScenarioParser {
 public:
  ScenarioParser(const fs::path& file, core::DiagnosticSink& sink)
      : file_(file), context_{file.string(), &sink, "scenario"}, sink_(sink) {}

  std::optional<Scenario> Parse(const YAML::Node& root);

 private:
  // ------------------------------------------------------- first pass
  void ParseRobot(const YAML::Node& node);
  void ParseArms(const YAML::Node& node);
  void ParseWorld(const YAML::Node& node);
  std::optional<PlacedItem> ParseItem(const YAML::Node& node, bool furniture_allowed, bool object_allowed,
                                      bool reserved);
  std::optional<Furniture> ParseFurniture(const YAML::Node& node, MapReader& reader, FurnitureType type,
                                          const std::string& name);
  std::optional<Object> ParseObject(const YAML::Node& node, MapReader& reader, ObjectType type,
                                    const std::string& name);
  // fixed, mass, density (false when one is wrong, with the error reported).
  bool ParseDynamics(MapReader& reader, ObjectType type, bool attached, Object& object);
  std::optional<Placement> ParsePlacement(const YAML::Node& node, MapReader& reader, const std::string& label,
                                          bool attach_allowed);
  std::optional<Rgb> ParseColor(const YAML::Node& node);
  std::optional<std::array<double, 3>> ParseSize(const YAML::Node& node);
  void ParseLocations(const YAML::Node& node);
  void ParseRandomize(const YAML::Node& node);
  void ParseEvents(const YAML::Node& node);
  std::optional<Event> ParseEvent(const YAML::Node& node);
  void ParseGoal(const YAML::Node& node);
  std::optional<GoalCheck> ParseGoalCheck(const YAML::Node& node);
  // A drawer named `cabinet.drawer_N` (set_drawer events, drawer goals):
  // the furniture and part; false, with an error at `node`, when not.
  bool ReadDrawerName(const YAML::Node& node, std::string& furniture, std::string& part);
  void ParseExpect(const YAML::Node& node);
  void ParseLimits(const YAML::Node& node);
  void ParseCameras(const YAML::Node& node);
  bool RegisterName(const std::string& name, const YAML::Node& name_node, NameEntry entry);

  // ------------------------------------------------------ second pass
  void CheckReferences();
  void CheckSurface(const OnSurface& surface);
  // A drawer named as a surface or container, "cabinet.drawer_N": nullopt
  // when `name` is not of that form, else whether it names a drawer of this
  // scenario (an error is reported when not).
  std::optional<bool> CheckDrawerName(const std::string& name, const SourceLocation& where);
  void CheckAttached(const std::string& marker, const Attached& attached);
  // Whether `furniture.part` names a drawer of this scenario (an error,
  // started by `role`, when not).
  bool CheckDrawerPart(std::string_view role, const std::string& furniture, const std::string& part,
                       const SourceLocation& where);
  // Unknown names in goal checks and move events are warnings: the run can
  // still go ahead (a check on an absent object simply does not hold).
  const NameEntry* LookUpObject(const std::string& name, const SourceLocation& where, std::string_view role,
                                bool unknown_is_error);
  void CheckGoalCheck(const GoalCheck& check, const std::vector<SourceLocation>& where);
  const Object* FindAnyObject(const std::string& name) const;

  fs::path file_;
  Context context_;
  core::DiagnosticSink& sink_;
  Scenario scenario_;
  std::map<std::string, NameEntry, std::less<>> names_;
  // Locations of the two names of each goal check.
  std::vector<std::vector<SourceLocation>> goal_name_locations_;  // per check, one per name
  std::map<int, SourceLocation> marker_ids_;                      // id -> where it was first used
};

std::optional<Scenario> ScenarioParser::Parse(const YAML::Node& root) {
  if (!detail::CheckKindAndVersion(root, context_, "roboflow_scenario", "scenario")) return std::nullopt;
  scenario_.file = file_;
  MapReader top(root, context_, "the scenario");
  top.Optional("roboflow_scenario");
  if (auto node = top.Required("name")) {
    if (auto name = detail::ReadName(*node, context_, "scenario name")) scenario_.name = *name;
  }
  if (auto node = top.Optional("description")) {
    if (auto text = yaml::ReadString(*node, context_, "description")) scenario_.description = *text;
  }
  if (auto node = top.Optional("seed")) {
    if (auto seed = yaml::ReadInt(*node, context_, "seed")) {
      if (*seed < 0) {
        context_.Error(*node, fmt::format("seed must be a non-negative integer, not {}", *seed));
      } else {
        scenario_.seed = static_cast<std::uint64_t>(*seed);
      }
    }
  }
  if (auto node = top.Optional("robot")) ParseRobot(*node);
  if (auto node = top.Optional("world")) ParseWorld(*node);
  if (auto node = top.Optional("locations")) ParseLocations(*node);
  // Events before randomize and goal so that names of placed items are known.
  std::optional<YAML::Node> randomize = top.Optional("randomize");
  if (auto node = top.Optional("events")) ParseEvents(*node);
  if (randomize) ParseRandomize(*randomize);
  if (auto node = top.Optional("goal")) ParseGoal(*node);
  if (auto node = top.Optional("expect")) ParseExpect(*node);
  if (auto node = top.Optional("limits")) ParseLimits(*node);
  if (auto node = top.Optional("cameras")) ParseCameras(*node);
  top.Finish();
  if (sink_.has_errors()) return std::nullopt;
  CheckReferences();
  if (sink_.has_errors()) return std::nullopt;
  return std::move(scenario_);
}

// ------------------------------------------------------------------ robot

void ScenarioParser::ParseRobot(const YAML::Node& node) {
  Robot& robot = scenario_.robot;
  robot.location = context_.Where(node);
  MapReader reader(node, context_, "robot");
  if (!reader.ok()) return;
  if (auto value = reader.Optional("base")) {
    if (auto base = yaml::ReadArray<3>(*value, context_, "base")) robot.base = *base;
  }
  if (auto value = reader.Optional("torso")) {
    if (auto torso = detail::ReadInRange(*value, context_, "torso", kTorsoLift.lower, kTorsoLift.upper, " m"))
      robot.torso = *torso;
  }
  if (auto value = reader.Optional("arms")) ParseArms(*value);
  if (auto value = reader.Optional("head")) {
    if (auto head = yaml::ReadArray<2>(*value, context_, "head")) {
      if (auto pan = detail::ReadInRange((*value)[0], context_, "head pan", kHeadPan.lower, kHeadPan.upper,
                                         " rad")) {
        robot.head_pan = *pan;
      }
      if (auto tilt = detail::ReadInRange((*value)[1], context_, "head tilt", kHeadTilt.lower,
                                          kHeadTilt.upper, " rad")) {
        robot.head_tilt = *tilt;
      }
    }
  }
  reader.Finish();
}

void ScenarioParser::ParseArms(const YAML::Node& node) {
  if (node.IsScalar()) {
    if (auto preset = detail::ReadChoice(node, context_, "arms", {"tucked", "untucked"})) {
      scenario_.robot.arms = *preset == "tucked" ? ArmPreset::kTucked : ArmPreset::kUntucked;
    }
    return;
  }
  if (!node.IsMap()) {
    context_.Error(node, "arms must be tucked | untucked | {left: [7 joints], right: [7 joints]}");
    return;
  }
  MapReader reader(node, context_, "arms");
  ExplicitArms arms;
  bool ok = true;
  auto read_arm = [&](core::pr2::Arm arm, ArmJoints& joints) {
    const std::string_view side = core::pr2::ArmName(arm);
    std::optional<YAML::Node> value = reader.Required(side);
    if (!value) {
      ok = false;
      return;
    }
    std::optional<ArmJoints> read = yaml::ReadArray<7>(*value, context_, fmt::format("arms.{}", side));
    if (!read) {
      ok = false;
      return;
    }
    for (size_t i = 0; i < 7; ++i) {
      const core::pr2::JointRange& range = core::pr2::ArmRanges(arm)[i];
      if (!range.Contains((*read)[i])) {
        context_.Error((*value)[i],
                       fmt::format("arms.{} joint {} ({}) must be within {}..{} rad, not {}", side, i + 1,
                                   JointWord(range), range.lower, range.upper, (*read)[i]));
        ok = false;
      }
    }
    joints = *read;
  };
  read_arm(core::pr2::Arm::kLeft, arms.left);
  read_arm(core::pr2::Arm::kRight, arms.right);
  reader.Finish();
  if (ok) scenario_.robot.arms = arms;
}

// ------------------------------------------------------------------ world

void ScenarioParser::ParseWorld(const YAML::Node& node) {
  MapReader reader(node, context_, "world");
  if (!reader.ok()) return;
  auto read_list = [&](std::string_view key, bool furniture) {
    std::optional<YAML::Node> list = reader.Optional(key);
    if (!list) return;
    if (!list->IsSequence()) {
      context_.Error(*list, fmt::format("world.{} must be a list", key));
      return;
    }
    for (const YAML::Node& item : *list) {
      std::optional<PlacedItem> parsed = ParseItem(item, furniture, !furniture, false);
      if (!parsed) continue;
      if (furniture) {
        scenario_.furniture.push_back(std::get<Furniture>(std::move(*parsed)));
      } else {
        scenario_.objects.push_back(std::get<Object>(std::move(*parsed)));
      }
    }
  };
  read_list("furniture", true);
  read_list("objects", false);
  reader.Finish();
}

std::optional<PlacedItem> ScenarioParser::ParseItem(const YAML::Node& node, bool furniture_allowed,
                                                    bool object_allowed, bool reserved) {
  const std::string peeked = detail::PeekScalar(node, "name");
  const std::string noun = furniture_allowed && !object_allowed   ? "furniture item"
                           : object_allowed && !furniture_allowed ? "object"
                                                                  : "placed item";
  const std::string label = peeked.empty() ? noun : fmt::format("{} '{}'", noun, peeked);
  MapReader reader(node, context_, label);
  if (!reader.ok()) return std::nullopt;
  std::optional<YAML::Node> type_node = reader.Required("type");
  if (!type_node) return std::nullopt;
  std::optional<std::string> type_name = yaml::ReadString(*type_node, context_, "type");
  if (!type_name) return std::nullopt;
  std::optional<FurnitureType> furniture_type = FurnitureTypeFromName(*type_name);
  std::optional<ObjectType> object_type = ObjectTypeFromName(*type_name);
  if (!(furniture_allowed && furniture_type) && !(object_allowed && object_type)) {
    std::string expected;
    if (furniture_allowed) expected += "table, cabinet, trash_can, obstacle, wall";
    if (object_allowed)
      expected += fmt::format("{}block, box, cup, bottle, mesh, marker", expected.empty() ? "" : ", ");
    std::string hint;
    if (furniture_type) hint = " (furniture goes under world.furniture)";
    if (object_type) hint = " (objects go under world.objects)";
    context_.Error(*type_node, fmt::format("unknown {} type '{}' (expected one of: {}){}", noun, *type_name,
                                           expected, hint));
    return std::nullopt;
  }
  std::optional<YAML::Node> name_node = reader.Required("name");
  if (!name_node) return std::nullopt;
  std::optional<std::string> name = detail::ReadName(*name_node, context_, "name");
  if (!name) return std::nullopt;

  std::optional<PlacedItem> item;
  NameEntry entry;
  entry.type = *type_name;
  entry.reserved = reserved;
  entry.location = context_.Where(*name_node);
  if (furniture_allowed && furniture_type) {
    entry.kind = NameEntry::Kind::kFurniture;
    if (auto furniture = ParseFurniture(node, reader, *furniture_type, *name)) item = std::move(*furniture);
  } else {
    entry.kind = NameEntry::Kind::kObject;
    if (auto object = ParseObject(node, reader, *object_type, *name)) item = std::move(*object);
  }
  reader.Finish();
  if (!RegisterName(*name, *name_node, entry)) return std::nullopt;
  return item;
}

bool ScenarioParser::RegisterName(const std::string& name, const YAML::Node& name_node, NameEntry entry) {
  auto [it, inserted] = names_.emplace(name, entry);
  if (!inserted) {
    context_.Error(name_node, fmt::format("duplicate name '{}': already used by the {} at {}", name,
                                          it->second.type, detail::LineColumn(it->second.location)));
    return false;
  }
  return true;
}

std::optional<std::array<double, 3>> ScenarioParser::ParseSize(const YAML::Node& node) {
  std::optional<std::array<double, 3>> size = yaml::ReadArray<3>(node, context_, "size");
  if (!size) return std::nullopt;
  if (std::any_of(size->begin(), size->end(), [](double v) { return !(v > 0.0); })) {
    context_.Error(node,
                   fmt::format("size must be positive in every dimension, not {}", FormatNumbers(*size)));
    return std::nullopt;
  }
  if (std::any_of(size->begin(), size->end(), [](double v) { return v > detail::kMaxLength; })) {
    context_.Error(node, fmt::format("size must be at most {} m in every dimension, not {}",
                                     detail::kMaxLength, FormatNumbers(*size)));
    return std::nullopt;
  }
  return size;
}

std::optional<Rgb> ScenarioParser::ParseColor(const YAML::Node& node) {
  if (node.IsScalar()) {
    if (std::optional<Rgb> rgb = ColorByName(node.Scalar())) return rgb;
    context_.Error(node, fmt::format("unknown color '{}' (expected one of: {}; or [r, g, b] in 0..1)",
                                     node.Scalar(), kColorList));
    return std::nullopt;
  }
  if (!node.IsSequence()) {
    context_.Error(node, fmt::format("color must be a color name ({}) or [r, g, b] in 0..1", kColorList));
    return std::nullopt;
  }
  std::optional<Rgb> rgb = yaml::ReadArray<3>(node, context_, "color");
  if (!rgb) return std::nullopt;
  if (std::any_of(rgb->begin(), rgb->end(), [](double v) { return v < 0.0 || v > 1.0; })) {
    context_.Error(node, fmt::format("color components must be within 0..1, not {}", FormatNumbers(*rgb)));
    return std::nullopt;
  }
  return rgb;
}

std::optional<Furniture> ScenarioParser::ParseFurniture(const YAML::Node& node, MapReader& reader,
                                                        FurnitureType type, const std::string& name) {
  Furniture furniture;
  furniture.name = name;
  furniture.location = context_.Where(node);
  furniture.color = type == FurnitureType::kWall ? kWallColor : kFurnitureColor;
  bool ok = true;
  auto need = [&](auto value) {
    if (!value) ok = false;
    return value;
  };
  if (type == FurnitureType::kWall) {
    WallSpec wall;
    std::optional<YAML::Node> from_node = reader.Required("from");
    std::optional<YAML::Node> to_node = reader.Required("to");
    std::optional<YAML::Node> height_node = reader.Required("height");
    std::optional<YAML::Node> thickness_node = reader.Optional("thickness");
    if (from_node) {
      if (auto from = need(yaml::ReadArray<2>(*from_node, context_, "from"))) wall.from = *from;
    } else {
      ok = false;
    }
    if (to_node) {
      if (auto to = need(yaml::ReadArray<2>(*to_node, context_, "to"))) wall.to = *to;
    } else {
      ok = false;
    }
    double height = 0.0;
    if (height_node) {
      if (auto value = need(detail::ReadLength(*height_node, context_, "height"))) height = *value;
    } else {
      ok = false;
    }
    if (thickness_node) {
      if (auto value = need(detail::ReadLength(*thickness_node, context_, "thickness")))
        wall.thickness = *value;
    }
    const double dx = wall.to[0] - wall.from[0];
    const double dy = wall.to[1] - wall.from[1];
    const double length = std::hypot(dx, dy);
    if (ok && !(length > 0.0)) {
      context_.Error(*to_node,
                     fmt::format("wall '{}' has zero length: from and to are the same point", name));
      ok = false;
    }
    furniture.pos = {0.5 * (wall.from[0] + wall.to[0]), 0.5 * (wall.from[1] + wall.to[1])};
    furniture.yaw = std::atan2(dy, dx);
    furniture.size = {length, wall.thickness, height};
    furniture.spec = wall;
  } else {
    if (auto value = reader.Required("pos")) {
      if (auto pos = need(yaml::ReadArray<2>(*value, context_, "pos"))) furniture.pos = *pos;
    } else {
      ok = false;
    }
    if (auto value = reader.Optional("yaw")) {
      if (auto yaw = need(yaml::ReadDouble(*value, context_, "yaw"))) furniture.yaw = *yaw;
    }
    if (auto value = reader.Required("size")) {
      if (auto size = need(ParseSize(*value))) furniture.size = *size;
    } else {
      ok = false;
    }
    switch (type) {
      case FurnitureType::kTable:
        furniture.spec = TableSpec{};
        break;
      case FurnitureType::kCabinet: {
        CabinetSpec cabinet{1, {}};
        if (auto value = reader.Optional("drawers"); value && value->IsMap()) {
          // drawer_1 .. drawer_N with their openings at the start.
          std::map<int, double> openings;
          for (const auto& item : *value) {
            const std::string key = item.first.as<std::string>("");
            int k = 0;
            if (key.rfind("drawer_", 0) == 0 && key.size() > 7 &&
                key.find_first_not_of("0123456789", 7) == std::string::npos && key.size() < 10) {
              k = std::stoi(key.substr(7));
            }
            if (k < 1 || k > kMaxDrawers) {
              context_.Error(item.first,
                             fmt::format("drawers are drawer_1 .. drawer_{}, not '{}'", kMaxDrawers, key));
              ok = false;
              continue;
            }
            std::optional<double> opening = yaml::ReadDouble(item.second, context_, key);
            if (!opening) {
              ok = false;
            } else if (!(*opening >= 0.0 && *opening <= 1.0)) {
              context_.Error(item.second, fmt::format("{} opening must be within 0..1 m (0 = closed), not {}",
                                                      key, *opening));
              ok = false;
            } else {
              openings[k] = *opening;
            }
          }
          const int count = openings.empty() ? 0 : openings.rbegin()->first;
          if (ok && static_cast<int>(openings.size()) != count) {
            for (int k = 1; k <= count; ++k) {
              if (!openings.contains(k)) {
                context_.Error(*value, fmt::format("drawers lists drawer_{} but not drawer_{}: name every "
                                                   "drawer from drawer_1",
                                                   count, k));
                ok = false;
                break;
              }
            }
          }
          if (ok) {
            cabinet.drawers = count;
            for (const auto& [k, opening] : openings) cabinet.openings.push_back(opening);
          }
        } else if (value) {
          if (auto drawers = need(yaml::ReadInt(*value, context_, "drawers"))) {
            if (*drawers < 0 || *drawers > kMaxDrawers) {
              context_.Error(*value,
                             fmt::format("drawers must be within 0..{}, not {}", kMaxDrawers, *drawers));
              ok = false;
            } else {
              cabinet.drawers = static_cast<int>(*drawers);
            }
          }
        }
        furniture.spec = cabinet;
        break;
      }
      case FurnitureType::kTrashCan:
        furniture.spec = TrashCanSpec{};
        break;
      case FurnitureType::kObstacle:
        furniture.spec = ObstacleSpec{};
        break;
      case FurnitureType::kWall:
        break;
    }
  }
  if (auto value = reader.Optional("color")) {
    if (auto color = need(ParseColor(*value))) furniture.color = *color;
  }
  if (!ok) return std::nullopt;
  return furniture;
}

std::optional<Object> ScenarioParser::ParseObject(const YAML::Node& node, MapReader& reader, ObjectType type,
                                                  const std::string& name) {
  Object object;
  object.name = name;
  object.location = context_.Where(node);
  object.color = kDefaultObjectColor;
  bool ok = true;
  auto need = [&](auto value) {
    if (!value) ok = false;
    return value;
  };
  auto required_length = [&](std::string_view key) -> double {
    std::optional<YAML::Node> value = reader.Required(key);
    if (!value) {
      ok = false;
      return 0.0;
    }
    return need(detail::ReadLength(*value, context_, key)).value_or(0.0);
  };
  switch (type) {
    case ObjectType::kBlock:
    case ObjectType::kBox: {
      std::array<double, 3> size{};
      if (auto value = reader.Required("size")) {
        if (auto read = need(ParseSize(*value))) size = *read;
      } else {
        ok = false;
      }
      if (type == ObjectType::kBlock) {
        object.spec = BlockSpec{size};
      } else {
        object.spec = BoxSpec{size};
      }
      break;
    }
    case ObjectType::kCup:
    case ObjectType::kBottle: {
      const double radius = required_length("radius");
      const double height = required_length("height");
      if (type == ObjectType::kCup) {
        object.spec = CupSpec{radius, height};
      } else {
        object.spec = BottleSpec{radius, height};
      }
      break;
    }
    case ObjectType::kMesh: {
      MeshSpec mesh;
      if (auto value = reader.Required("file")) {
        if (auto written = need(yaml::ReadString(*value, context_, "file"))) {
          mesh.file = detail::ResolveBeside(file_, *written);
          std::error_code error;
          if (!fs::is_regular_file(mesh.file, error)) {
            context_.Error(*value, fmt::format("mesh file '{}' not found (looked for {})", *written,
                                               mesh.file.string()));
            ok = false;
          } else if (!Assimp::Importer().IsExtensionSupported(mesh.file.extension().string())) {
            context_.Error(
                *value, fmt::format("mesh file '{}' has a format the importer does not read ('{}')", *written,
                                    mesh.file.extension().string()));
            ok = false;
          }
        }
      } else {
        ok = false;
      }
      if (auto value = reader.Optional("scale")) {
        if (auto scale = need(detail::ReadPositive(*value, context_, "scale"))) mesh.scale = *scale;
      }
      object.spec = mesh;
      break;
    }
    case ObjectType::kMarker: {
      MarkerSpec marker;
      if (auto value = reader.Required("id")) {
        if (auto id = need(yaml::ReadInt(*value, context_, "id"))) {
          if (*id < 0 || *id > 1023) {
            context_.Error(*value, fmt::format("marker id must be within 0..1023, not {}", *id));
            ok = false;
          } else {
            marker.id = static_cast<int>(*id);
            auto [it, inserted] = marker_ids_.emplace(marker.id, context_.Where(*value));
            if (!inserted) {
              context_.Error(*value, fmt::format("marker id {} is already used by the marker at {}",
                                                 marker.id, detail::LineColumn(it->second)));
              ok = false;
            }
          }
        }
      } else {
        ok = false;
      }
      marker.size = required_length("size");
      object.spec = marker;
      object.color = {1.0, 1.0, 1.0};
      break;
    }
  }
  const std::string label = fmt::format("{} '{}'", ObjectTypeName(type), name);
  std::optional<Placement> placement = ParsePlacement(node, reader, label, type == ObjectType::kMarker);
  if (placement) {
    object.placement = *placement;
  } else {
    ok = false;
  }
  if (auto value = reader.Optional("yaw")) {
    if (placement && std::holds_alternative<Attached>(*placement)) {
      context_.Error(*reader.KeyNode("yaw"), "yaw does not apply to a marker attached to a furniture part");
      ok = false;
    } else if (auto yaw = need(yaml::ReadDouble(*value, context_, "yaw"))) {
      object.yaw = *yaw;
    }
  }
  if (type != ObjectType::kMarker) {
    if (auto value = reader.Optional("color")) {
      if (auto color = need(ParseColor(*value))) object.color = *color;
    }
  }
  if (!ParseDynamics(reader, type, placement && std::holds_alternative<Attached>(*placement), object))
    ok = false;
  if (!ok) return std::nullopt;
  return object;
}

bool ScenarioParser::ParseDynamics(MapReader& reader, ObjectType type, bool attached, Object& object) {
  bool ok = true;
  const std::optional<YAML::Node> fixed = reader.Optional("fixed");
  const std::optional<YAML::Node> mass = reader.Optional("mass");
  const std::optional<YAML::Node> density = reader.Optional("density");
  // A bound on what the solver is asked to carry: from a gram (lighter
  // bodies fall under MuJoCo's smallest mass) to a tonne; densities from
  // foam to the densest metals.
  constexpr double kMinMass = 0.001, kMaxMass = 1000.0;
  constexpr double kMinDensity = 1.0, kMaxDensity = 25000.0;
  if (attached) {
    for (const char* key : {"fixed", "mass", "density"}) {
      if (std::optional<YAML::Node> node = reader.KeyNode(key)) {
        context_.Error(*node,
                       fmt::format("{} does not apply to a marker attached to a furniture part (it moves "
                                   "with the part)",
                                   key));
        ok = false;
      }
    }
    return ok;
  }
  if (fixed) {
    if (std::optional<bool> flag = yaml::ReadBool(*fixed, context_, "fixed")) {
      object.fixed = *flag;
    } else {
      ok = false;
    }
  }
  auto read_range = [&](const YAML::Node& node, const char* key, double low, double high,
                        const char* unit) -> std::optional<double> {
    std::optional<double> value = detail::ReadPositive(node, context_, key);
    if (!value) return std::nullopt;
    if (*value < low || *value > high) {
      context_.Error(node,
                     fmt::format("{} must be within {:g}..{:g} {}, not {:g}", key, low, high, unit, *value));
      return std::nullopt;
    }
    return value;
  };
  if (mass) {
    object.mass = read_range(*mass, "mass", kMinMass, kMaxMass, "kg");
    if (!object.mass) ok = false;
  }
  if (density) {
    if (type != ObjectType::kBlock && type != ObjectType::kMesh) {
      context_.Error(
          *reader.KeyNode("density"),
          fmt::format("density applies to solid objects (block, mesh); a {} is hollow or filled: give "
                      "it a mass",
                      ObjectTypeName(type)));
      ok = false;
    } else {
      object.density = read_range(*density, "density", kMinDensity, kMaxDensity, "kg/m^3");
      if (!object.density) ok = false;
    }
  }
  if (mass && density) {
    context_.Error(*reader.KeyNode("density"), "give either mass or density, not both");
    ok = false;
  }
  if (object.fixed && (mass || density)) {
    const char* key = mass ? "mass" : "density";
    context_.Error(
        *reader.KeyNode(key),
        fmt::format("a fixed object does not move, so its {} would have no effect; remove one", key));
    ok = false;
  }
  return ok;
}

std::optional<Placement> ScenarioParser::ParsePlacement(const YAML::Node& node, MapReader& reader,
                                                        const std::string& label, bool attach_allowed) {
  std::optional<YAML::Node> surface = reader.Optional("surface");
  std::optional<YAML::Node> at = reader.Optional("at");
  std::optional<YAML::Node> pos = reader.Optional("pos");
  std::optional<YAML::Node> attach = attach_allowed ? reader.Optional("attach") : std::nullopt;
  std::vector<std::string> given;
  if (surface) given.push_back("surface");
  if (pos) given.push_back("pos");
  if (attach) given.push_back("attach");
  if (given.empty()) {
    context_.Error(node, fmt::format("{} needs a placement: surface (with at) or pos{}", label,
                                     attach_allowed ? " or attach" : ""));
    return std::nullopt;
  }
  if (given.size() > 1) {
    context_.Error(*reader.KeyNode(given[1]),
                   fmt::format("{} has both {} and {}; give one placement", label, given[0], given[1]));
    return std::nullopt;
  }
  if (at && !surface) {
    context_.Error(*reader.KeyNode("at"), "at is an offset on a surface: give surface too, or use pos alone");
    return std::nullopt;
  }
  if (surface) {
    OnSurface on;
    std::optional<std::string> name = detail::ReadPlaceName(*surface, context_, "surface");
    if (!name) return std::nullopt;
    on.surface = *name;
    on.location = context_.Where(*surface);
    if (at) {
      std::optional<std::array<double, 2>> offset = yaml::ReadArray<2>(*at, context_, "at");
      if (!offset) return std::nullopt;
      on.at = *offset;
    }
    return on;
  }
  if (pos) {
    std::optional<std::array<double, 3>> position = yaml::ReadArray<3>(*pos, context_, "pos");
    if (!position) return std::nullopt;
    return AtPosition{*position};
  }
  std::optional<std::string> text = yaml::ReadString(*attach, context_, "attach");
  if (!text) return std::nullopt;
  const size_t dot = text->find('.');
  if (dot == std::string::npos || !yaml::IsIdentifier(text->substr(0, dot)) ||
      !yaml::IsIdentifier(text->substr(dot + 1))) {
    context_.Error(*attach,
                   fmt::format("attach must be 'furniture.part' (e.g. cabinet.drawer_1), not '{}'", *text));
    return std::nullopt;
  }
  return Attached{text->substr(0, dot), text->substr(dot + 1), context_.Where(*attach)};
}

// --------------------------------------------------- locations, randomize

void ScenarioParser::ParseLocations(const YAML::Node& node) {
  if (!node.IsMap()) {
    context_.Error(node, "locations must be a mapping of name: [x, y, yaw]");
    return;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    std::optional<std::string> name = detail::ReadName(it->first, context_, "location name");
    std::optional<std::array<double, 3>> pose =
        yaml::ReadArray<3>(it->second, context_, name ? fmt::format("location '{}'", *name) : "location");
    if (name && pose) scenario_.locations.push_back({*name, *pose, context_.Where(it->first)});
  }
}

void ScenarioParser::ParseRandomize(const YAML::Node& node) {
  if (!node.IsMap()) {
    context_.Error(node, "randomize must be a mapping of object name: {at: [dx, dy], yaw: range}");
    return;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    std::optional<std::string> name = detail::ReadName(it->first, context_, "randomized object");
    if (!name) continue;
    Randomization entry;
    entry.object = *name;
    entry.location = context_.Where(it->first);
    MapReader reader(it->second, context_, fmt::format("randomize entry '{}'", *name));
    if (!reader.ok()) continue;
    bool ok = true;
    if (auto value = reader.Optional("at")) {
      if (auto at = yaml::ReadArray<2>(*value, context_, "at")) {
        if ((*at)[0] < 0.0 || (*at)[1] < 0.0) {
          context_.Error(*value,
                         fmt::format("randomize ranges must be non-negative, not {}", FormatNumbers(*at)));
          ok = false;
        }
        entry.at = *at;
      } else {
        ok = false;
      }
    }
    if (auto value = reader.Optional("yaw")) {
      if (auto yaw = yaml::ReadDouble(*value, context_, "yaw")) {
        if (*yaw < 0.0) {
          context_.Error(*value, fmt::format("randomize ranges must be non-negative, not {}", *yaw));
          ok = false;
        }
        entry.yaw = *yaw;
      } else {
        ok = false;
      }
    }
    reader.Finish();
    if (ok) scenario_.randomize.push_back(entry);
  }
}

// ----------------------------------------------------------------- events

bool ScenarioParser::ReadDrawerName(const YAML::Node& node, std::string& furniture, std::string& part) {
  std::optional<std::string> text = yaml::ReadString(node, context_, "drawer");
  if (!text) return false;
  const size_t dot = text->find('.');
  if (dot == std::string::npos || !yaml::IsIdentifier(text->substr(0, dot)) ||
      !yaml::IsIdentifier(text->substr(dot + 1))) {
    context_.Error(node, fmt::format("drawer must be 'cabinet.drawer_N', not '{}'", *text));
    return false;
  }
  furniture = text->substr(0, dot);
  part = text->substr(dot + 1);
  return true;
}

void ScenarioParser::ParseEvents(const YAML::Node& node) {
  if (!node.IsSequence()) {
    context_.Error(node, "events must be a list");
    return;
  }
  for (const YAML::Node& item : node) {
    if (auto event = ParseEvent(item)) scenario_.events.push_back(std::move(*event));
  }
}

std::optional<Event> ScenarioParser::ParseEvent(const YAML::Node& node) {
  MapReader reader(node, context_, "event");
  if (!reader.ok()) return std::nullopt;
  Event event;
  event.location = context_.Where(node);
  std::optional<YAML::Node> at_time = reader.Optional("at_time");
  std::optional<YAML::Node> after_node = reader.Optional("after_node");
  std::optional<YAML::Node> place = reader.Optional("place");
  std::optional<YAML::Node> move = reader.Optional("move");
  std::optional<YAML::Node> set_drawer = reader.Optional("set_drawer");
  reader.Finish();
  bool ok = true;
  if (!at_time && !after_node) {
    context_.Error(node, "an event needs a trigger: at_time or after_node");
    ok = false;
  } else if (at_time && after_node) {
    context_.Error(*reader.KeyNode("after_node"),
                   "an event has one trigger: at_time or after_node, not both");
    ok = false;
  } else if (at_time) {
    std::optional<double> seconds = yaml::ReadDouble(*at_time, context_, "at_time");
    if (seconds && *seconds < 0.0) {
      context_.Error(*at_time, fmt::format("at_time must be >= 0 s, not {}", *seconds));
      seconds.reset();
    }
    if (seconds) {
      event.trigger = AtTime{*seconds};
    } else {
      ok = false;
    }
  } else {
    MapReader trigger(*after_node, context_, "after_node");
    AfterNode after;
    if (!trigger.ok()) {
      ok = false;
    } else {
      if (auto value = trigger.Required("node")) {
        std::optional<std::string> target = yaml::ReadString(*value, context_, "node");
        if (target && !IsNodeReference(*target)) {
          context_.Error(
              *value,
              fmt::format("node must be a node name, graph/node or import.graph/node, not '{}'", *target));
          target.reset();
        }
        if (target) {
          after.node = *target;
        } else {
          ok = false;
        }
      } else {
        ok = false;
      }
      if (auto value = trigger.Optional("count")) {
        std::optional<long long> count = yaml::ReadInt(*value, context_, "count");
        if (count && (*count < 1 || *count > 1000000)) {
          context_.Error(*value, fmt::format("count must be within 1..1000000, not {}", *count));
          count.reset();
        }
        if (count) {
          after.count = static_cast<int>(*count);
        } else {
          ok = false;
        }
      }
      trigger.Finish();
    }
    event.trigger = after;
  }

  const int actions = (place ? 1 : 0) + (move ? 1 : 0) + (set_drawer ? 1 : 0);
  if (actions == 0) {
    context_.Error(node, "an event needs an action: place, move or set_drawer");
    return std::nullopt;
  }
  if (actions > 1) {
    const char* second = set_drawer ? "set_drawer" : "move";
    context_.Error(*reader.KeyNode(second), "an event has one action: place, move or set_drawer, not two");
    return std::nullopt;
  }
  if (set_drawer) {
    MapReader action(*set_drawer, context_, "set_drawer");
    if (!action.ok()) return std::nullopt;
    SetDrawerAction drawer;
    drawer.drawer_location = context_.Where(*set_drawer);
    if (auto value = action.Required("drawer")) {
      drawer.drawer_location = context_.Where(*value);
      ok = ReadDrawerName(*value, drawer.furniture, drawer.part) && ok;
    } else {
      ok = false;
    }
    if (auto value = action.Required("opening")) {
      std::optional<double> opening = yaml::ReadDouble(*value, context_, "opening");
      if (!opening) {
        ok = false;
      } else if (!(*opening >= 0.0 && *opening <= 1.0)) {
        context_.Error(*value, fmt::format("opening must be within 0..1 m (0 = closed), not {}", *opening));
        ok = false;
      } else {
        drawer.opening = *opening;
      }
    } else {
      ok = false;
    }
    action.Finish();
    event.action = drawer;
  } else if (place) {
    std::optional<PlacedItem> item = ParseItem(*place, true, true, true);
    if (!item) return std::nullopt;
    event.action = PlaceAction{std::move(*item)};
  } else {
    MapReader action(*move, context_, "move");
    if (!action.ok()) return std::nullopt;
    MoveAction moved;
    if (auto value = action.Required("object")) {
      if (auto name = detail::ReadName(*value, context_, "object")) {
        moved.object = *name;
        moved.object_location = context_.Where(*value);
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    std::optional<Placement> placement =
        ParsePlacement(*move, action, fmt::format("move of '{}'", moved.object), false);
    if (placement) {
      moved.placement = *placement;
    } else {
      ok = false;
    }
    if (auto value = action.Optional("yaw")) {
      if (auto yaw = yaml::ReadDouble(*value, context_, "yaw")) {
        moved.yaw = *yaw;
      } else {
        ok = false;
      }
    }
    action.Finish();
    event.action = moved;
  }
  if (!ok) return std::nullopt;
  return event;
}

// ------------------------------------------------------------------- goal

void ScenarioParser::ParseGoal(const YAML::Node& node) {
  if (!node.IsSequence()) {
    context_.Error(node, "goal must be a list of checks");
    return;
  }
  for (const YAML::Node& item : node) {
    if (auto check = ParseGoalCheck(item)) scenario_.goal.push_back(std::move(*check));
  }
}

std::optional<GoalCheck> ScenarioParser::ParseGoalCheck(const YAML::Node& node) {
  MapReader reader(node, context_, "goal check");
  if (!reader.ok()) return std::nullopt;
  constexpr std::array<std::string_view, 11> kKinds{"inside",      "stacked",   "resting_on", "drawer",
                                                    "not_present", "stack",     "held",       "upright",
                                                    "on_floor",    "not_moved", "robot_at"};
  std::vector<std::string_view> given;
  for (std::string_view kind : kKinds) {
    if (reader.Has(kind)) given.push_back(kind);
  }
  if (given.size() > 1) {
    context_.Error(*reader.KeyNode(given[1]),
                   fmt::format("a goal check has one kind; write {} and {} as two list "
                               "items",
                               given[0], given[1]));
    return std::nullopt;
  }
  if (given.empty()) {
    for (std::string_view kind : kKinds) reader.Optional(kind);
    const int errors = sink_.error_count();
    reader.Finish();
    if (sink_.error_count() == errors) {
      context_.Error(node,
                     "a goal check needs one of: inside, stacked, resting_on, drawer, not_present, stack, "
                     "held, upright, on_floor, not_moved, robot_at");
    }
    return std::nullopt;
  }
  const std::string_view kind = given[0];
  GoalCheck check;
  check.location = context_.Where(node);
  std::vector<SourceLocation> where{check.location, check.location};
  const YAML::Node value = *reader.Optional(kind);
  bool ok = true;
  if (kind == "drawer") {
    DrawerCheck drawer;
    ok = ReadDrawerName(value, drawer.furniture, drawer.part) && ok;
    where[0] = context_.Where(value);
    if (auto state = reader.Required("state")) {
      if (auto text_state = detail::ReadChoice(*state, context_, "state", {"open", "closed"})) {
        drawer.state = *text_state == "open" ? DrawerState::kOpen : DrawerState::kClosed;
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    check.spec = drawer;
  } else if (kind == "stack") {
    StackCheck stack;
    if (!value.IsSequence() || value.size() < 2) {
      context_.Error(value, "stack must be a list of two or more object names, bottom to top in any order");
      ok = false;
    } else {
      where.clear();
      for (const YAML::Node& item : value) {
        std::optional<std::string> name = detail::ReadName(item, context_, "name");
        where.push_back(context_.Where(item));
        if (!name) {
          ok = false;
        } else if (std::find(stack.objects.begin(), stack.objects.end(), *name) != stack.objects.end()) {
          context_.Error(item, fmt::format("stack names '{}' twice", *name));
          ok = false;
        } else {
          stack.objects.push_back(*name);
        }
      }
    }
    check.spec = stack;
  } else if (kind == "robot_at") {
    RobotAtCheck at;
    if (std::optional<std::string> name = detail::ReadName(value, context_, "robot_at")) {
      at.location = *name;
    } else {
      ok = false;
    }
    where[0] = context_.Where(value);
    // Tolerances: positive, and no wider than makes "at" mean something.
    auto tolerance = [&](std::string_view key, double max, double* out, bool* given) {
      if (auto node = reader.Optional(key)) {
        std::optional<double> number = yaml::ReadDouble(*node, context_, std::string(key));
        if (!number) {
          ok = false;
        } else if (!(*number > 0.0 && *number <= max)) {
          context_.Error(*node, fmt::format("{} must be in (0, {}], not {}", key, max, *number));
          ok = false;
        } else {
          *out = *number;
          *given = true;
        }
      }
    };
    tolerance("within", 2.0, &at.within, &at.within_given);
    tolerance("yaw_within", std::numbers::pi, &at.yaw_within, &at.yaw_within_given);
    check.spec = at;
  } else if (kind == "held" || kind == "upright" || kind == "on_floor" || kind == "not_moved") {
    ObjectStateCheck state;
    state.kind = kind == "held"       ? ObjectStateKind::kHeld
                 : kind == "upright"  ? ObjectStateKind::kUpright
                 : kind == "on_floor" ? ObjectStateKind::kOnFloor
                                      : ObjectStateKind::kNotMoved;
    if (std::optional<std::string> name = detail::ReadName(value, context_, std::string(kind))) {
      state.object = *name;
    } else {
      ok = false;
    }
    where[0] = context_.Where(value);
    check.spec = state;
  } else {
    std::array<std::string, 2> names;
    const bool pair_ok = value.IsSequence() && value.size() == 2;
    if (!pair_ok) {
      const std::string_view roles = kind == "inside"       ? "[object, container]"
                                     : kind == "stacked"    ? "[top, bottom]"
                                     : kind == "resting_on" ? "[object, support]"
                                                            : "[object, surface]";
      context_.Error(value, fmt::format("{} must be a list of two names {}", kind, roles));
      ok = false;
    } else {
      for (size_t i = 0; i < 2; ++i) {
        // The second name of inside, resting_on, not_present may be a drawer.
        std::optional<std::string> name = i == 1 && kind != "stacked"
                                              ? detail::ReadPlaceName(value[i], context_, "name")
                                              : detail::ReadName(value[i], context_, "name");
        if (name) {
          names[i] = *name;
        } else {
          ok = false;
        }
        where[i] = context_.Where(value[i]);
      }
    }
    if (kind == "inside") check.spec = InsideCheck{names[0], names[1]};
    if (kind == "stacked") check.spec = StackedCheck{names[0], names[1]};
    if (kind == "resting_on") check.spec = RestingOnCheck{names[0], names[1]};
    if (kind == "not_present") {
      NotPresentCheck absent{names[0], names[1]};
      if (auto allow = reader.Optional("allow_floor")) {
        if (std::optional<bool> flag = yaml::ReadBool(*allow, context_, "allow_floor")) {
          absent.allow_floor = *flag;
        } else {
          ok = false;
        }
      }
      check.spec = absent;
    }
  }
  reader.Finish();
  if (!ok) return std::nullopt;
  goal_name_locations_.push_back(where);
  return check;
}

// ------------------------------------------------- expect, limits, cameras

void ScenarioParser::ParseExpect(const YAML::Node& node) {
  MapReader reader(node, context_, "expect");
  if (!reader.ok()) return;
  Expectation expect;
  expect.location = context_.Where(node);
  if (auto value = reader.Optional("program")) {
    if (auto text = detail::ReadChoice(*value, context_, "expect.program", {"success", "failure"})) {
      expect.program = *text == "success" ? ProgramResult::kSuccess : ProgramResult::kFailure;
    }
  }
  if (auto value = reader.Optional("goal")) {
    if (auto text = detail::ReadChoice(*value, context_, "expect.goal", {"pass", "fail"})) {
      expect.goal = *text == "pass" ? GoalResult::kPass : GoalResult::kFail;
    }
  }
  reader.Finish();
  scenario_.expect = expect;
}

void ScenarioParser::ParseLimits(const YAML::Node& node) {
  MapReader reader(node, context_, "limits");
  if (!reader.ok()) return;
  if (auto value = reader.Optional("sim_time")) {
    if (auto seconds = detail::ReadPositive(*value, context_, "sim_time"))
      scenario_.limits.sim_time = *seconds;
  }
  if (auto value = reader.Optional("transitions")) {
    if (auto count = yaml::ReadInt(*value, context_, "transitions")) {
      if (*count < 1 || *count > 100000000) {
        context_.Error(*value, fmt::format("transitions must be within 1..100000000, not {}", *count));
      } else {
        scenario_.limits.transitions = static_cast<int>(*count);
      }
    }
  }
  reader.Finish();
}

void ScenarioParser::ParseCameras(const YAML::Node& node) {
  if (!node.IsSequence()) {
    context_.Error(node, "cameras must be a list");
    return;
  }
  std::map<std::string, SourceLocation> seen;
  for (const YAML::Node& item : node) {
    MapReader reader(item, context_, "camera");
    if (!reader.ok()) continue;
    Camera camera;
    camera.location = context_.Where(item);
    bool ok = true;
    if (auto value = reader.Required("name")) {
      if (auto name = detail::ReadName(*value, context_, "camera name")) {
        camera.name = *name;
        if (*name == "head") {
          context_.Error(*value, "camera name 'head' is reserved for the robot's head camera");
          ok = false;
        } else if (auto [it, inserted] = seen.emplace(*name, context_.Where(*value)); !inserted) {
          context_.Error(*value, fmt::format("duplicate camera name '{}': already used at {}", *name,
                                             detail::LineColumn(it->second)));
          ok = false;
        }
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    if (auto value = reader.Required("pos")) {
      if (auto pos = yaml::ReadArray<3>(*value, context_, "pos")) {
        camera.pos = *pos;
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    if (auto value = reader.Required("lookat")) {
      if (auto lookat = yaml::ReadArray<3>(*value, context_, "lookat")) {
        camera.lookat = *lookat;
        if (ok && camera.lookat == camera.pos) {
          context_.Error(*value, fmt::format("camera '{}' looks at its own position", camera.name));
          ok = false;
        }
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    reader.Finish();
    if (ok) scenario_.cameras.push_back(camera);
  }
}

// ------------------------------------------------------------ references

const Object* ScenarioParser::FindAnyObject(const std::string& name) const {
  if (const Object* object = FindObject(scenario_, name)) return object;
  for (const Event& event : scenario_.events) {
    if (const auto* place = std::get_if<PlaceAction>(&event.action)) {
      if (const auto* object = std::get_if<Object>(&place->item); object && object->name == name)
        return object;
    }
  }
  return nullptr;
}

std::optional<bool> ScenarioParser::CheckDrawerName(const std::string& name, const SourceLocation& where) {
  const size_t dot = name.find('.');
  if (dot == std::string::npos) return std::nullopt;
  return CheckDrawerPart(fmt::format("'{}'", name), name.substr(0, dot), name.substr(dot + 1), where);
}

void ScenarioParser::CheckSurface(const OnSurface& on) {
  // In a drawer: where in it is the composer's to check (the drawer's inner
  // size follows from the cabinet's).
  if (CheckDrawerName(on.surface, on.location).has_value()) return;
  const Furniture* furniture = FindFurniture(scenario_, on.surface);
  if (furniture == nullptr) {
    auto it = names_.find(on.surface);
    if (it != names_.end() && it->second.kind == NameEntry::Kind::kObject) {
      sink_.Error("scenario",
                  fmt::format("surface '{}' is {}; objects rest on furniture (a table, cabinet or obstacle)",
                              on.surface, Article(it->second.type)),
                  on.location);
    } else if (it != names_.end()) {
      sink_.Error("scenario",
                  fmt::format("surface '{}' is placed by an event; objects start on furniture that exists "
                              "from the start",
                              on.surface),
                  on.location);
    } else {
      sink_.Error("scenario",
                  fmt::format("surface '{}' is not a furniture item of this scenario", on.surface),
                  on.location);
    }
    return;
  }
  const FurnitureType type = furniture->type();
  if (type == FurnitureType::kWall || type == FurnitureType::kTrashCan) {
    sink_.Error("scenario",
                fmt::format("surface '{}' is {}; objects rest on a table, cabinet or obstacle", on.surface,
                            Article(FurnitureTypeName(type))),
                on.location);
    return;
  }
  const double half_x = 0.5 * furniture->size[0];
  const double half_y = 0.5 * furniture->size[1];
  if (std::abs(on.at[0]) > half_x || std::abs(on.at[1]) > half_y) {
    sink_.Error("scenario",
                fmt::format("at {} is off the top of {} '{}' (|dx| <= {}, |dy| <= {})", FormatNumbers(on.at),
                            FurnitureTypeName(type), on.surface, half_x, half_y),
                on.location);
  }
}

void ScenarioParser::CheckAttached(const std::string& marker, const Attached& attached) {
  const Furniture* furniture = FindFurniture(scenario_, attached.furniture);
  if (furniture == nullptr) {
    sink_.Error("scenario",
                fmt::format("marker '{}' is attached to '{}', which is not a furniture item of this scenario",
                            marker, attached.furniture),
                attached.location);
    return;
  }
  const std::vector<std::string> parts = PartsOf(*furniture);
  if (std::find(parts.begin(), parts.end(), attached.part) != parts.end()) return;
  std::string list;
  for (const std::string& part : parts) list += fmt::format("{}{}", list.empty() ? "" : ", ", part);
  sink_.Error(
      "scenario",
      fmt::format("{} '{}' has no part '{}' ({})", FurnitureTypeName(furniture->type()), furniture->name,
                  attached.part, parts.empty() ? "it has no parts" : "its parts: " + list),
      attached.location);
}

const NameEntry* ScenarioParser::LookUpObject(const std::string& name, const SourceLocation& where,
                                              std::string_view role, bool unknown_is_error) {
  auto it = names_.find(name);
  if (it == names_.end()) {
    const std::string message = fmt::format(
        "{} names '{}', which is neither an object of this scenario nor placed by an event", role, name);
    if (unknown_is_error) {
      sink_.Error("scenario", message, where);
    } else {
      sink_.Warning("scenario", message, where);
    }
    return nullptr;
  }
  return &it->second;
}

void ScenarioParser::CheckGoalCheck(const GoalCheck& check, const std::vector<SourceLocation>& where) {
  auto is_object = [&](const std::string& name, std::string_view kind, const SourceLocation& at,
                       std::string_view needs) {
    const NameEntry* entry = LookUpObject(name, at, fmt::format("goal check {}", kind), false);
    if (entry != nullptr && entry->kind != NameEntry::Kind::kObject) {
      sink_.Error("scenario",
                  fmt::format("{} needs {}, but '{}' is {}", kind, needs, name, Article(entry->type)), at);
    }
  };
  auto first_is_object = [&](const std::string& name, std::string_view kind) {
    is_object(name, kind, where[0], "an object first");
  };
  if (const auto* stack = std::get_if<StackCheck>(&check.spec)) {
    for (size_t i = 0; i < stack->objects.size(); ++i)
      is_object(stack->objects[i], "stack", where[i], "objects");
    return;
  }
  if (const auto* state = std::get_if<ObjectStateCheck>(&check.spec)) {
    is_object(state->object, ObjectStateKindName(state->kind), where[0], "an object");
    return;
  }
  if (const auto* at = std::get_if<RobotAtCheck>(&check.spec)) {
    if (FindLocation(scenario_, at->location) == nullptr) {
      std::string names;
      for (const Location& location : scenario_.locations)
        names += (names.empty() ? "" : ", ") + location.name;
      sink_.Error("scenario",
                  fmt::format("goal check robot_at names '{}', which is not a location of this scenario ({})",
                              at->location, names.empty() ? "it has none" : "its locations: " + names),
                  where[0]);
    }
    return;
  }
  auto second_entry = [&](const std::string& name, std::string_view kind) {
    return LookUpObject(name, where[1], fmt::format("goal check {}", kind), false);
  };
  if (const auto* inside = std::get_if<InsideCheck>(&check.spec)) {
    first_is_object(inside->object, "inside");
    if (CheckDrawerName(inside->container, where[1]).has_value()) {
      // A drawer is a container.
    } else if (const NameEntry* entry = second_entry(inside->container, "inside")) {
      if (entry->type == "cabinet") {
        sink_.Error("scenario",
                    fmt::format("inside needs a container: name one of the drawers of cabinet '{}', e.g. "
                                "{}.drawer_1",
                                inside->container, inside->container),
                    where[1]);
      } else if (entry->type != "box" && entry->type != "cup" && entry->type != "trash_can") {
        sink_.Error("scenario",
                    fmt::format("inside needs a container (a box, cup, trash_can or drawer), but '{}' is {}",
                                inside->container, Article(entry->type)),
                    where[1]);
      }
    }
  } else if (const auto* stacked = std::get_if<StackedCheck>(&check.spec)) {
    first_is_object(stacked->top, "stacked");
    if (const NameEntry* entry = second_entry(stacked->bottom, "stacked")) {
      if (entry->kind != NameEntry::Kind::kObject) {
        sink_.Error(
            "scenario",
            fmt::format("stacked needs two objects, but '{}' is {}", stacked->bottom, Article(entry->type)),
            where[1]);
      }
    }
  } else if (const auto* resting = std::get_if<RestingOnCheck>(&check.spec)) {
    first_is_object(resting->object, "resting_on");
    if (CheckDrawerName(resting->support, where[1]).has_value()) {
      // A drawer's floor is a support.
    } else if (const NameEntry* entry = second_entry(resting->support, "resting_on")) {
      if (entry->type == "wall" || entry->type == "marker") {
        sink_.Error(
            "scenario",
            fmt::format("resting_on needs a support, but '{}' is {}", resting->support, Article(entry->type)),
            where[1]);
      }
    }
  } else if (const auto* absent = std::get_if<NotPresentCheck>(&check.spec)) {
    first_is_object(absent->object, "not_present");
    if (CheckDrawerName(absent->surface, where[1]).has_value()) {
      // Out of a drawer.
    } else if (const NameEntry* entry = second_entry(absent->surface, "not_present")) {
      if (entry->type == "wall" || entry->type == "marker") {
        sink_.Error(
            "scenario",
            fmt::format("not_present needs a surface, but '{}' is {}", absent->surface, Article(entry->type)),
            where[1]);
      }
    }
  } else if (const auto* drawer = std::get_if<DrawerCheck>(&check.spec)) {
    CheckDrawerPart("goal check drawer", drawer->furniture, drawer->part, where[0]);
  }
}

bool ScenarioParser::CheckDrawerPart(std::string_view role, const std::string& furniture_name,
                                     const std::string& part, const SourceLocation& where) {
  const Furniture* furniture = FindFurniture(scenario_, furniture_name);
  if (furniture == nullptr) {
    sink_.Error(
        "scenario",
        fmt::format("{} names '{}', which is not a furniture item of this scenario", role, furniture_name),
        where);
    return false;
  }
  const std::vector<std::string> parts = PartsOf(*furniture);
  if (std::find(parts.begin(), parts.end(), part) == parts.end()) {
    std::string list;
    for (const std::string& name : parts) list += fmt::format("{}{}", list.empty() ? "" : ", ", name);
    sink_.Error(
        "scenario",
        fmt::format("{} '{}' has no drawer '{}' ({})", FurnitureTypeName(furniture->type()), furniture->name,
                    part, parts.empty() ? "it has no drawers" : "its drawers: " + list),
        where);
    return false;
  }
  return true;
}

void ScenarioParser::CheckReferences() {
  for (const Object& object : scenario_.objects) {
    if (const auto* on = std::get_if<OnSurface>(&object.placement)) CheckSurface(*on);
    if (const auto* attached = std::get_if<Attached>(&object.placement))
      CheckAttached(object.name, *attached);
  }
  for (const Event& event : scenario_.events) {
    if (const auto* place = std::get_if<PlaceAction>(&event.action)) {
      if (const auto* object = std::get_if<Object>(&place->item)) {
        if (const auto* on = std::get_if<OnSurface>(&object->placement)) CheckSurface(*on);
        if (const auto* attached = std::get_if<Attached>(&object->placement)) {
          CheckAttached(object->name, *attached);
        }
      }
    } else if (const auto* drawer = std::get_if<SetDrawerAction>(&event.action)) {
      CheckDrawerPart("set_drawer", drawer->furniture, drawer->part, drawer->drawer_location);
    } else {
      const auto& move = std::get<MoveAction>(event.action);
      if (const NameEntry* entry = LookUpObject(move.object, move.object_location, "move", false)) {
        const Object* object = FindAnyObject(move.object);
        if (entry->kind != NameEntry::Kind::kObject) {
          sink_.Error("scenario",
                      fmt::format("move names '{}', which is {}; only objects can be moved", move.object,
                                  Article(entry->type)),
                      move.object_location);
        } else if (object != nullptr && std::holds_alternative<Attached>(object->placement)) {
          sink_.Error(
              "scenario",
              fmt::format("move names marker '{}', which is attached to a furniture part", move.object),
              move.object_location);
        }
      }
      if (const auto* on = std::get_if<OnSurface>(&move.placement)) CheckSurface(*on);
    }
  }
  for (const Randomization& entry : scenario_.randomize) {
    const NameEntry* name = LookUpObject(entry.object, entry.location, "randomize", true);
    if (name == nullptr) continue;
    if (name->kind != NameEntry::Kind::kObject) {
      sink_.Error("scenario",
                  fmt::format("randomize names '{}', which is {}; only objects can be randomized",
                              entry.object, Article(name->type)),
                  entry.location);
      continue;
    }
    const Object* object = FindAnyObject(entry.object);
    if (object == nullptr) continue;
    if (std::holds_alternative<Attached>(object->placement)) {
      sink_.Error(
          "scenario",
          fmt::format("randomize names marker '{}', which is attached to a furniture part", entry.object),
          entry.location);
      continue;
    }
    const auto* on = std::get_if<OnSurface>(&object->placement);
    const Furniture* furniture = on != nullptr ? FindFurniture(scenario_, on->surface) : nullptr;
    if (furniture != nullptr) {
      const double half_x = 0.5 * furniture->size[0];
      const double half_y = 0.5 * furniture->size[1];
      if (std::abs(on->at[0]) + entry.at[0] > half_x || std::abs(on->at[1]) + entry.at[1] > half_y) {
        sink_.Error(
            "scenario",
            fmt::format("randomize range {} can move '{}' off the top of {} '{}' (|dx| <= {}, |dy| <= {})",
                        FormatNumbers(entry.at), entry.object, FurnitureTypeName(furniture->type()),
                        furniture->name, half_x, half_y),
            entry.location);
      }
    }
  }
  for (size_t i = 0; i < scenario_.goal.size(); ++i)
    CheckGoalCheck(scenario_.goal[i], goal_name_locations_[i]);
  if (scenario_.expect && scenario_.expect->goal && scenario_.goal.empty()) {
    sink_.Error("scenario", "expect.goal is set but the scenario has no goal checks",
                scenario_.expect->location);
  }
}

// Stable sort into file order: the two passes find problems out of order.
void SortByLocation(core::DiagnosticSink& from, core::DiagnosticSink& into) {
  std::vector<core::Diagnostic> diagnostics = from.diagnostics();
  std::stable_sort(
      diagnostics.begin(), diagnostics.end(), [](const core::Diagnostic& a, const core::Diagnostic& b) {
        return std::tie(a.location.line, a.location.column) < std::tie(b.location.line, b.location.column);
      });
  for (core::Diagnostic& diagnostic : diagnostics) into.Add(std::move(diagnostic));
}

}  // namespace

ScenarioLoadResult ParseScenario(std::string_view text, const std::filesystem::path& file) {
  ScenarioLoadResult result;
  core::DiagnosticSink sink;
  if (std::optional<YAML::Node> root = yaml::ParseText(text, file.string(), sink, "scenario")) {
    ScenarioParser parser(file, sink);
    result.scenario = parser.Parse(*root);
  }
  SortByLocation(sink, result.diagnostics);
  if (result.diagnostics.has_errors()) result.scenario.reset();
  return result;
}

ScenarioLoadResult LoadScenario(const std::filesystem::path& file) {
  std::optional<std::string> text = core::ReadFile(file);
  if (!text) {
    ScenarioLoadResult result;
    result.diagnostics.Error("scenario", "cannot read file", {file.string(), 0, 0});
    return result;
  }
  return ParseScenario(*text, file);
}

}  // namespace roboflow::scenario

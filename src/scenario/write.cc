// Writing a scenario back out in full (every default filled in), so that a
// result records exactly what ran and a later change of default cannot
// silently change what an old result means.

#include <fmt/format.h>

#include "roboflow/scenario/scenario.h"
#include "roboflow/yaml/writer.h"

namespace roboflow::scenario {
namespace {

// Ordered so that the YAML text reads like a hand-written scenario (the kind
// key first, as the loader requires).
using Json = nlohmann::ordered_json;

Json ArmsJson(const ArmsSetting& arms) {
  if (const auto* preset = std::get_if<ArmPreset>(&arms)) {
    return *preset == ArmPreset::kTucked ? "tucked" : "untucked";
  }
  const auto& joints = std::get<ExplicitArms>(arms);
  return Json{{"left", joints.left}, {"right", joints.right}};
}

Json FurnitureJson(const Furniture& furniture) {
  Json json;
  json["type"] = FurnitureTypeName(furniture.type());
  json["name"] = furniture.name;
  if (const auto* wall = std::get_if<WallSpec>(&furniture.spec)) {
    json["from"] = wall->from;
    json["to"] = wall->to;
    json["height"] = furniture.size[2];
    json["thickness"] = wall->thickness;
  } else {
    json["pos"] = furniture.pos;
    json["yaw"] = furniture.yaw;
    json["size"] = furniture.size;
    if (const auto* cabinet = std::get_if<CabinetSpec>(&furniture.spec)) {
      if (cabinet->openings.empty()) {
        json["drawers"] = cabinet->drawers;
      } else {
        Json drawers = Json::object();
        for (size_t k = 0; k < cabinet->openings.size(); ++k)
          drawers[fmt::format("drawer_{}", k + 1)] = cabinet->openings[k];
        json["drawers"] = drawers;
      }
    }
  }
  json["color"] = furniture.color;
  return json;
}

void PlacementJson(const Placement& placement, Json& json) {
  if (const auto* on = std::get_if<OnSurface>(&placement)) {
    json["surface"] = on->surface;
    json["at"] = on->at;
  } else if (const auto* at = std::get_if<AtPosition>(&placement)) {
    json["pos"] = at->pos;
  } else {
    const auto& attached = std::get<Attached>(placement);
    json["attach"] = attached.furniture + "." + attached.part;
  }
}

Json ObjectJson(const Object& object) {
  Json json;
  json["type"] = ObjectTypeName(object.type());
  json["name"] = object.name;
  std::visit(
      [&](const auto& spec) {
        using T = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<T, BlockSpec> || std::is_same_v<T, BoxSpec>) {
          json["size"] = spec.size;
        } else if constexpr (std::is_same_v<T, CupSpec> || std::is_same_v<T, BottleSpec>) {
          json["radius"] = spec.radius;
          json["height"] = spec.height;
        } else if constexpr (std::is_same_v<T, MeshSpec>) {
          json["file"] = spec.file.string();
          json["scale"] = spec.scale;
        } else {
          json["id"] = spec.id;
          json["size"] = spec.size;
        }
      },
      object.spec);
  PlacementJson(object.placement, json);
  if (!std::holds_alternative<Attached>(object.placement)) json["yaw"] = object.yaw;
  if (object.type() != ObjectType::kMarker) json["color"] = object.color;
  if (!std::holds_alternative<Attached>(object.placement)) json["fixed"] = object.fixed;
  if (object.mass) json["mass"] = *object.mass;
  if (object.density) json["density"] = *object.density;
  return json;
}

Json EventJson(const Event& event) {
  Json json;
  if (const auto* at = std::get_if<AtTime>(&event.trigger)) {
    json["at_time"] = at->seconds;
  } else {
    const auto& after = std::get<AfterNode>(event.trigger);
    json["after_node"] = Json{{"node", after.node}, {"count", after.count}};
  }
  if (const auto* place = std::get_if<PlaceAction>(&event.action)) {
    json["place"] = std::holds_alternative<Object>(place->item)
                        ? ObjectJson(std::get<Object>(place->item))
                        : FurnitureJson(std::get<Furniture>(place->item));
  } else if (const auto* drawer = std::get_if<SetDrawerAction>(&event.action)) {
    json["set_drawer"] =
        Json{{"drawer", drawer->furniture + "." + drawer->part}, {"opening", drawer->opening}};
  } else {
    const auto& move = std::get<MoveAction>(event.action);
    Json moved;
    moved["object"] = move.object;
    PlacementJson(move.placement, moved);
    moved["yaw"] = move.yaw;
    json["move"] = moved;
  }
  return json;
}

Json GoalJson(const GoalCheck& check) {
  return std::visit(
      [](const auto& spec) -> Json {
        using T = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<T, InsideCheck>) {
          return Json{{"inside", {spec.object, spec.container}}};
        } else if constexpr (std::is_same_v<T, StackedCheck>) {
          return Json{{"stacked", {spec.top, spec.bottom}}};
        } else if constexpr (std::is_same_v<T, RestingOnCheck>) {
          return Json{{"resting_on", {spec.object, spec.support}}};
        } else if constexpr (std::is_same_v<T, NotPresentCheck>) {
          Json json{{"not_present", {spec.object, spec.surface}}};
          if (spec.allow_floor) json["allow_floor"] = true;
          return json;
        } else if constexpr (std::is_same_v<T, StackCheck>) {
          return Json{{"stack", spec.objects}};
        } else if constexpr (std::is_same_v<T, ObjectStateCheck>) {
          return Json{{std::string(ObjectStateKindName(spec.kind)), spec.object}};
        } else if constexpr (std::is_same_v<T, RobotAtCheck>) {
          Json json{{"robot_at", spec.location}};
          if (spec.within_given) json["within"] = spec.within;
          if (spec.yaw_within_given) json["yaw_within"] = spec.yaw_within;
          return json;
        } else {
          return Json{{"drawer", spec.furniture + "." + spec.part},
                      {"state", spec.state == DrawerState::kOpen ? "open" : "closed"}};
        }
      },
      check.spec);
}

Json ScenarioJson(const Scenario& scenario) {
  Json json;
  json["roboflow_scenario"] = 1;
  json["name"] = scenario.name;
  json["description"] = scenario.description;
  json["seed"] = scenario.seed;
  json["robot"] = Json{{"base", scenario.robot.base},
                       {"torso", scenario.robot.torso},
                       {"arms", ArmsJson(scenario.robot.arms)},
                       {"head", {scenario.robot.head_pan, scenario.robot.head_tilt}}};
  Json furniture = Json::array();
  for (const Furniture& item : scenario.furniture) furniture.push_back(FurnitureJson(item));
  Json objects = Json::array();
  for (const Object& item : scenario.objects) objects.push_back(ObjectJson(item));
  json["world"] = Json{{"furniture", furniture}, {"objects", objects}};
  Json locations = Json::object();
  for (const Location& location : scenario.locations) locations[location.name] = location.pose;
  json["locations"] = locations;
  Json randomize = Json::object();
  for (const Randomization& entry : scenario.randomize) {
    randomize[entry.object] = Json{{"at", entry.at}, {"yaw", entry.yaw}};
  }
  json["randomize"] = randomize;
  Json events = Json::array();
  for (const Event& event : scenario.events) events.push_back(EventJson(event));
  json["events"] = events;
  Json goal = Json::array();
  for (const GoalCheck& check : scenario.goal) goal.push_back(GoalJson(check));
  json["goal"] = goal;
  if (scenario.expect) {
    Json expect = Json::object();
    if (scenario.expect->program) {
      expect["program"] = *scenario.expect->program == ProgramResult::kSuccess ? "success" : "failure";
    }
    if (scenario.expect->goal) expect["goal"] = *scenario.expect->goal == GoalResult::kPass ? "pass" : "fail";
    json["expect"] = expect;
  }
  json["limits"] = Json{{"sim_time", scenario.limits.sim_time}, {"transitions", scenario.limits.transitions}};
  Json cameras = Json::array();
  for (const Camera& camera : scenario.cameras) {
    cameras.push_back(Json{{"name", camera.name}, {"pos", camera.pos}, {"lookat", camera.lookat}});
  }
  json["cameras"] = cameras;
  return json;
}

std::string Flow(const Json& json) {
  if (json.is_string()) {
    return yaml::PlainScalar(json.get_ref<const std::string&>());
  }
  if (json.is_array()) {
    std::string text = "[";
    for (size_t i = 0; i < json.size(); ++i) text += (i == 0 ? "" : ", ") + Flow(json[i]);
    return text + "]";
  }
  if (json.is_object()) {
    std::string text = "{";
    bool first = true;
    for (const auto& [key, value] : json.items()) {
      text += fmt::format("{}{}: {}", first ? "" : ", ", key, Flow(value));
      first = false;
    }
    return text + "}";
  }
  return json.dump();  // numbers keep their shortest round-trip spelling
}

bool IsListOfMappings(const Json& json) {
  return json.is_array() && !json.empty() && json.front().is_object();
}

void Block(const std::string& key, const Json& value, const std::string& indent, std::string& out) {
  if (IsListOfMappings(value)) {
    out += fmt::format("{}{}:\n", indent, key);
    for (const Json& item : value) out += fmt::format("{}  - {}\n", indent, Flow(item));
  } else {
    out += fmt::format("{}{}: {}\n", indent, key, Flow(value));
  }
}

}  // namespace

nlohmann::json ToJson(const Scenario& scenario) {
  return nlohmann::json::parse(ScenarioJson(scenario).dump());
}

std::string ToYaml(const Scenario& scenario) {
  const Json json = ScenarioJson(scenario);
  std::string out;
  for (const auto& [key, value] : json.items()) {
    if (value.is_object() && !value.empty()) {
      out += key + ":\n";
      for (const auto& [child_key, child] : value.items()) Block(child_key, child, "  ", out);
    } else {
      Block(key, value, "", out);
    }
  }
  return out;
}

}  // namespace roboflow::scenario

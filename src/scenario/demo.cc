// Reading and validating *.demo.yaml files (docs/scenarios.md §2).

#include "roboflow/scenario/demo.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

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

// The ids a scenario's markers may have (docs/scenarios.md).
constexpr int kMaxMarkerId = 1023;
// `relative_to: base`: the robot's base frame, as an action's `base` frame.
constexpr std::string_view kBaseAnchor = "base";

class DemoParser {
 public:
  DemoParser(const fs::path& file, core::DiagnosticSink& sink)
      : file_(file), context_{file.string(), &sink, "demo"}, sink_(sink) {}

  std::optional<Demo> Parse(const YAML::Node& root) {
    if (!detail::CheckKindAndVersion(root, context_, "roboflow_demo", "demonstration")) return std::nullopt;
    demo_.file = file_;
    MapReader top(root, context_, "the demonstration");
    top.Optional("roboflow_demo");
    if (auto node = top.Required("name")) {
      if (auto name = detail::ReadName(*node, context_, "demonstration name")) demo_.name = *name;
    }
    if (auto node = top.Required("scenario")) ReadScenario(*node);
    if (auto node = top.Required("steps")) {
      if (!node->IsSequence() || node->size() == 0) {
        // An empty value has no place of its own: point at its key.
        context_.Error(node->IsNull() ? *top.KeyNode("steps") : *node, "steps must be a non-empty list");
      } else {
        for (const YAML::Node& item : *node) {
          if (auto step = ReadStep(item)) demo_.steps.push_back(std::move(*step));
        }
      }
    }
    top.Finish();
    if (sink_.has_errors()) return std::nullopt;
    return std::move(demo_);
  }

 private:
  void ReadScenario(const YAML::Node& node) {
    std::optional<std::string> written = yaml::ReadString(node, context_, "scenario");
    if (!written) return;
    demo_.scenario = *written;
    demo_.scenario_path = detail::ResolveBeside(file_, *written);
    std::error_code error;
    if (!fs::is_regular_file(demo_.scenario_path, error)) {
      context_.Error(node, fmt::format("scenario file '{}' not found (looked for {})", *written,
                                       demo_.scenario_path.string()));
      return;
    }
    ScenarioLoadResult loaded = LoadScenario(demo_.scenario_path);
    if (!loaded.scenario) {
      context_.Error(node, fmt::format("scenario '{}' is not valid:", *written));
    }
    sink_.Append(loaded.diagnostics);
    scenario_ = std::move(loaded.scenario);
  }

  std::optional<DemoStep> ReadStep(const YAML::Node& node) {
    MapReader reader(node, context_, "step");
    if (!reader.ok()) return std::nullopt;
    constexpr std::array<std::string_view, 4> kKinds{"look_at", "navigate", "call", "demonstrate"};
    std::vector<std::string_view> given;
    for (std::string_view kind : kKinds) {
      if (reader.Has(kind)) given.push_back(kind);
    }
    DemoStep step;
    step.location = context_.Where(node);
    bool ok = true;
    if (auto value = reader.Optional("node")) {
      if (auto name = detail::ReadName(*value, context_, "node name")) {
        if (auto [it, inserted] = node_names_.emplace(*name, context_.Where(*value)); !inserted) {
          context_.Error(*value, fmt::format("duplicate node name '{}': already used at {}", *name,
                                             detail::LineColumn(it->second)));
          ok = false;
        }
        step.node = *name;
      } else {
        ok = false;
      }
    }
    if (given.size() > 1) {
      context_.Error(*reader.KeyNode(given[1]),
                     fmt::format("a step does one thing; write {} and {} as two steps", given[0], given[1]));
      return std::nullopt;
    }
    if (given.empty()) {
      for (std::string_view kind : kKinds) reader.Optional(kind);
      const int errors = sink_.error_count();
      reader.Finish();
      if (sink_.error_count() == errors)
        context_.Error(node, "a step needs one of: look_at, navigate, call, demonstrate");
      return std::nullopt;
    }
    const YAML::Node value = *reader.Optional(given[0]);
    std::optional<DemoStepSpec> spec;
    if (given[0] == "look_at") spec = ReadLookAt(value);
    if (given[0] == "navigate") spec = ReadNavigate(value);
    if (given[0] == "call") spec = ReadCall(value);
    if (given[0] == "demonstrate") spec = ReadDemonstrate(value);
    reader.Finish();
    if (!spec || !ok) return std::nullopt;
    step.spec = std::move(*spec);
    return step;
  }

  std::optional<DemoStepSpec> ReadLookAt(const YAML::Node& node) {
    MapReader reader(node, context_, "look_at");
    if (!reader.ok()) return std::nullopt;
    DemoLookAt look;
    bool ok = true;
    if (auto value = reader.Optional("pan")) {
      auto pan = detail::ReadInRange(*value, context_, "pan", kHeadPan.lower, kHeadPan.upper, " rad");
      ok = ok && pan.has_value();
      look.pan = pan.value_or(0.0);
    }
    if (auto value = reader.Optional("tilt")) {
      auto tilt = detail::ReadInRange(*value, context_, "tilt", kHeadTilt.lower, kHeadTilt.upper, " rad");
      ok = ok && tilt.has_value();
      look.tilt = tilt.value_or(0.0);
    }
    reader.Finish();
    if (!ok) return std::nullopt;
    return look;
  }

  std::optional<DemoStepSpec> ReadNavigate(const YAML::Node& node) {
    MapReader reader(node, context_, "navigate");
    if (!reader.ok()) return std::nullopt;
    DemoNavigate navigate;
    std::optional<YAML::Node> to = reader.Optional("to");
    std::optional<YAML::Node> pose = reader.Optional("pose");
    reader.Finish();
    if (to && pose) {
      context_.Error(*reader.KeyNode("pose"), "navigate takes to or pose, not both");
      return std::nullopt;
    }
    if (!to && !pose) {
      context_.Error(node, "navigate needs to: <location> or pose: [x, y, yaw]");
      return std::nullopt;
    }
    if (to) {
      std::optional<std::string> name = detail::ReadName(*to, context_, "navigate.to");
      if (!name) return std::nullopt;
      if (scenario_ && FindLocation(*scenario_, *name) == nullptr) {
        context_.Error(*to, fmt::format("navigate.to names '{}', which is not a location of scenario '{}'",
                                        *name, scenario_->name));
        return std::nullopt;
      }
      navigate.to = *name;
    } else {
      std::optional<std::array<double, 3>> read = yaml::ReadArray<3>(*pose, context_, "navigate.pose");
      if (!read) return std::nullopt;
      navigate.pose = *read;
    }
    return navigate;
  }

  std::optional<DemoStepSpec> ReadCall(const YAML::Node& node) {
    MapReader reader(node, context_, "call");
    if (!reader.ok()) return std::nullopt;
    DemoCall call;
    bool ok = false;
    if (auto value = reader.Required("program")) {
      if (auto written = yaml::ReadString(*value, context_, "program")) {
        call.program = *written;
        call.program_path = detail::ResolveBeside(file_, *written);
        std::error_code error;
        if (fs::is_regular_file(call.program_path, error)) {
          ok = true;
        } else {
          context_.Error(*value, fmt::format("program file '{}' not found (looked for {})", *written,
                                             call.program_path.string()));
        }
      }
    }
    reader.Finish();
    if (!ok) return std::nullopt;
    return call;
  }

  std::optional<DemoStepSpec> ReadDemonstrate(const YAML::Node& node) {
    MapReader reader(node, context_, "demonstrate");
    if (!reader.ok()) return std::nullopt;
    DemoDemonstrate demonstrate;
    bool ok = true;
    if (auto value = reader.Required("action")) {
      auto action = detail::ReadName(*value, context_, "action name");
      ok = ok && action.has_value();
      demonstrate.action = action.value_or("");
    } else {
      ok = false;
    }
    if (auto value = reader.Optional("arm")) {
      auto arm = detail::ReadChoice(*value, context_, "arm", {"right", "left"});
      ok = ok && arm.has_value();
      if (arm) demonstrate.arm = *core::pr2::ArmFromName(*arm);
    }
    if (auto value = reader.Required("poses")) {
      if (!value->IsSequence() || value->size() == 0) {
        context_.Error(*value, "poses must be a non-empty list");
        ok = false;
      } else {
        for (const YAML::Node& item : *value) {
          if (auto pose = ReadPose(item)) {
            demonstrate.poses.push_back(*pose);
          } else {
            ok = false;
          }
        }
      }
    } else {
      ok = false;
    }
    reader.Finish();
    if (!ok) return std::nullopt;
    return demonstrate;
  }

  // `relative_to`: an object, a marker (`{marker: ID}` or a marker
  // object's name), a furniture item or drawer, or `base`.
  bool ReadAnchor(const YAML::Node& value, DemoPose& pose) {
    if (value.IsMap()) {
      MapReader reader(value, context_, "relative_to");
      if (!reader.ok()) return false;
      std::optional<YAML::Node> id_node = reader.Required("marker");
      reader.Finish();
      if (!id_node) return false;
      std::optional<long long> id = yaml::ReadInt(*id_node, context_, "marker");
      if (!id) return false;
      if (*id < 0 || *id > kMaxMarkerId) {
        context_.Error(*id_node, fmt::format("marker id must be within 0..{}, not {}", kMaxMarkerId, *id));
        return false;
      }
      pose.anchor = DemoAnchor::kMarker;
      pose.marker_id = static_cast<int>(*id);
      pose.relative_to = fmt::format("marker {}", *id);
      return true;
    }
    std::optional<std::string> name = detail::ReadPlaceName(value, context_, "relative_to");
    if (!name) return false;
    pose.relative_to = *name;
    if (*name == kBaseAnchor) {
      pose.anchor = DemoAnchor::kBase;
      return true;
    }
    if (!scenario_) return true;  // the scenario's own errors are reported
    if (const Object* object = FindObject(*scenario_, *name)) {
      if (const auto* marker = std::get_if<MarkerSpec>(&object->spec)) {
        pose.anchor = DemoAnchor::kMarker;
        pose.marker_id = marker->id;
      }
      return true;
    }
    const size_t dot = name->find('.');
    if (const Furniture* furniture = FindFurniture(*scenario_, name->substr(0, dot))) {
      const std::vector<std::string> parts = PartsOf(*furniture);
      if (dot == std::string::npos ||
          std::find(parts.begin(), parts.end(), name->substr(dot + 1)) != parts.end()) {
        pose.anchor = DemoAnchor::kFurniture;
        return true;
      }
    }
    context_.Error(value,
                   fmt::format("relative_to names '{}', which is not an object of scenario '{}' (nor a "
                               "furniture item, a drawer, {{marker: ID}} or base)",
                               *name, scenario_->name));
    return false;
  }

  std::optional<DemoPose> ReadPose(const YAML::Node& node) {
    MapReader reader(node, context_, "pose");
    if (!reader.ok()) return std::nullopt;
    DemoPose pose;
    pose.location = context_.Where(node);
    bool ok = true;
    if (auto value = reader.Required("relative_to")) {
      ok = ReadAnchor(*value, pose) && ok;
    } else {
      ok = false;
    }
    auto read3 = [&](std::string_view key, std::array<double, 3>& out) {
      if (auto value = reader.Required(key)) {
        if (auto read = yaml::ReadArray<3>(*value, context_, key)) {
          out = *read;
          return;
        }
      }
      ok = false;
    };
    read3("position", pose.position);
    read3("rpy", pose.rpy);
    if (auto value = reader.Required("gripper")) {
      auto state = detail::ReadChoice(*value, context_, "gripper", {"open", "closed"});
      ok = ok && state.has_value();
      if (state) pose.gripper = *core::pr2::GripperFromName(*state);
    } else {
      ok = false;
    }
    if (auto value = reader.Optional("allow_offset")) {
      auto allow = yaml::ReadBool(*value, context_, "allow_offset");
      ok = ok && allow.has_value();
      pose.allow_offset = allow.value_or(false);
    }
    if (auto value = reader.Optional("grasp")) {
      auto grasp = detail::ReadChoice(*value, context_, "grasp", {"object", "none"});
      ok = ok && grasp.has_value();
      pose.empty_close = grasp && *grasp == "none";
      if (grasp && pose.gripper != GripperState::kClosed) {
        context_.Error(*value, "grasp says what a close is meant to grasp; this pose's gripper is open");
        ok = false;
      }
    }
    reader.Finish();
    if (!ok) return std::nullopt;
    return pose;
  }

  fs::path file_;
  Context context_;
  core::DiagnosticSink& sink_;
  Demo demo_;
  std::optional<Scenario> scenario_;
  std::map<std::string, core::SourceLocation> node_names_;
};

}  // namespace

DemoLoadResult ParseDemo(std::string_view text, const std::filesystem::path& file) {
  DemoLoadResult result;
  if (std::optional<YAML::Node> root = yaml::ParseText(text, file.string(), result.diagnostics, "demo")) {
    DemoParser parser(file, result.diagnostics);
    result.demo = parser.Parse(*root);
  }
  if (result.diagnostics.has_errors()) result.demo.reset();
  return result;
}

DemoLoadResult LoadDemo(const std::filesystem::path& file) {
  std::optional<std::string> text = core::ReadFile(file);
  if (!text) {
    DemoLoadResult result;
    result.diagnostics.Error("demo", "cannot read file", {file.string(), 0, 0});
    return result;
  }
  return ParseDemo(*text, file);
}

}  // namespace roboflow::scenario

// Reading and validating *.action.yaml files (docs/actions.md: the
// file, and the landmarks' dims convention).

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "roboflow/actions/action.h"
#include "roboflow/yaml/reader.h"

namespace roboflow::actions {
namespace {

namespace fs = std::filesystem;
using yaml::Context;
using yaml::MapReader;

constexpr std::string_view kRule = "action";
constexpr std::string_view kSuffix = ".action.yaml";

std::string LineColumn(const core::SourceLocation& location) {
  return fmt::format("{}:{}", location.line, location.column);
}

std::string FormatDims(const std::array<double, 3>& dims) {
  return fmt::format("[{}, {}, {}]", dims[0], dims[1], dims[2]);
}

class Parser {
 public:
  Parser(const fs::path& file, core::DiagnosticSink& sink)
      : file_(file), context_{file.string(), &sink, std::string(kRule)}, sink_(sink) {}

  std::optional<Action> Parse(const YAML::Node& root) {
    if (!CheckHeader(root)) return std::nullopt;
    action_.file = file_;
    MapReader top(root, context_, "the action");
    top.Optional("roboflow_action");
    if (auto node = top.Required("name")) ReadName(*node);
    if (auto node = top.Optional("arm")) {
      if (auto arm = ReadArm(*node)) action_.arm = *arm;
    }
    if (auto node = top.Optional("similarity")) {
      if (auto value = yaml::ReadDouble(*node, context_, "similarity")) {
        if (*value <= 0.0) {
          context_.Error(*node, fmt::format("similarity must be a positive distance in m, not {}", *value));
        } else {
          action_.similarity = *value;
        }
      }
    }
    std::optional<YAML::Node> verify = top.Optional("verify");
    if (verify) {
      if (auto value = yaml::ReadBool(*verify, context_, "verify")) action_.verify = *value;
    }
    std::optional<YAML::Node> effect = top.Optional("effect");
    if (auto node = top.Optional("landmarks")) ReadLandmarks(*node);
    // After the landmarks: the effect names two of them.
    if (effect) ReadEffect(*effect);
    if (action_.verify && !action_.effect && verify) {
      context_.Error(*verify,
                     "verify: true needs the demonstration's end relation 'effect: {object, relative_to, "
                     "position}' (record the action again with roboflow demo, which writes it)");
    }
    if (auto node = top.Required("steps")) {
      if (!node->IsSequence() || node->size() == 0) {
        context_.Error(node->IsNull() ? *top.KeyNode("steps") : *node,
                       "steps must be a non-empty list of poses");
      } else {
        int index = 0;
        for (const YAML::Node& item : *node) ReadStep(item, ++index);
      }
    }
    top.Finish();
    if (sink_.has_errors()) return std::nullopt;
    // Steps inherit the action's arm; known only after the whole file is read.
    for (Step& step : action_.steps) {
      if (!step.arm_given) step.arm = action_.arm;
    }
    WarnUnusedLandmarks();
    return std::move(action_);
  }

 private:
  bool CheckHeader(const YAML::Node& root) {
    if (!root.IsMap() || root.begin() == root.end()) {
      context_.Error(root, "an action file must be a mapping that starts with 'roboflow_action: 1'");
      return false;
    }
    const YAML::Node first = root.begin()->first;
    if (!first.IsScalar() || first.Scalar() != "roboflow_action") {
      context_.Error(first, "an action file must start with the key 'roboflow_action'");
      return false;
    }
    const YAML::Node version = root.begin()->second;
    const std::optional<long long> number =
        version.IsScalar() && version.Tag() != "!" ? ReadQuietInt(version) : std::nullopt;
    if (!number || *number != 1) {
      context_.Error(
          version, "version",
          fmt::format("unsupported action format version '{}' (this build reads roboflow_action: 1)",
                      version.IsScalar() ? version.Scalar() : std::string("?")));
      return false;
    }
    return true;
  }

  static std::optional<long long> ReadQuietInt(const YAML::Node& node) {
    core::DiagnosticSink scratch;
    Context quiet{"", &scratch, "version"};
    return yaml::ReadInt(node, quiet, "version");
  }

  void ReadName(const YAML::Node& node) {
    std::optional<std::string> name = yaml::ReadString(node, context_, "name");
    if (!name) return;
    if (!yaml::IsIdentifier(*name)) {
      context_.Error(node, fmt::format("action name '{}' must match [a-z][a-z0-9_]*", *name));
      return;
    }
    action_.name = *name;
    // The program finds an action by file name (<actions>/<name>.action.yaml),
    // so a file whose name disagrees would be found under the wrong name.
    const std::string file_name = file_.filename().string();
    if (file_name.size() > kSuffix.size() && file_name.ends_with(kSuffix)) {
      const std::string stem = file_name.substr(0, file_name.size() - kSuffix.size());
      if (stem != *name) {
        context_.Error(node, fmt::format("action name '{}' does not match its file name '{}' (expected {}{})",
                                         *name, file_name, *name, kSuffix));
      }
    }
  }

  std::optional<Arm> ReadArm(const YAML::Node& node) {
    std::optional<std::string> text = yaml::ReadString(node, context_, "arm");
    if (!text) return std::nullopt;
    if (std::optional<Arm> arm = core::pr2::ArmFromName(*text)) return arm;
    context_.Error(node, fmt::format("arm must be right or left, not '{}'", *text));
    return std::nullopt;
  }

  void ReadLandmarks(const YAML::Node& node) {
    if (node.IsNull()) return;  // `landmarks:` with nothing: an action relative to the base only
    if (!node.IsMap()) {
      context_.Error(node,
                     "landmarks must be a mapping from landmark names to {dims: [...]} or {marker: ID}");
      return;
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node key = it->first;
      std::optional<std::string> name = yaml::ReadString(key, context_, "landmark name");
      if (!name) continue;
      if (!yaml::IsIdentifier(*name)) {
        context_.Error(key, fmt::format("landmark name '{}' must match [a-z][a-z0-9_]*", *name));
        continue;
      }
      if (*name == kBaseFrame) {
        context_.Error(key, "'base' is the robot base frame and cannot name a landmark");
        continue;
      }
      ReadLandmark(*name, key, it->second);
    }
  }

  void ReadLandmark(const std::string& name, const YAML::Node& key, const YAML::Node& value) {
    // Known from here on even if its description is bad, so that steps
    // naming it do not add errors of their own.
    if (auto [it, inserted] = seen_landmarks_.emplace(name, context_.Where(key)); !inserted) {
      context_.Error(
          key, fmt::format("landmark '{}' is defined twice (first at {})", name, LineColumn(it->second)));
      return;
    }
    MapReader reader(value, context_, fmt::format("landmark '{}'", name));
    if (!reader.ok()) return;
    Landmark landmark;
    landmark.name = name;
    landmark.location = context_.Where(key);
    const std::optional<YAML::Node> dims = reader.Optional("dims");
    const std::optional<YAML::Node> marker = reader.Optional("marker");
    reader.Finish();
    if (dims && marker) {
      context_.Error(*reader.KeyNode("marker"),
                     fmt::format("landmark '{}' has both dims and marker: it is either a perceived object "
                                 "(dims) or a fiducial (marker)",
                                 name));
      return;
    }
    if (!dims && !marker) {
      context_.Error(key,
                     fmt::format("landmark '{}' needs dims: [a, b, height] (a perceived object's bounding "
                                 "box, m) or marker: ID (a fiducial)",
                                 name));
      return;
    }
    if (dims) {
      std::optional<std::array<double, 3>> values =
          yaml::ReadArray<3>(*dims, context_, fmt::format("dims of landmark '{}'", name));
      if (!values) return;
      for (double v : *values) {
        if (v <= 0.0) {
          context_.Error(*dims, fmt::format("dims of landmark '{}' must be positive sizes in m, not {}", name,
                                            FormatDims(*values)));
          return;
        }
      }
      std::array<double, 3> sorted = {std::min((*values)[0], (*values)[1]),
                                      std::max((*values)[0], (*values)[1]), (*values)[2]};
      if (sorted != *values) {
        sink_.Warning(
            std::string(kRule),
            fmt::format("dims of landmark '{}' are stored sorted [min(x, y), max(x, y), z]: read {} as {}",
                        name, FormatDims(*values), FormatDims(sorted)),
            context_.Where(*dims));
      }
      landmark.dims = sorted;
    } else {
      std::optional<long long> id =
          yaml::ReadInt(*marker, context_, fmt::format("marker of landmark '{}'", name));
      if (!id) return;
      if (*id < 0 || *id > kMaxMarkerId) {
        context_.Error(
            *marker, fmt::format("marker id {} of landmark '{}' is not an ArUco DICT_4X4_50 id (0..{})", *id,
                                 name, kMaxMarkerId));
        return;
      }
      landmark.marker = static_cast<int>(*id);
    }
    action_.landmarks.push_back(std::move(landmark));
  }

  void ReadEffect(const YAML::Node& node) {
    MapReader reader(node, context_, "effect");
    if (!reader.ok()) return;
    Effect effect;
    effect.location = context_.Where(node);
    bool ok = true;
    auto read_landmark = [&](std::string_view key, std::string& out) {
      std::optional<YAML::Node> value = reader.Required(key);
      if (!value) return false;
      if (key == "object" && value->IsMap()) {
        // `{marker: ID}`: a marker that no step is relative to, looked for
        // only after the steps (a drawer's front, out of view before a push).
        MapReader marker(*value, context_, "effect object");
        std::optional<YAML::Node> id_node = marker.Required("marker");
        marker.Finish();
        if (!id_node) return false;
        std::optional<long long> id = yaml::ReadInt(*id_node, context_, "marker");
        if (!id) return false;
        if (*id < 0 || *id > kMaxMarkerId) {
          context_.Error(*id_node, fmt::format("marker ids are 0..{}, not {}", kMaxMarkerId, *id));
          return false;
        }
        effect.object_marker = static_cast<int>(*id);
        return true;
      }
      std::optional<std::string> name = yaml::ReadString(*value, context_, key);
      if (!name) return false;
      const Landmark* landmark = action_.FindLandmark(*name);
      if (landmark == nullptr) {
        if (seen_landmarks_.count(*name) == 0) {
          context_.Error(*value, fmt::format("effect {}: '{}' is not a landmark of this action ({})", key,
                                             *name, LandmarkList()));
        }
        return false;
      }
      out = *name;
      return true;
    };
    ok = read_landmark("object", effect.object) && ok;
    ok = read_landmark("relative_to", effect.relative_to) && ok;
    if (auto value = reader.Required("position")) {
      auto position = yaml::ReadArray<3>(*value, context_, "effect position");
      ok = ok && position.has_value();
      if (position) effect.position = *position;
    } else {
      ok = false;
    }
    reader.Finish();
    if (ok) action_.effect = effect;
  }

  void ReadStep(const YAML::Node& node, int index) {
    const std::string what = fmt::format("step {}", index);
    MapReader reader(node, context_, what);
    if (!reader.ok()) return;
    Step step;
    step.location = context_.Where(node);
    bool ok = true;
    if (auto value = reader.Required("frame")) {
      if (auto frame = yaml::ReadString(*value, context_, "frame")) {
        if (*frame != kBaseFrame && seen_landmarks_.find(*frame) == seen_landmarks_.end()) {
          context_.Error(
              *value, fmt::format("{}: frame '{}' is neither 'base' nor a landmark of this action ({})", what,
                                  *frame, LandmarkList()));
          ok = false;
        }
        step.frame = *frame;
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    if (auto value = reader.Required("position")) {
      auto position = yaml::ReadArray<3>(*value, context_, "position");
      ok = ok && position.has_value();
      if (position) step.position = *position;
    } else {
      ok = false;
    }
    if (auto value = reader.Required("orientation")) {
      auto q = yaml::ReadArray<4>(*value, context_, "orientation");
      if (q) {
        const double norm =
            std::sqrt((*q)[0] * (*q)[0] + (*q)[1] * (*q)[1] + (*q)[2] * (*q)[2] + (*q)[3] * (*q)[3]);
        if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
          context_.Error(
              *value,
              fmt::format("orientation must be a unit quaternion [w, x, y, z]; its norm is {:.6g}", norm));
          ok = false;
        } else {
          // Written already unit (to the last bits, as the writer does):
          // kept exactly, so that a file reads back to what was written.
          const double scale = std::abs(norm - 1.0) > 1e-9 ? norm : 1.0;
          for (int i = 0; i < 4; ++i) step.orientation[i] = (*q)[i] / scale;
        }
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    if (auto value = reader.Required("gripper")) {
      std::optional<std::string> state = yaml::ReadString(*value, context_, "gripper");
      if (state && *state == "open") {
        step.gripper = Gripper::kOpen;
      } else if (state && *state == "closed") {
        step.gripper = Gripper::kClosed;
      } else {
        if (state) context_.Error(*value, fmt::format("gripper must be open or closed, not '{}'", *state));
        ok = false;
      }
    } else {
      ok = false;
    }
    if (auto value = reader.Optional("grasp")) {
      std::optional<std::string> grasp = yaml::ReadString(*value, context_, "grasp");
      if (grasp && *grasp == "object") {
        step.grasp = Grasp::kObject;
      } else if (grasp && *grasp == "none") {
        step.grasp = Grasp::kNone;
      } else {
        if (grasp) context_.Error(*value, fmt::format("grasp must be object or none, not '{}'", *grasp));
        ok = false;
      }
      if (step.grasp && step.gripper != Gripper::kClosed) {
        context_.Error(*value,
                       fmt::format("{}: grasp says what a close grasped; this step's gripper is open", what));
        ok = false;
      }
    }
    if (auto value = reader.Optional("joints")) {
      auto joints = yaml::ReadArray<7>(*value, context_, "joints (the 7 arm joints, shoulder out)");
      ok = ok && joints.has_value();
      if (joints) step.joints = *joints;
    }
    if (auto value = reader.Optional("arm")) {
      auto arm = ReadArm(*value);
      ok = ok && arm.has_value();
      if (arm) {
        step.arm = *arm;
        step.arm_given = true;
      }
    }
    reader.Finish();
    if (!ok) return;
    used_landmarks_.insert(step.frame);
    action_.steps.push_back(std::move(step));
  }

  std::string LandmarkList() const {
    if (action_.landmarks.empty()) return "it has none";
    std::string list = "its landmarks: ";
    for (size_t i = 0; i < action_.landmarks.size(); ++i) {
      list += (i == 0 ? "" : ", ") + action_.landmarks[i].name;
    }
    return list;
  }

  void WarnUnusedLandmarks() {
    for (const Landmark& landmark : action_.landmarks) {
      if (used_landmarks_.count(landmark.name) == 0) {
        // Still matched at run time (a landmark that must be present), so
        // only a warning.
        sink_.Warning(
            std::string(kRule),
            fmt::format("landmark '{}' is not the frame of any step; it must still be perceived for "
                        "the action to run",
                        landmark.name),
            landmark.location);
      }
    }
  }

  fs::path file_;
  Context context_;
  core::DiagnosticSink& sink_;
  Action action_;
  std::map<std::string, core::SourceLocation> seen_landmarks_;
  std::set<std::string> used_landmarks_;
};

}  // namespace

std::string Effect::ObjectLabel() const {
  return object_marker ? fmt::format("marker {}", *object_marker) : object;
}

std::string_view GraspName(Grasp grasp) { return grasp == Grasp::kObject ? "object" : "none"; }

const Landmark* Action::FindLandmark(std::string_view landmark_name) const {
  for (const Landmark& landmark : landmarks) {
    if (landmark.name == landmark_name) return &landmark;
  }
  return nullptr;
}

ActionLoadResult ParseAction(std::string_view text, const std::filesystem::path& file) {
  ActionLoadResult result;
  std::optional<YAML::Node> root = yaml::ParseText(text, file.string(), result.diagnostics, kRule);
  if (!root) return result;
  Parser parser(file, result.diagnostics);
  result.action = parser.Parse(*root);
  return result;
}

ActionLoadResult LoadAction(const std::filesystem::path& file) {
  ActionLoadResult result;
  std::optional<YAML::Node> root = yaml::ParseFile(file, result.diagnostics, kRule);
  if (!root) return result;
  Parser parser(file, result.diagnostics);
  result.action = parser.Parse(*root);
  return result;
}

void ValidateActionFile(const std::filesystem::path& file, std::string_view text,
                        core::DiagnosticSink& sink) {
  sink.Append(ParseAction(text, file).diagnostics);
}

void CheckActionFile(const std::filesystem::path& file, std::string_view text, core::DiagnosticSink& sink) {
  const ActionLoadResult result = ParseAction(text, file);
  for (const core::Diagnostic& d : result.diagnostics.diagnostics()) {
    if (d.severity == core::Severity::kError) sink.Add(d);
  }
}

}  // namespace roboflow::actions

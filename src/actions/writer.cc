// Writing actions back as *.action.yaml text (what `roboflow demo` records).

#include <fmt/format.h>

#include "roboflow/actions/action.h"

namespace roboflow::actions {
namespace {

// fmt's "{}" of a double is the shortest text that reads back to the same
// value; a YAML reader could still take "1e-05"-like text for a string only
// in YAML 1.1 without a dot, so exponents always carry one.
std::string Number(double value) {
  if (value == 0.0) return "0";  // also -0.0: no "-0" in files people read
  std::string text = fmt::format("{}", value);
  const size_t e = text.find_first_of("eE");
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

template <size_t N>
std::string List(const std::array<double, N>& values) {
  std::string text = "[";
  for (size_t i = 0; i < N; ++i) text += (i == 0 ? "" : ", ") + Number(values[i]);
  return text + "]";
}

}  // namespace

std::string WriteActionYaml(const Action& action, const std::vector<std::string>& step_comments) {
  std::string out;
  out += "roboflow_action: 1\n";
  out += fmt::format("name: {}\n", action.name);
  out += fmt::format("arm: {}\n", ArmName(action.arm));
  out += fmt::format("similarity: {}\n", Number(action.similarity));
  // Only when set, so that files recorded before the keys existed write back
  // as they were.
  if (action.verify) out += "verify: true\n";
  if (action.effect) {
    const actions::Effect& effect = *action.effect;
    const std::string object =
        effect.object_marker ? fmt::format("{{marker: {}}}", *effect.object_marker) : effect.object;
    out += fmt::format("effect: {{object: {}, relative_to: {}, position: {}}}\n", object, effect.relative_to,
                       List(effect.position));
  }
  if (action.landmarks.empty()) {
    out += "landmarks: {}\n";
  } else {
    out += "landmarks:\n";
    for (const Landmark& landmark : action.landmarks) {
      if (landmark.marker) {
        out += fmt::format("  {}: {{marker: {}}}\n", landmark.name, *landmark.marker);
      } else {
        out += fmt::format("  {}: {{dims: {}}}\n", landmark.name,
                           List(landmark.dims.value_or(std::array<double, 3>{})));
      }
    }
  }
  out += "steps:\n";
  for (size_t i = 0; i < action.steps.size(); ++i) {
    const Step& step = action.steps[i];
    if (i < step_comments.size() && !step_comments[i].empty()) {
      // One comment line: a newline in the text would end the comment.
      std::string comment = step_comments[i];
      for (char& c : comment) {
        if (c == '\n' || c == '\r') c = ' ';
      }
      out += fmt::format("  # {}\n", comment);
    }
    out += fmt::format("  - {{frame: {}, position: {}, orientation: {}, gripper: {}", step.frame,
                       List(step.position), List(step.orientation), GripperName(step.gripper));
    if (step.grasp) out += fmt::format(", grasp: {}", GraspName(*step.grasp));
    if (step.arm_given) out += fmt::format(", arm: {}", ArmName(step.arm));
    if (step.joints) out += fmt::format(", joints: {}", List(*step.joints));
    out += "}\n";
  }
  return out;
}

}  // namespace roboflow::actions

#include "roboflow/core/pr2.h"

namespace roboflow::core::pr2 {

std::string_view ArmName(Arm arm) { return arm == Arm::kRight ? "right" : "left"; }
std::string_view GripperName(Gripper gripper) { return gripper == Gripper::kOpen ? "open" : "closed"; }
std::string_view ArmPrefix(Arm arm) { return arm == Arm::kRight ? "r_" : "l_"; }

std::optional<Arm> ArmFromName(std::string_view name) {
  if (name == "right") return Arm::kRight;
  if (name == "left") return Arm::kLeft;
  return std::nullopt;
}

std::optional<Gripper> GripperFromName(std::string_view name) {
  if (name == "open") return Gripper::kOpen;
  if (name == "closed") return Gripper::kClosed;
  return std::nullopt;
}

}  // namespace roboflow::core::pr2

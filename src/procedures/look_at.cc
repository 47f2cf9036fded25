// look_at on the simulated PR2 (docs/procedures.md).

#include "roboflow/procedures/look_at.h"

#include "roboflow/procedures/outputs.h"
#include "roboflow/procedures/trace_json.h"

namespace roboflow::procedures {

std::string LookAt(SimRobot& robot, double pan, double tilt, nlohmann::json& details) {
  control::HeadController& head = robot.head();
  const control::HeadCommand command = head.LookAt(robot.data(), pan, tilt);
  details["commanded"] = {Round(command.pan), Round(command.tilt)};
  details["clamped"] = command.clamped;
  details["duration"] = Round(command.duration, 4);
  const bool settled = robot.Advance([&] { return head.Settled(robot.data()); }, command.duration + 2.0);
  // look_at has no failure output: a head that did not settle still looks
  // about there; the trace says so.
  details["settled"] = settled;
  return std::string(output::kDone);
}

}  // namespace roboflow::procedures

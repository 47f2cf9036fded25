// The procedures' trace details as JSON (docs/procedures.md).

#include "roboflow/procedures/trace_json.h"

#include <cmath>

namespace roboflow::procedures {
namespace {

using nlohmann::json;

double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

double Round(double value, int digits) {
  if (!std::isfinite(value)) return value;
  const double scale = std::pow(10.0, digits);
  const double rounded = std::round(value * scale) / scale;
  return rounded == 0.0 ? 0.0 : rounded;  // no -0 in traces
}

json PoseJson(const control::Pose& pose) {
  const Eigen::Quaterniond q = pose.q.normalized();
  return {{"position", Rounded(pose.p)},
          {"orientation", json::array({Round(q.w()), Round(q.x()), Round(q.y()), Round(q.z())})}};
}

json ObjectsJson(const std::vector<perception::PerceivedObject>& objects) {
  json list = json::array();
  for (size_t i = 0; i < objects.size(); ++i) {
    const perception::PerceivedObject& o = objects[i];
    list.push_back({{"index", i},
                    {"dims", Rounded(o.dims, 4)},
                    {"position", Rounded(o.X_BL.translation(), 4)},
                    {"yaw", Round(YawOf(o.X_BL.linear()), 4)},
                    {"symmetric", o.symmetric},
                    {"complete", o.complete()},
                    {"on_support", o.on_support},
                    {"support", o.support},
                    {"support_height", Round(o.support_height, 4)},
                    {"color", Rounded(o.mean_rgb, 3)},
                    {"pixels", o.pixel_count}});
  }
  return list;
}

json MarkersJson(const std::vector<perception::PerceivedMarker>& markers) {
  json list = json::array();
  for (size_t i = 0; i < markers.size(); ++i) {
    const perception::PerceivedMarker& m = markers[i];
    list.push_back({{"index", i},
                    {"id", m.id},
                    {"position", Rounded(m.X_BM.translation(), 4)},
                    {"distance", Round(m.distance, 4)}});
  }
  return list;
}

json IkJson(const control::IkResult& ik) {
  return {{"reachable", ik.success},
          {"position_error", Round(ik.position_error, 6)},
          {"orientation_error", Round(ik.orientation_error, 6)},
          {"within_limits", ik.within_limits},
          {"attempts", ik.attempts},
          {"iterations", ik.iterations},
          {"joints", Rounded(ik.joints, 5)}};
}

json MotionJson(const control::MotionReport& report) {
  json contacts = json::array();
  for (const control::ArmContact& contact : report.contacts) {
    contacts.push_back(
        {{"link", contact.link}, {"other", contact.other}, {"force", Round(contact.force, 2)}});
  }
  json move = {{"outcome", report.outcome == control::MotionOutcome::kReached ? "reached" : "obstructed"},
               {"requested_duration", Round(report.requested_duration, 4)},
               {"planned_duration", Round(report.planned_duration, 4)},
               {"time_taken", Round(report.time_taken, 4)},
               {"worst_joint", report.worst_joint_name},
               {"worst_error", Round(report.worst_error, 5)},
               {"tool_position_error", Round(report.tool_position_error, 5)},
               {"tool_orientation_error", Round(report.tool_orientation_error, 5)},
               {"contacts", contacts}};
  if (report.outcome == control::MotionOutcome::kObstructed) {
    move["cause"] = std::string(control::ObstructionCauseName(report.cause));
  }
  return move;
}

json GraspJson(const control::GraspReport& grasp) {
  return {{"outcome", grasp.outcome == control::GraspOutcome::kObject ? "object" : "empty"},
          {"gap", Round(grasp.gap, 5)},
          {"stopped_early", grasp.stopped_early},
          {"pads_touching", {grasp.contacts.touching[0], grasp.contacts.touching[1]}},
          {"time_taken", Round(grasp.time_taken, 4)},
          {"timed_out", grasp.timed_out}};
}

}  // namespace roboflow::procedures

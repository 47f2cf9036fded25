#include "roboflow/nav/follower.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roboflow::nav {
namespace {

constexpr double kTiny = 1e-9;
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// Scales the planar part of `v` down to `limit` (norm) and clamps the rate.
Eigen::Vector3d ClampVelocity(Eigen::Vector3d v, double speed, double yaw_rate) {
  const double norm = v.head<2>().norm();
  if (norm > speed) v.head<2>() *= speed / norm;
  v.z() = std::clamp(v.z(), -yaw_rate, yaw_rate);
  return v;
}

}  // namespace

Trajectory::Trajectory(const Path& path, const BaseLimits& limits, const Eigen::Vector3d& initial_velocity,
                       double corner_deviation, double corner_yaw_deviation)
    : path_(path) {
  const double vmax = limits.max_speed;
  // Progress per radian of turn, so that ds/dt <= vmax also bounds the yaw rate.
  const double c = limits.max_speed / limits.max_yaw_rate;
  for (size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    Segment seg;
    seg.from = path.waypoints[i];
    seg.to = path.waypoints[i + 1];
    seg.waypoint = static_cast<int>(i);
    const double L = (seg.to.position() - seg.from.position()).norm();
    const double turn = std::abs(seg.to.yaw - seg.from.yaw);
    seg.length = std::max(L, c * turn);
    if (seg.length < kTiny) continue;
    const double a_trans = L > kTiny ? limits.max_accel * seg.length / L : kUnbounded;
    const double a_turn = turn > kTiny ? limits.max_yaw_accel * seg.length / turn : kUnbounded;
    seg.accel = std::min(a_trans, a_turn);
    segments_.push_back(seg);
  }
  const size_t n = segments_.size();
  if (n == 0) return;

  // Rates per unit progress rate: translation (2-D) and turn.
  auto rates = [](const Segment& s) {
    return Eigen::Vector3d((s.to.x - s.from.x) / s.length, (s.to.y - s.from.y) / s.length,
                           (s.to.yaw - s.from.yaw) / s.length);
  };
  std::vector<double> v(n + 1, vmax);
  {
    const Eigen::Vector3d r = rates(segments_[0]);
    double along = 0.0;
    if (r.head<2>().squaredNorm() > kTiny) {
      along = initial_velocity.head<2>().dot(r.head<2>()) / r.head<2>().squaredNorm();
    } else if (std::abs(r.z()) > kTiny) {
      along = initial_velocity.z() / r.z();
    }
    v[0] = std::clamp(along, 0.0, vmax);
  }
  v[n] = 0.0;
  const double max_jump = std::sqrt(8.0 * limits.max_accel * corner_deviation);
  const double max_turn_jump = std::sqrt(8.0 * limits.max_yaw_accel * corner_yaw_deviation);
  for (size_t k = 1; k < n; ++k) {
    const Eigen::Vector3d jump = rates(segments_[k]) - rates(segments_[k - 1]);
    const double jt = jump.head<2>().norm();
    const double jr = std::abs(jump.z());
    if (jt > kTiny) v[k] = std::min(v[k], max_jump / jt);
    if (jr > kTiny) v[k] = std::min(v[k], max_turn_jump / jr);
  }
  for (size_t k = 0; k < n; ++k) {
    v[k + 1] = std::min(v[k + 1], std::sqrt(v[k] * v[k] + 2.0 * segments_[k].accel * segments_[k].length));
  }
  for (size_t k = n; k-- > 0;) {
    v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2.0 * segments_[k].accel * segments_[k].length));
  }

  // Corner blends: the velocity jump at waypoint k is spread over a window
  // centred on it, driven at constant progress rate v[k] (so the blend's
  // acceleration does not add to the profile's). Each segment therefore
  // starts and ends with a short cruise at its end speeds.
  std::vector<double> window(n + 1, 0.0);
  std::vector<Eigen::Vector3d> jump(n + 1, Eigen::Vector3d::Zero());
  for (size_t k = 1; k < n; ++k) {
    jump[k] = v[k] * (rates(segments_[k]) - rates(segments_[k - 1]));
    window[k] =
        std::max(jump[k].head<2>().norm() / limits.max_accel, std::abs(jump[k].z()) / limits.max_yaw_accel);
    if (v[k] <= kTiny) window[k] = 0.0;
  }
  // A window may take at most half of each neighbouring segment.
  for (size_t k = 1; k < n; ++k) {
    const double room = 0.5 * std::min(segments_[k - 1].length, segments_[k].length);
    if (0.5 * v[k] * window[k] > room) window[k] = 2.0 * room / v[k];
  }

  double t = 0.0;
  for (size_t k = 0; k < n; ++k) {
    Segment& s = segments_[k];
    const double a = s.accel;
    s.v_start = v[k];
    s.v_end = v[k + 1];
    s.lead = 0.5 * v[k] * window[k];
    s.tail = 0.5 * v[k + 1] * window[k + 1];
    const double middle = std::max(0.0, s.length - s.lead - s.tail);
    const double peak2 = 0.5 * (2.0 * a * middle + s.v_start * s.v_start + s.v_end * s.v_end);
    s.v_peak = std::max({std::min(vmax, std::sqrt(peak2)), s.v_start, s.v_end});
    s.t_lead = 0.5 * window[k];
    s.t_accel = (s.v_peak - s.v_start) / a;
    s.t_decel = (s.v_peak - s.v_end) / a;
    const double d_accel = (s.v_peak * s.v_peak - s.v_start * s.v_start) / (2.0 * a);
    const double d_decel = (s.v_peak * s.v_peak - s.v_end * s.v_end) / (2.0 * a);
    const double cruise = std::max(0.0, middle - d_accel - d_decel);
    s.t_cruise = s.v_peak > kTiny ? cruise / s.v_peak : 0.0;
    s.t_tail = 0.5 * window[k + 1];
    s.t0 = t;
    t += s.t_lead + s.t_accel + s.t_cruise + s.t_decel + s.t_tail;
    if (k >= 1 && window[k] > kTiny) blends_.push_back({s.t0, window[k], jump[k]});
  }
  duration_ = t;
}

TrajectorySample Trajectory::At(double t) const {
  TrajectorySample sample;
  if (path_.waypoints.empty()) return sample;
  if (segments_.empty() || t >= duration_) {
    sample.pose = path_.waypoints.back();
    sample.segment = std::max(0, static_cast<int>(path_.waypoints.size()) - 2);
    return sample;
  }
  t = std::max(t, 0.0);
  size_t k = 0;
  while (k + 1 < segments_.size() && segments_[k + 1].t0 <= t) ++k;
  const Segment& s = segments_[k];
  const double a = s.accel;
  double tau = t - s.t0;
  double progress = 0.0;
  double rate = 0.0;
  // Phases: lead (cruise at v_start), accelerate, cruise, decelerate, tail
  // (cruise at v_end).
  const double d_accel = s.v_start * s.t_accel + 0.5 * a * s.t_accel * s.t_accel;
  const double d_decel = s.v_peak * s.t_decel - 0.5 * a * s.t_decel * s.t_decel;
  if (tau < s.t_lead) {
    progress = s.v_start * tau;
    rate = s.v_start;
  } else if ((tau -= s.t_lead) < s.t_accel) {
    progress = s.lead + s.v_start * tau + 0.5 * a * tau * tau;
    rate = s.v_start + a * tau;
  } else if ((tau -= s.t_accel) < s.t_cruise) {
    progress = s.lead + d_accel + s.v_peak * tau;
    rate = s.v_peak;
  } else if ((tau -= s.t_cruise) < s.t_decel) {
    progress = s.lead + d_accel + s.v_peak * s.t_cruise + s.v_peak * tau - 0.5 * a * tau * tau;
    rate = std::max(0.0, s.v_peak - a * tau);
  } else {
    tau = std::min(tau - s.t_decel, s.t_tail);
    progress = s.lead + d_accel + s.v_peak * s.t_cruise + d_decel + s.v_end * tau;
    rate = s.v_end;
  }
  const double f = std::clamp(progress / s.length, 0.0, 1.0);
  sample.pose = {s.from.x + f * (s.to.x - s.from.x), s.from.y + f * (s.to.y - s.from.y),
                 s.from.yaw + f * (s.to.yaw - s.from.yaw)};
  sample.velocity = rate * Eigen::Vector3d((s.to.x - s.from.x) / s.length, (s.to.y - s.from.y) / s.length,
                                           (s.to.yaw - s.from.yaw) / s.length);
  sample.segment = s.waypoint;
  for (const Blend& blend : blends_) {
    const double from_corner = t - blend.time;
    if (std::abs(from_corner) >= 0.5 * blend.window) continue;
    const double into = from_corner + 0.5 * blend.window;
    const Eigen::Vector3d dp =
        0.5 * blend.jump / blend.window * into * into - blend.jump * std::max(from_corner, 0.0);
    const Eigen::Vector3d dv =
        blend.jump / blend.window * into - (from_corner >= 0.0 ? blend.jump : Eigen::Vector3d::Zero());
    sample.pose.x += dp.x();
    sample.pose.y += dp.y();
    sample.pose.yaw += dp.z();
    sample.velocity += dv;
  }
  return sample;
}

PathFollower::PathFollower(const BaseLayout& base, FollowerOptions options)
    : base_(base), options_(options) {}

void PathFollower::StartFromMeasured(const mjData* data) {
  if (!have_command_) {
    command_ = base_.Velocity(data);
    have_command_ = true;
  }
}

void PathFollower::Follow(const Path& path, const mjData* data) {
  StartFromMeasured(data);
  BaseLimits profile = options_.limits;
  profile.max_speed *= options_.profile_fraction;
  profile.max_yaw_rate *= options_.profile_fraction;
  profile.max_accel *= options_.profile_fraction;
  profile.max_yaw_accel *= options_.profile_fraction;
  trajectory_ = Trajectory(path, profile, command_, options_.corner_deviation, options_.corner_yaw_deviation);
  start_time_ = data->time;
  segment_ = 0;
  still_since_ = -1.0;
  state_ = trajectory_.empty() ? FollowerState::kIdle : FollowerState::kTracking;
  hold_valid_ = false;
}

void PathFollower::Stop(const mjData* data) {
  StartFromMeasured(data);
  state_ = FollowerState::kStopping;
  hold_valid_ = false;
}

double PathFollower::elapsed(const mjData* data) const {
  return std::min(data->time - start_time_, trajectory_.duration());
}

void PathFollower::Update(const mjModel* model, mjData* data) {
  StartFromMeasured(data);
  const double dt = model->opt.timestep;
  const BaseLimits& limits = options_.limits;
  const Pose2d X_MB = base_.Pose(data);
  Eigen::Vector3d desired = Eigen::Vector3d::Zero();
  auto feedback = [&](const Pose2d& reference) {
    return Eigen::Vector3d(options_.position_gain * (reference.x - X_MB.x),
                           options_.position_gain * (reference.y - X_MB.y),
                           options_.yaw_gain * WrapAngle(reference.yaw - X_MB.yaw));
  };
  switch (state_) {
    case FollowerState::kTracking:
    case FollowerState::kArrived: {
      const double tau = data->time - start_time_;
      const TrajectorySample ref = trajectory_.At(tau);
      segment_ = ref.segment;
      desired = ref.velocity + feedback(ref.pose);
      if (state_ == FollowerState::kTracking && tau >= trajectory_.duration()) {
        const Eigen::Vector3d v = base_.Velocity(data);
        const double position_error = (ref.pose.position() - X_MB.position()).norm();
        const double yaw_error = std::abs(WrapAngle(ref.pose.yaw - X_MB.yaw));
        const bool still =
            v.head<2>().norm() <= options_.settle_speed && std::abs(v.z()) <= options_.settle_yaw_rate;
        if (!still) {
          still_since_ = -1.0;
        } else if (still_since_ < 0.0) {
          still_since_ = data->time;
        }
        const bool tight = position_error <= options_.arrive_position && yaw_error <= options_.arrive_yaw;
        const bool within =
            position_error <= options_.position_tolerance && yaw_error <= options_.yaw_tolerance;
        if (still && (tight || (within && data->time - still_since_ >= options_.settle_time))) {
          state_ = FollowerState::kArrived;
        }
      }
      break;
    }
    case FollowerState::kStopping:
      desired = Eigen::Vector3d::Zero();
      break;
    case FollowerState::kIdle:
      if (!hold_valid_) {
        hold_ = X_MB;
        hold_valid_ = true;
      }
      desired = feedback(hold_);
      break;
  }
  desired = ClampVelocity(desired, limits.max_speed, limits.max_yaw_rate);
  // Rate-limit against the previous command: the commanded acceleration
  // stays within the limits whatever the feedback asks for.
  Eigen::Vector3d change = desired - command_;
  const double max_change = limits.max_accel * dt;
  const double norm = change.head<2>().norm();
  if (norm > max_change) change.head<2>() *= max_change / norm;
  change.z() = std::clamp(change.z(), -limits.max_yaw_accel * dt, limits.max_yaw_accel * dt);
  command_ += change;
  command_rate_ = change / dt;
  if (state_ == FollowerState::kStopping && command_.isZero(0.0)) {
    state_ = FollowerState::kIdle;
    hold_valid_ = false;
  }
  Write(model, data, command_);
}

void PathFollower::Write(const mjModel* model, mjData* data, const Eigen::Vector3d& command) {
  const double dt = model->opt.timestep;
  if (!setpoint_valid_) {
    for (int i = 0; i < 3; ++i) setpoint_[i] = data->qpos[base_.axes[i].qpos];
    setpoint_valid_ = true;
  }
  for (int i = 0; i < 3; ++i) {
    const BaseAxis& axis = base_.axes[i];
    double ctrl = command[i];
    if (axis.drive == BaseDrive::kVelocity && options_.lag_compensation) {
      const double kv = model->actuator_gainprm[mjNGAIN * axis.actuator];
      const double inertia = data->qM[model->dof_Madr[axis.dof]];
      ctrl += inertia / kv * command_rate_[i];
    }
    if (axis.drive == BaseDrive::kPosition) {
      const double q = data->qpos[axis.qpos];
      setpoint_[i] = std::clamp(setpoint_[i] + command[i] * dt, q - options_.max_setpoint_lead,
                                q + options_.max_setpoint_lead);
      ctrl = setpoint_[i];
    }
    data->ctrl[axis.actuator] = std::clamp(ctrl, axis.ctrl_min, axis.ctrl_max);
  }
}

}  // namespace roboflow::nav

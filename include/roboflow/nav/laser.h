#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

namespace roboflow::nav {

// The PR2 base Hokuyo (fact table: 640 samples over +-2.2689 rad = +-130 deg,
// 0.08-10 m, 20 Hz).
struct LaserOptions {
  std::string site = "base_laser";  // scan origin; x forward, scans in its x-y plane
  int samples = 640;
  double min_angle = -2.2689;  // rad, about the site's z, 0 = the site's x
  double max_angle = 2.2689;
  double range_min = 0.08;  // m; closer returns are invalid, as on the device
  double range_max = 10.0;
  double rate_hz = 20.0;  // scans per second of simulated time
};

// One scan. ranges[i] is the distance along beam i, +infinity when the beam
// had no valid return (nothing within range_min..range_max).
struct LaserScan {
  double time = 0.0;
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();      // scan origin in the world
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  // scan frame in the world
  std::vector<double> angles;
  std::vector<double> ranges;
  // Geom hit by each beam (-1: none). Ground truth for tests and reports;
  // the navigator only uses the ranges.
  std::vector<int> geoms;

  bool Valid(int i) const;
  // Where beam i ended, in the world (only for valid beams).
  Eigen::Vector3d HitPoint(int i) const;
  Eigen::Vector3d Direction(int i) const;  // unit, in the world
};

// A planar fan of ray casts from a site. The robot's own geoms are left out
// (the caller's body mask, so it works whatever geom groups the robot uses),
// as are visual-only geoms (contype = conaffinity = 0): what the laser sees
// is what the base can bump into. Each beam is intersected with the
// candidate geoms through MuJoCo's own ray-geom functions (mju_rayGeom,
// mj_rayMesh, mj_rayHfield), after bounding-sphere culling per scan and per
// beam; mj_ray itself can exclude only one body and skips geoms whose rgba
// alpha is 0, which would make collision-only geoms invisible.
class Laser {
 public:
  // Throws NavConfigError when the site is missing or the options are bad.
  Laser(const mjModel* model, const std::vector<bool>& robot_body, LaserOptions options = {});

  // True when a scan is due at `time`: scans fall on a fixed 1/rate grid of
  // simulated time starting at the first scan.
  bool Due(double time) const { return !started_ || time + 1e-9 >= next_time_; }
  // Casts the fan in the current kinematics of `data` and schedules the next
  // scan. Call when Due().
  LaserScan Scan(const mjModel* model, const mjData* data);
  // Casts without touching the schedule.
  LaserScan Cast(const mjModel* model, const mjData* data) const;

  const LaserOptions& options() const { return options_; }
  int site() const { return site_; }
  int scans() const { return scans_; }
  const std::vector<int>& candidate_geoms() const { return candidates_; }

 private:
  LaserOptions options_;
  int site_ = -1;
  std::vector<int> candidates_;
  std::vector<double> cos_;
  std::vector<double> sin_;
  bool started_ = false;
  double next_time_ = 0.0;
  int scans_ = 0;
};

}  // namespace roboflow::nav

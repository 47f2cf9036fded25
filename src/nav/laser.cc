#include "roboflow/nav/laser.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "roboflow/nav/robot_base.h"

namespace roboflow::nav {

bool LaserScan::Valid(int i) const { return std::isfinite(ranges[i]); }

Eigen::Vector3d LaserScan::Direction(int i) const {
  return R_WS * Eigen::Vector3d(std::cos(angles[i]), std::sin(angles[i]), 0.0);
}

Eigen::Vector3d LaserScan::HitPoint(int i) const { return p_WS + ranges[i] * Direction(i); }

Laser::Laser(const mjModel* model, const std::vector<bool>& robot_body, LaserOptions options)
    : options_(std::move(options)) {
  site_ = mj_name2id(model, mjOBJ_SITE, options_.site.c_str());
  if (site_ < 0) throw NavConfigError(fmt::format("the model has no laser site '{}'", options_.site));
  if (options_.samples < 1)
    throw NavConfigError(fmt::format("laser samples must be >= 1, got {}", options_.samples));
  if (!(options_.max_angle >= options_.min_angle) || !(options_.range_max > options_.range_min) ||
      !(options_.range_min >= 0.0) || !(options_.rate_hz > 0.0)) {
    throw NavConfigError(
        "laser options need min_angle <= max_angle, 0 <= range_min < range_max, rate_hz > 0");
  }
  if (static_cast<int>(robot_body.size()) != model->nbody) {
    throw NavConfigError("the robot body mask does not match the model's bodies");
  }
  for (int g = 0; g < model->ngeom; ++g) {
    if (robot_body[model->geom_bodyid[g]]) continue;
    if (model->geom_contype[g] == 0 && model->geom_conaffinity[g] == 0) continue;
    candidates_.push_back(g);
  }
  const int n = options_.samples;
  for (int i = 0; i < n; ++i) {
    const double a = n == 1 ? options_.min_angle
                            : options_.min_angle + (options_.max_angle - options_.min_angle) * i / (n - 1);
    cos_.push_back(std::cos(a));
    sin_.push_back(std::sin(a));
  }
}

LaserScan Laser::Scan(const mjModel* model, const mjData* data) {
  LaserScan scan = Cast(model, data);
  const double period = 1.0 / options_.rate_hz;
  if (!started_) {
    started_ = true;
    next_time_ = data->time;
  }
  // Stay on the fixed grid of scan times even if a call came late.
  while (next_time_ <= data->time + 1e-9) next_time_ += period;
  ++scans_;
  return scan;
}

LaserScan Laser::Cast(const mjModel* model, const mjData* data) const {
  LaserScan scan;
  scan.time = data->time;
  scan.p_WS = Eigen::Vector3d(data->site_xpos[3 * site_], data->site_xpos[3 * site_ + 1],
                              data->site_xpos[3 * site_ + 2]);
  scan.R_WS = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data->site_xmat + 9 * site_);
  const int n = options_.samples;
  scan.angles.resize(static_cast<size_t>(n));
  scan.ranges.assign(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  scan.geoms.assign(static_cast<size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    scan.angles[i] = n == 1 ? options_.min_angle
                            : options_.min_angle + (options_.max_angle - options_.min_angle) * i / (n - 1);
  }

  // Per scan: keep geoms whose bounding sphere reaches the scan plane within
  // range (planes have no bound and always stay).
  const Eigen::Vector3d normal = scan.R_WS.col(2);
  struct Candidate {
    int geom;
    Eigen::Vector3d offset;  // geom centre minus scan origin
    double rbound;
  };
  std::vector<Candidate> near;
  for (int g : candidates_) {
    const Eigen::Vector3d centre(data->geom_xpos[3 * g], data->geom_xpos[3 * g + 1],
                                 data->geom_xpos[3 * g + 2]);
    const Eigen::Vector3d offset = centre - scan.p_WS;
    const double rbound = model->geom_rbound[g];
    const bool unbounded = model->geom_type[g] == mjGEOM_PLANE || rbound <= 0.0;
    if (!unbounded) {
      if (std::abs(normal.dot(offset)) > rbound) continue;
      if (offset.norm() - rbound > options_.range_max) continue;
    }
    near.push_back({g, offset, unbounded ? -1.0 : rbound});
  }

  const mjtNum* pnt = data->site_xpos + 3 * site_;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d dir = scan.R_WS * Eigen::Vector3d(cos_[i], sin_[i], 0.0);
    const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
    double best = options_.range_max;
    int best_geom = -1;
    for (const Candidate& c : near) {
      if (c.rbound > 0.0) {
        const double along = c.offset.dot(dir);
        if (along < -c.rbound || along - c.rbound > best) continue;
        if (c.offset.squaredNorm() - along * along > c.rbound * c.rbound) continue;
      }
      const int g = c.geom;
      double distance = -1.0;
      switch (model->geom_type[g]) {
        case mjGEOM_MESH:
          distance = mj_rayMesh(model, data, g, pnt, vec);
          break;
        case mjGEOM_HFIELD:
          distance = mj_rayHfield(model, data, g, pnt, vec);
          break;
        default:
          distance = mju_rayGeom(data->geom_xpos + 3 * g, data->geom_xmat + 9 * g, model->geom_size + 3 * g,
                                 pnt, vec, model->geom_type[g]);
      }
      if (distance >= 0.0 && distance <= best) {
        best = distance;
        best_geom = g;
      }
    }
    if (best_geom >= 0 && best >= options_.range_min) {
      scan.ranges[i] = best;
      scan.geoms[i] = best_geom;
    }
  }
  return scan;
}

}  // namespace roboflow::nav

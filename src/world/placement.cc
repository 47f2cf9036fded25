#include "roboflow/world/placement.h"

#include <algorithm>
#include <cmath>

namespace roboflow::world {
namespace {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

// Separating-axis test of two rectangles; true when they interpenetrate by
// more than `tolerance` along every axis.
bool RectanglesOverlap(const UprightBox& a, const UprightBox& b, double tolerance) {
  const std::array<double, 2> axes_a[2] = {{std::cos(a.yaw), std::sin(a.yaw)},
                                           {-std::sin(a.yaw), std::cos(a.yaw)}};
  const std::array<double, 2> axes_b[2] = {{std::cos(b.yaw), std::sin(b.yaw)},
                                           {-std::sin(b.yaw), std::cos(b.yaw)}};
  const Vec2 d{b.center[0] - a.center[0], b.center[1] - a.center[1]};
  auto radius = [](const UprightBox& box, const std::array<double, 2>(&axes)[2], const Vec2& axis) {
    return box.half[0] * std::abs(axes[0][0] * axis[0] + axes[0][1] * axis[1]) +
           box.half[1] * std::abs(axes[1][0] * axis[0] + axes[1][1] * axis[1]);
  };
  for (const auto* axes : {&axes_a, &axes_b}) {
    for (const auto& axis : *axes) {
      const double distance = std::abs(d[0] * axis[0] + d[1] * axis[1]);
      if (distance >= radius(a, axes_a, axis) + radius(b, axes_b, axis) - tolerance) return false;
    }
  }
  return true;
}

// Is the footprint `inner` inside the container's interior (its frame at
// `container`'s centre and yaw)?
bool InsideInterior(const UprightBox& container, const Vec2& interior, const UprightBox& inner) {
  const double c = std::cos(container.yaw), s = std::sin(container.yaw);
  const double dx = inner.center[0] - container.center[0], dy = inner.center[1] - container.center[1];
  const Vec2 local{c * dx + s * dy, -s * dx + c * dy};
  const double yaw = inner.yaw - container.yaw;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double reach_x = std::abs(cy) * inner.half[0] + std::abs(sy) * inner.half[1];
  const double reach_y = std::abs(sy) * inner.half[0] + std::abs(cy) * inner.half[1];
  return std::abs(local[0]) + reach_x <= interior[0] / 2 + kFitTolerance &&
         std::abs(local[1]) + reach_y <= interior[1] / 2 + kFitTolerance;
}

// Can `box` stand inside `occupant` instead of overlapping it?
bool StandsInside(const Occupant& occupant, const UprightBox& box) {
  return occupant.container && occupant.upright && InsideInterior(occupant.box, occupant.interior, box) &&
         std::abs(occupant.box.z_low - box.z_low) < occupant.height_tolerance;
}

}  // namespace

UprightBox UprightBoxAt(const Vec3& p_W, double yaw, const Vec3& size) {
  return {{p_W[0], p_W[1]}, yaw, {size[0] / 2, size[1] / 2}, p_W[2] - size[2] / 2, p_W[2] + size[2] / 2};
}

bool BoxesOverlap(const UprightBox& a, const UprightBox& b) {
  if (a.z_high - kOverlapTolerance <= b.z_low || b.z_high - kOverlapTolerance <= a.z_low) return false;
  return RectanglesOverlap(a, b, kOverlapTolerance);
}

double Overhang(const SurfaceGeometry& surface, const Vec2& at, double yaw, const Vec2& half) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double reach_x = std::abs(c) * half[0] + std::abs(s) * half[1];
  const double reach_y = std::abs(s) * half[0] + std::abs(c) * half[1];
  const double dx = std::abs(at[0] - surface.center[0]) + reach_x - surface.half[0];
  const double dy = std::abs(at[1] - surface.center[1]) + reach_y - surface.half[1];
  return std::max(dx, dy);
}

PlacementOutcome Rest(const PlacementRequest& request, std::span<const Occupant> occupants) {
  const Vec3& size = request.size;
  PlacementOutcome outcome;
  if (request.surface != nullptr) {
    const double overhang = Overhang(*request.surface, request.at, request.yaw, {size[0] / 2, size[1] / 2});
    if (overhang > kFitTolerance) {
      outcome.status = PlacementStatus::kDoesNotFit;
      outcome.overhang = overhang;
      return outcome;
    }
    const Vec2 xy = Transform(request.X_WS, request.at);
    outcome.p_W = {xy[0], xy[1], request.surface->top_z + size[2] / 2};
    outcome.yaw_W = request.X_WS.yaw + request.yaw;
    outcome.support = request.surface->name;
  } else {
    const Vec3& bottom = request.bottom_W;
    outcome.p_W = {bottom[0], bottom[1], bottom[2] + size[2] / 2};
    outcome.yaw_W = request.yaw;
  }
  auto blocked = [&](const Occupant& occupant, std::string inside) {
    PlacementOutcome refused;
    refused.status = PlacementStatus::kBlocked;
    refused.blocker = occupant.name;
    refused.blocker_is_container = occupant.container;
    refused.inside = std::move(inside);
    return refused;
  };
  UprightBox box = UprightBoxAt(outcome.p_W, outcome.yaw_W, size);
  for (const Occupant& occupant : occupants) {
    if (!BoxesOverlap(box, occupant.box)) continue;
    if (StandsInside(occupant, box)) {
      outcome.p_W[2] = occupant.box.z_low + occupant.inner_floor + size[2] / 2;
      outcome.support = occupant.name;
      box = UprightBoxAt(outcome.p_W, outcome.yaw_W, size);
      continue;
    }
    return blocked(occupant, "");
  }
  // Raised onto a container's floor, it must not overlap what is in there.
  for (const Occupant& occupant : occupants) {
    if (occupant.name == outcome.support) continue;
    if (BoxesOverlap(box, occupant.box)) return blocked(occupant, outcome.support);
  }
  return outcome;
}

}  // namespace roboflow::world

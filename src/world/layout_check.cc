// Layout checks that hold for every seed (layout_check.h).

#include "roboflow/world/layout_check.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "roboflow/world/placement.h"

namespace roboflow::world {
namespace {

// Turns to try across [yaw - range, yaw + range]: the ends and enough steps
// between that the widest footprint is found to well under a millimetre (a
// footprint's reach varies with the turn by at most its half diagonal per
// radian).
std::vector<double> TurnsAcross(double yaw, double range) {
  std::vector<double> turns{yaw - range, yaw + range};
  constexpr int kSteps = 256;
  for (int i = 1; i < kSteps && range > 0.0; ++i) turns.push_back(yaw - range + 2.0 * range * i / kSteps);
  return turns;
}

}  // namespace

core::DiagnosticSink CheckRandomizedExtents(const scenario::Scenario& scenario, const ComposedWorld& world) {
  core::DiagnosticSink sink;
  for (const scenario::Randomization& entry : scenario.randomize) {
    const scenario::Object* object = nullptr;
    for (const scenario::Object& candidate : scenario.objects)
      if (candidate.name == entry.object) object = &candidate;
    const ObjectEntry* placed = world.index.FindObject(entry.object);
    if (object == nullptr || placed == nullptr) continue;  // an event's item: where it lands is checked then
    const auto* on = std::get_if<scenario::OnSurface>(&object->placement);
    if (on == nullptr) continue;
    const SurfaceEntry* surface = world.index.FindSurface(on->surface);
    if (surface == nullptr) continue;
    const std::array<double, 2> half{placed->geometry.size[0] / 2, placed->geometry.size[1] / 2};
    double worst = -1.0;
    std::array<double, 2> worst_at{};
    double worst_yaw = 0.0;
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        const std::array<double, 2> at{on->at[0] + sx * entry.at[0], on->at[1] + sy * entry.at[1]};
        for (const double yaw : TurnsAcross(object->yaw, entry.yaw)) {
          const double overhang = Overhang(surface->geometry, at, yaw, half);
          if (overhang > worst) worst = overhang, worst_at = at, worst_yaw = yaw;
        }
      }
    }
    if (worst > kFitTolerance) {
      sink.Error("world",
                 fmt::format("randomize can put '{}' ({:.3g} x {:.3g} m) {:.3g} m past the {} of '{}': at "
                             "[{:.3g}, {:.3g}], turned {:.3g} rad; narrow the range or move it inwards",
                             entry.object, placed->geometry.size[0], placed->geometry.size[1], worst,
                             surface->geometry.enclosed ? "walls" : "edge", on->surface, worst_at[0],
                             worst_at[1], worst_yaw),
                 entry.location);
    }
  }
  return sink;
}

}  // namespace roboflow::world

// Seeded per-object perturbation of a scenario's layout (docs/scenarios.md §1,
// `randomize`). The scheme is part of the file format's meaning: changing it
// changes every recorded layout, so it is documented in docs/scenarios.md.

#include <random>

#include "roboflow/core/random.h"
#include "roboflow/scenario/scenario.h"

namespace roboflow::scenario {
namespace {

// Uniform in [-range, range), from the project's own draw (the standard
// distributions' algorithms differ between library implementations).
double Symmetric(std::mt19937_64& generator, double range) {
  return (2.0 * core::UniformUnit(generator) - 1.0) * range;
}

void Perturb(Object& object, const Randomization& entry, std::uint64_t base_seed) {
  std::mt19937_64 generator(core::StreamSeed(base_seed, entry.object));
  // Always three draws in this order, whatever the ranges, so that a range of
  // zero does not shift the other draws.
  const double dx = Symmetric(generator, entry.at[0]);
  const double dy = Symmetric(generator, entry.at[1]);
  const double dyaw = Symmetric(generator, entry.yaw);
  if (auto* on = std::get_if<OnSurface>(&object.placement)) {
    on->at[0] += dx;
    on->at[1] += dy;
  } else if (auto* at = std::get_if<AtPosition>(&object.placement)) {
    at->pos[0] += dx;
    at->pos[1] += dy;
  }
  object.yaw += dyaw;
}

}  // namespace

Scenario ApplyRandomization(const Scenario& scenario, std::uint64_t job_seed) {
  Scenario result = scenario;
  const std::uint64_t base_seed = scenario.seed + job_seed;  // wraps modulo 2^64
  for (const Randomization& entry : scenario.randomize) {
    for (Object& object : result.objects) {
      if (object.name == entry.object) Perturb(object, entry, base_seed);
    }
    for (Event& event : result.events) {
      if (auto* place = std::get_if<PlaceAction>(&event.action)) {
        if (auto* object = std::get_if<Object>(&place->item); object && object->name == entry.object) {
          Perturb(*object, entry, base_seed);
        }
      }
    }
  }
  // The result is the concrete layout that runs: written back out, it must
  // not be perturbed a second time.
  result.randomize.clear();
  return result;
}

}  // namespace roboflow::scenario

#include "roboflow/world/collision.h"

#include <cmath>
#include <mutex>

#include <mujoco/mujoco.h>

namespace roboflow::world {
namespace {

// MuJoCo's own box-box collider, saved before it is wrapped. Written once
// inside std::call_once, read-only afterwards.
mjfCollision g_box_box = nullptr;
thread_local long long t_dropped = 0;

// Half the extent of a box along the unit direction n (world frame).
mjtNum HalfExtent(const mjModel* m, const mjData* d, int geom, const mjtNum* n) {
  const mjtNum* R = d->geom_xmat + 9 * geom;
  const mjtNum* half = m->geom_size + 3 * geom;
  mjtNum extent = 0;
  for (int i = 0; i < 3; ++i) extent += half[i] * std::abs(R[i] * n[0] + R[3 + i] * n[1] + R[6 + i] * n[2]);
  return extent;
}

int FilteredBoxBox(const mjModel* m, const mjData* d, mjContact* contacts, int g1, int g2, mjtNum margin) {
  const int count = g_box_box(m, d, contacts, g1, g2, margin);
  int kept = 0;
  for (int i = 0; i < count; ++i) {
    const mjtNum* normal = contacts[i].frame;
    const mjtNum thinner = 2 * std::min(HalfExtent(m, d, g1, normal), HalfExtent(m, d, g2, normal));
    if (-contacts[i].dist > thinner + margin) {
      ++t_dropped;
      continue;
    }
    if (kept != i) contacts[kept] = contacts[i];
    ++kept;
  }
  return kept;
}

}  // namespace

void InstallCollisionFixes() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    g_box_box = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX];
    mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX] = FilteredBoxBox;
  });
}

long long TakeDroppedPhantomContacts() {
  const long long dropped = t_dropped;
  t_dropped = 0;
  return dropped;
}

}  // namespace roboflow::world

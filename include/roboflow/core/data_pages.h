// Keeping an mjData's unused constraint arrays out of resident memory.
#pragma once

#include <mujoco/mujoco.h>

#include "roboflow/core/mujoco.h"

namespace roboflow::core {

// Gives back to the kernel the pages of `data`'s njmax-sized constraint
// arrays (efc_AR and its sparse column indices, njmax x njmax each; efc_J,
// efc_JT and theirs, njmax x nv; the njmax-long ones) and of its contacts
// (nconmax), which must hold zeros: call it right after
// mj_makeData or mj_resetData (which zero the whole arena). The zeros read
// back the same; a page costs memory again only once MuJoCo writes it, and
// MuJoCo writes only the first nefc rows (nefc: the constraint rows in use,
// a small fraction of njmax). In a four-cup scene the arrays are 85 MB of
// each mjData's 86 MB (docs/batch.md "Lean workers").
void ReleaseZeroConstraintPages(const mjModel* model, mjData* data);

// For scratch data that only places bodies and finds contacts (mj_kinematics,
// mj_comPos, mj_collision, mj_jac*: none of them makes constraint rows): a
// shallow copy of `model` whose constraint bound njmax is 1, and an mjData
// made from it. Such data has constraint arrays for one row: mj_makeData does
// not zero (and make resident) the njmax x njmax arrays of a full one, which
// in a four-cup scene are 82 MB for a moment each time a scratch is made
// late in a run (docs/batch.md "Lean workers"). Contacts keep the full
// nconmax. The copy shares `model`'s arrays (read them, never free or write
// them through it); `model` must outlive it. Use the data only with the
// copy: a step or mj_forward with them makes no constraint rows and raises
// MuJoCo's "constraint buffer is full" warning (with njmax 0 MuJoCo 2.2.2
// would drop the rows silently); with `model` it would write past the data's
// arrays.
struct CollisionScratch {
  mjModel model;  // `model` with njmax 1
  DataPtr data;
};
CollisionScratch MakeCollisionScratch(const mjModel& model);

}  // namespace roboflow::core

// Keeping an mjData's unused constraint arrays out of resident memory.
#pragma once

#include <mujoco/mujoco.h>

namespace roboflow::core {

// Gives back to the kernel the pages of `data`'s njmax-sized constraint
// arrays (efc_AR and its sparse column indices, njmax x njmax each; efc_J,
// efc_JT and theirs, njmax x nv), which must hold zeros: call it right after
// mj_makeData or mj_resetData (which zero the whole arena). The zeros read
// back the same; a page costs memory again only once MuJoCo writes it, and
// MuJoCo writes only the first nefc rows (nefc: the constraint rows in use,
// a small fraction of njmax). In a four-cup scene the arrays are 85 MB of
// each mjData's 86 MB (docs/batch.md "Lean workers").
void ReleaseZeroConstraintPages(const mjModel* model, mjData* data);

}  // namespace roboflow::core

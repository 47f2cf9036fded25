#pragma once

namespace roboflow::world {

// Works around a bug of MuJoCo 2.2.2's box-box collider: two boxes resting
// face to face at (almost exactly) zero penetration can get a phantom contact
// as deep as a box is wide (e.g. dist = -0.54 m for a 5 cm block on a 3 cm
// table top), which the solver answers by shooting the block through the
// table (measured: a block fell 71 m; google-deepmind/mujoco#3476 reports the
// same in 3.x). The fix wraps the box-box entry of MuJoCo's collision table
// and drops contacts deeper than the thinner box's extent along the contact
// normal, which no real contact can be; the real contacts of the pair are kept.
//
// Process-wide, like MuJoCo's error handlers: installed once (idempotent and
// thread-safe), before any model is stepped. ComposeWorld installs it; a
// program that steps composed worlds loaded otherwise calls it itself.
void InstallCollisionFixes();

// Contacts the fix dropped on this thread since the last call (for tests).
long long TakeDroppedPhantomContacts();

}  // namespace roboflow::world

#pragma once

#include <mujoco/mujoco.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/render/render_error.h"

namespace roboflow::render {

// A private copy of a running simulation's state, made current for drawing.
//
// Pictures of a run must read the world and change nothing the run depends
// on. MuJoCo's renderer reads derived quantities (body, geom and camera
// poses), and a live mjData between two steps holds those of the step before
// (mj_step2 integrates after computing them), so drawing needs an mj_forward
// first. On the live data that would write far more than poses: in MuJoCo
// 2.2.2 it renormalises the quaternions in qpos and stores the constraint
// solver's result as the next step's warm start (qacc_warmstart), so the next
// step's iterative solve starts elsewhere, ends a few ulps elsewhere, and the
// run drifts (docs/determinism.md). A snapshot copies the live data into an
// mjData of its own and runs mj_forward there; the live data is only read.
//
// One snapshot per model; it owns one mjData the size of the model's. Not
// thread-safe (like the renderers it feeds).
class StateSnapshot {
 public:
  // `model` must outlive the snapshot.
  explicit StateSnapshot(const mjModel& model);

  // Copies `live` (which must belong to the model and not be in the middle
  // of a MuJoCo call) and computes the copy's derived quantities. The
  // reference stays valid until the next Capture. Throws RenderError when
  // MuJoCo refuses the copy.
  const mjData& Capture(const mjData& live);

  // The last capture (the model's initial state before the first).
  const mjData& data() const { return *data_; }

 private:
  const mjModel* model_;
  core::DataPtr data_;
};

}  // namespace roboflow::render

#include "roboflow/render/state_snapshot.h"

#include <fmt/format.h>

namespace roboflow::render {
namespace {

// What mj_forward computes everything else from: the state (time, qpos,
// qvel, act, mocap poses), the controls and applied forces, the solver's
// warm start and the user data. mj_copyData would copy the whole arena, the
// njmax-sized constraint arrays included (86 MB in a four-cup scene, most of
// it pages nobody wrote), making all of it resident in the copy; mj_forward
// overwrites every derived quantity anyway.
void CopyForwardInputs(const mjModel& m, const mjData& from, mjData& to) {
  to.time = from.time;
  mju_copy(to.qpos, from.qpos, m.nq);
  mju_copy(to.qvel, from.qvel, m.nv);
  mju_copy(to.act, from.act, m.na);
  mju_copy(to.qacc_warmstart, from.qacc_warmstart, m.nv);
  mju_copy(to.ctrl, from.ctrl, m.nu);
  mju_copy(to.qfrc_applied, from.qfrc_applied, m.nv);
  mju_copy(to.xfrc_applied, from.xfrc_applied, 6 * m.nbody);
  mju_copy(to.mocap_pos, from.mocap_pos, 3 * m.nmocap);
  mju_copy(to.mocap_quat, from.mocap_quat, 4 * m.nmocap);
  mju_copy(to.userdata, from.userdata, m.nuserdata);
}

}  // namespace

StateSnapshot::StateSnapshot(const mjModel& model) : model_(&model) {
  core::InstallMujocoHandlers();
  data_ = core::MakeData(model_);
}

const mjData& StateSnapshot::Capture(const mjData& live) {
  // mj_copyData checked this; the copy below would read past the arrays of
  // a smaller model's data.
  if (live.nbuffer != data_->nbuffer || live.nstack != data_->nstack) {
    throw RenderError(fmt::format(
        "cannot take a snapshot of the simulation to draw it: the data belongs to another model (its "
        "arena is {} bytes, this model's {})",
        live.nbuffer, data_->nbuffer));
  }
  try {
    // Only the copy is brought up to date.
    CopyForwardInputs(*model_, live, *data_);
    mj_forward(model_, data_.get());
  } catch (const core::MujocoError& error) {
    throw RenderError(fmt::format("cannot take a snapshot of the simulation to draw it: {}", error.what()));
  }
  return *data_;
}

}  // namespace roboflow::render

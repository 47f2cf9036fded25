#include "roboflow/render/state_snapshot.h"

#include <fmt/format.h>

namespace roboflow::render {

StateSnapshot::StateSnapshot(const mjModel& model) : model_(&model) {
  core::InstallMujocoHandlers();
  data_ = core::MakeData(model_);
}

const mjData& StateSnapshot::Capture(const mjData& live) {
  try {
    // mj_copyData copies the whole arena (state, controls, warm start and
    // derived quantities); only the copy is then brought up to date.
    mj_copyData(data_.get(), model_, &live);
    mj_forward(model_, data_.get());
  } catch (const core::MujocoError& error) {
    throw RenderError(fmt::format("cannot take a snapshot of the simulation to draw it: {}", error.what()));
  }
  return *data_;
}

}  // namespace roboflow::render

#pragma once

#include <mujoco/mujoco.h>

namespace roboflow::control {

// Something that commands the robot every physics step: sets actuator
// controls and applied generalized forces. The stepping loop calls every
// registered controller between mj_step1 and mj_step2, so controllers see
// positions and velocities of the current step and the bias forces
// (qfrc_bias) already computed for it.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual void Update(const mjModel* model, mjData* data) = 0;
};

}  // namespace roboflow::control

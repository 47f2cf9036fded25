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
  // Called after mj_step2 of every step: the contacts of the step and their
  // forces (efc_force) are consistent only there, so what senses contact
  // forces reads them here, for the next Update.
  virtual void AfterStep(const mjModel* /*model*/, const mjData* /*data*/) {}
};

}  // namespace roboflow::control

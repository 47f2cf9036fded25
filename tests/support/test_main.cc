#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/test_support/mujoco_warnings.h"

namespace roboflow::test_support {
namespace {

thread_local int t_allowances = 0;

void FailOnWarning(const char* message) {
  core::RecordMujocoWarning(message);
  if (t_allowances == 0) ADD_FAILURE() << "MuJoCo warning: " << message;
}

}  // namespace

AllowMujocoWarnings::AllowMujocoWarnings() { ++t_allowances; }
AllowMujocoWarnings::~AllowMujocoWarnings() { --t_allowances; }

}  // namespace roboflow::test_support

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  roboflow::core::InstallMujocoHandlers();
  mju_user_warning = roboflow::test_support::FailOnWarning;
  return RUN_ALL_TESTS();
}

#pragma once

#include <string>
#include <vector>

namespace roboflow::test_support {

// In tests every MuJoCo warning is a failure. A test that checks how the code
// reacts to a warning declares it with this guard: while one is alive,
// warnings are only recorded (core::TakeMujocoWarnings sees them).
class AllowMujocoWarnings {
 public:
  AllowMujocoWarnings();
  ~AllowMujocoWarnings();
  AllowMujocoWarnings(const AllowMujocoWarnings&) = delete;
  AllowMujocoWarnings& operator=(const AllowMujocoWarnings&) = delete;
};

}  // namespace roboflow::test_support

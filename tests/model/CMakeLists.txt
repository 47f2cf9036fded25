roboflow_add_test(model_test
  SOURCES pr2_test_util.cc pr2_kinematics_test.cc pr2_scene_test.cc pr2_arm_hold_test.cc pr2_base_test.cc
          pr2_grasp_test.cc
  DEPS roboflow::core yaml-cpp Eigen3::Eigen fmt::fmt
  TIMEOUT 120)

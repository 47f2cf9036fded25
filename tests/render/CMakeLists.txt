roboflow_add_test(render_test
  SOURCES camera_test.cc gl_context_test.cc image_test.cc offscreen_renderer_test.cc state_snapshot_test.cc
  DEPS roboflow::render opencv_imgcodecs opencv_imgproc fmt::fmt ${CMAKE_DL_LIBS}
  TIMEOUT 120)

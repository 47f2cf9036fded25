# Headless rendering of MuJoCo models with OSMesa: RGB, metric depth,
# segmentation, camera intrinsics and poses. OSMesa is linked directly so that
# MuJoCo's GL loader finds OSMesaGetProcAddress in the process; nothing here
# may bring in libEGL or OpenCV's highgui (see docs/rendering.md).
roboflow_add_module(render
  SOURCES camera.cc gl_context.cc image.cc offscreen_renderer.cc state_snapshot.cc
  PUBLIC_DEPS roboflow::core Eigen3::Eigen opencv_core
  PRIVATE_DEPS PkgConfig::OSMESA opencv_imgproc opencv_imgcodecs fmt::fmt ${CMAKE_DL_LIBS})

# Headless rendering of MuJoCo models with OSMesa: RGB, metric depth,
# segmentation, camera intrinsics and poses. OSMesa is linked directly so that
# MuJoCo's GL loader finds OSMesaGetProcAddress in the process; nothing here
# may bring in libEGL or OpenCV's highgui (see docs/rendering.md). PNGs through
# libpng, not OpenCV's imgcodecs (render/png.h says why).
find_package(PNG REQUIRED)
roboflow_add_module(render
  SOURCES camera.cc gl_context.cc image.cc offscreen_renderer.cc png.cc state_snapshot.cc
  PUBLIC_DEPS roboflow::core Eigen3::Eigen opencv_core
  PRIVATE_DEPS PkgConfig::OSMESA PNG::PNG opencv_imgproc fmt::fmt ${CMAKE_DL_LIBS})

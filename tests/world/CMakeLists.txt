roboflow_add_test(world_test
  SOURCES builders_test.cc changes_test.cc collision_test.cc compose_test.cc dynamics_test.cc layout_check_test.cc marker_test.cc mesh_test.cc
    mjcf_test.cc placement_test.cc world_index_test.cc
  DEPS roboflow::world roboflow::world_image_io roboflow::scenario opencv_imgproc fmt::fmt
  TIMEOUT 300)

# Rendering of the composed worlds (markers decode from pixels): its own
# executable, because only this one links the OSMesa renderer.
if(TARGET roboflow::render)
  roboflow_add_test(world_render_test
    SOURCES compose_render_test.cc
    DEPS roboflow::world roboflow::scenario roboflow::render opencv_imgproc
    TIMEOUT 120)
endif()

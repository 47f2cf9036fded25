# The reach map (reach/reach.h): single points against the manipulate step's
# IK check, the collision check, the map's summaries, and its picture read
# back from a PNG. Renders, so it links the OSMesa renderer.
roboflow_add_test(reach_test
  SOURCES reach_test.cc
  DEPS roboflow::reach roboflow::world roboflow::scenario roboflow::render opencv_imgcodecs opencv_core
  TIMEOUT 120)

# The RoboFlow procedures on the simulated PR2: the robot's skills
# (sim_robot), look_at, navigate and manipulate, scenario events, trace
# details, ground-truth goal checks, and the interpreter::World that
# dispatches a program's nodes to them (sim_world). docs/procedures.md.
file(GLOB roboflow_procedures_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(procedures
  SOURCES ${roboflow_procedures_sources}
  PUBLIC_DEPS roboflow::actions roboflow::interpreter roboflow::lang roboflow::scenario roboflow::world
              roboflow::control roboflow::nav roboflow::perception roboflow::render nlohmann_json::nlohmann_json
  PRIVATE_DEPS roboflow::core fmt::fmt opencv_imgproc)

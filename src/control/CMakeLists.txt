# armbench_control: the controller core (FLC, SOFC, RBFN + LM, SFRBFNC, PID, HFNC).
# Eigen and the standard library only: it links unchanged into the simulator and into hw/.
add_library(armbench_control STATIC
  composite_controller.cpp
  controller_factory.cpp
  controller_names.cpp
  coupling_network.cpp
  fuzzy_rule_table.cpp
  input_guard.cpp
  learned_state_io.cpp
  pid_joint.cpp
  rbf_network.cpp
)
target_link_libraries(armbench_control PUBLIC armbench_common Eigen3::Eigen PRIVATE armbench_warnings)

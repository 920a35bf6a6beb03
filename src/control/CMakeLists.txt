# armbench_control: the controller core (FLC, SOFC, RBFN + LM, SFRBFNC, PID, HFNC).
# Eigen and the standard library only: it links unchanged into the simulator and into hw/.
add_library(armbench_control STATIC
  controller_names.cpp
)
target_link_libraries(armbench_control PUBLIC armbench_common Eigen3::Eigen PRIVATE armbench_warnings)

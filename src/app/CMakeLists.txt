# The `armbench` program: main.cpp (the list of subcommands) plus one cmd_<name>.cpp per
# subcommand. Every layer is always built; only the renderer is optional (ARMBENCH_BUILD_RENDER,
# off in the hw preset), and with it the `render` subcommand and the pictures after run/reproduce.
find_package(CLI11 REQUIRED)
add_executable(armbench
  main.cpp
  case_pictures.cpp
  cmd_export.cpp
  cmd_fk.cpp
  cmd_identify.cpp
  cmd_ik.cpp
  cmd_model.cpp
  cmd_params.cpp
  cmd_readings.cpp
  cmd_reproduce.cpp
  cmd_run.cpp
  cmd_serve.cpp
  cmd_sweep.cpp)
target_include_directories(armbench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench PRIVATE
  CLI11::CLI11 armbench_common armbench_params armbench_plant_options armbench_control armbench_kinematics
  armbench_trajectory armbench_model armbench_plant armbench_experiment armbench_export armbench_identify armbench_sweep
  armbench_dashboard armbench_warnings)
if(ARMBENCH_BUILD_RENDER)
  target_sources(armbench PRIVATE cmd_render.cpp)
  target_link_libraries(armbench PRIVATE armbench_render)
endif()
# Keep the output at build/<preset>/armbench as the README promises.
set_target_properties(armbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# `armbench --version` prints the version every manifest records (experiment/provenance.cpp).
target_compile_definitions(armbench PRIVATE ARMBENCH_VERSION="${PROJECT_VERSION}")
# `armbench serve`'s defaults: the committed cases and results, and the page bundled into the build tree.
target_compile_definitions(armbench PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ARMBENCH_WEB_DIR="${PROJECT_BINARY_DIR}/web")
install(TARGETS armbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/man/armbench.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)  # armbench(1)
